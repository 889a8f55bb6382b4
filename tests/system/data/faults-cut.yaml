# A link cut across network namespaces (FaultsScenario.* in tests/system/faults_test.cpp, with
# `team run --hosts 3 --rate 4`): the default team, 80 tasks over 3 hosts (coordinator and task
# source on host 0; alice and arm on host 1, bob and rover on host 2); host 1 cut off at 3 s for 10 s.
# Times count from the moment `team run` has started every process.
name: faults-cut
description: "host 1 (alice, arm) cut off for 10 s, 80 tasks"
dimensions: 2
runs: 1
seed: 1
tasks:
  count: 80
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
  - {cut: alice, at: 3.0, for: 10.0}
