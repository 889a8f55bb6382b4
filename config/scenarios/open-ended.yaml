# The default team as a long-running service (docs/scenarios.md, "Open-ended teams"): no
# tasks.count, so the coordinator takes tasks until it is stopped, from the team's own
# task-source (`task-source --rate R` or `--count N`) and from the Cyclone DDS client of
# examples/cyclone_client (docs/interop.md), at any time. `trustalloc team up` starts it;
# `trustalloc bench soak` runs it for an hour.
name: open-ended
description: "2 humans + 2 robots taking tasks until stopped, from two sources"
dimensions: 2
seed: 1
sources: [task-source, cyclone-client]
tasks:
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
