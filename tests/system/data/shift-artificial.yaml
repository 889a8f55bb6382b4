# config/scenarios/shift.yaml with every agent judging by artificial trust, so that the team decides as
# `simulate`'s capacity-reported method does (no disagreement, no negotiation): the virtual-time
# team test (team_run_test.cpp, TeamRun.AShiftInVirtualTimeMakesTheSimulatorsAssignments).
name: shift-artificial
description: "[ATTA] dyad over an 8-hour shift, a task every 0.4 min, people who tire"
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
  mean_gap: 0.4
  max_wait: 5
  durations:
    human: {base: 0.4, slope: 1.2}
    robot: {base: 0.2, slope: 0.6}     # twice as fast
team:
  human_trust: artificial
