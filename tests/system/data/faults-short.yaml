# A short faults run on one host (FaultsScenario.* in tests/system/faults_test.cpp, with
# `team run --rate 4`): the default team, 60 tasks, bob killed with -9 at 3 s and restarted from
# his SQLite state 2 s later, the primary coordinator killed at 8 s (a standby takes over).
# Times count from the moment `team run` has started every process.
name: faults-short
description: "an agent kill with restart and a coordinator kill, 60 tasks"
dimensions: 2
runs: 1
seed: 1
tasks:
  count: 60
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
team:
  negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}
  reallocation_grace: 0.5
kinds:
  human:
    cost: {weights: 0.25}
    trust: {form: step, update: fit, bins: 25}
  robot:
    cost: {weights: 0.125}
    trust: {form: step, update: fit, bins: 25}
agents:
  - {id: alice, kind: human, capabilities: [0.55, 0.75]}
  - {id: bob,   kind: human, capabilities: [0.80, 0.45]}
  - {id: arm,   kind: robot, capabilities: [0.60, 0.30], belief: {lower: [0.55, 0.25], upper: [0.65, 0.35]}}
  - {id: rover, kind: robot, capabilities: [0.30, 0.55], belief: {lower: [0.25, 0.50], upper: [0.35, 0.60]}}
methods:
  trust: {}
faults:
  - {kill: bob, at: 3.0, restart_after: 2.0}
  - {kill: coordinator, at: 8.0}
