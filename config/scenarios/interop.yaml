# The default team taking its tasks from a foreign client (docs/interop.md): the example client of
# examples/cyclone_client, written against Eclipse Cyclone DDS, submits them as `cyclone-client`.
# `trustalloc team run` starts no task source of its own for it (the scenario does not declare
# `task-source`) and ends once `tasks.count` tasks are done.
name: interop
description: "2 humans + 2 robots, tasks from a Cyclone DDS client"
dimensions: 2
runs: 1
seed: 1
sources: [cyclone-client]
tasks:
  count: 20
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
