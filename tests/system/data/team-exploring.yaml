# team-artificial.yaml with exploring allocation (docs/model.md, "Exploration"): the coordinator
# draws Thompson samples on the simulator's stream, so the team still decides as simulate does.
name: default-exploring
description: "the default team judging by artificial trust, exploring by Thompson sampling"
dimensions: 2
runs: 1
seed: 1
tasks:
  count: 300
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
  exploration: thompson
kinds:
  human:
    cost: {weights: 0.25}          # people cost twice as much as robots per unit of difficulty
    trust: {form: step, update: fit, bins: 25}
  robot:
    cost: {weights: 0.125}
    trust: {form: step, update: fit, bins: 25}
agents:
  - {id: alice, kind: human, capabilities: [0.55, 0.75]}
  - {id: bob,   kind: human, capabilities: [0.80, 0.45]}
  # Robots come with datasheets: their priors are narrow. People are learned from scratch.
  - {id: arm,   kind: robot, capabilities: [0.60, 0.30], belief: {lower: [0.55, 0.25], upper: [0.65, 0.35]}}
  - {id: rover, kind: robot, capabilities: [0.30, 0.55], belief: {lower: [0.25, 0.50], upper: [0.35, 0.60]}}
methods:
  trust: {}
  random: {}
  threshold: {}
  oracle: {}

team:
  human_trust: artificial
