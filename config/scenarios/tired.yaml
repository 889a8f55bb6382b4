# Two people of the same rested capability, one of whom starts the shift tired and tires faster,
# and a robot 2.5× as fast as either (docs/capacity.md): a task every 0.22 minutes. A
# capacity-blind allocator cannot tell the two people apart; one that estimates each person's
# fatigue (and rates) can.
name: tired
description: "two equally capable people, one tired; a task every 0.22 min"
dimensions: 2
runs: 10
seed: 1
tasks:
  count: 2400                   # an upper bound; the shift's arrivals decide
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
  - id: tired
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}
    person: {f0: 0.6, m_lambda: 2.0, m_mu: 0.6}
  - id: rested
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}
    person: {f0: 0.0, m_lambda: 0.7, m_mu: 1.2}
  - id: robot
    kind: robot
    capabilities: [0.70, 0.40]
    belief: {lower: [0.69, 0.39], upper: [0.71, 0.41]}
time:
  shift_minutes: 480
  mean_gap: 0.22
  max_wait: 5
  durations:
    human: {base: 0.4, slope: 1.2}
    robot: {base: 0.16, slope: 0.48}   # 2.5× as fast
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
