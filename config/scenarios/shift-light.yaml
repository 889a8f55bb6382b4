# The [ATTA] human–robot pair (case I: converged beliefs) over an 8-hour shift (docs/capacity.md):
# a task every 0.6 minutes on average (a light load), the robot twice as fast as the person, who tires; each run
# draws the person's fatigue rates and starting fatigue from the population's spread.
name: shift-light
description: "[ATTA] dyad over an 8-hour shift, a task every 0.6 min (light load), people who tire"
dimensions: 2
runs: 10
seed: 1
tasks:
  count: 1200                   # an upper bound; the shift's arrivals decide
  distribution: half_normal
  sigma: [0.40, 0.495]
outcome:
  model: logistic
  eta: 0.02
reward:
  success: {weights: [0.5, 0.5]}
  failure: {weights: [0, 0]}
allocation:
  tolerance: 0
kinds:
  human:
    cost: {weights: [0.3333333333333333, 0.3333333333333333]}
  robot:
    cost: {weights: [0.125, 0.125]}
agents:
  - id: human
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}
  - id: robot
    kind: robot
    capabilities: [0.70, 0.40]
    belief: {lower: [0.69, 0.39], upper: [0.71, 0.41]}
time:
  shift_minutes: 480
  mean_gap: 0.6
  max_wait: 5
  durations:
    human: {base: 0.4, slope: 1.2}
    robot: {base: 0.2, slope: 0.6}     # twice as fast
# The time price (docs/capacity.md): a minute of an agent's time is worth 0.2, each assignment's E
# charged 0.2 × the nominal minutes it claims of its assignee; 0 (time.time_price's default, and
# the team's coordinator here: capacity-reported) is the myopic rule.
methods:
  trust: {}
  queue: {time_price: 0.2}
  capacity-population: {time_price: 0.2}
  capacity: {time_price: 0.2}
  capacity-shadow: {time_price: 0.2}
  capacity-reported: {}               # the team's rule, as the coordinator runs it (myopic)
  oracle: {time_price: 0.2}
  oracle-lookahead: {}
  capacity-myopic: {kind: capacity}
  oracle-myopic: {kind: oracle}
