# A team larger than a dyad: three humans and three robots in three capability dimensions
# (say precision, strength, judgement). Nothing in the core assumes two agents or two dimensions.
name: team-3h3r
description: "3 humans + 3 robots, 3 dimensions, beliefs learned online"
dimensions: 3
runs: 10
seed: 7
tasks:
  count: 600
  distribution: half_normal
  sigma: [0.45, 0.45, 0.45]
outcome:
  model: logistic
  eta: 0.02
reward:
  success: {weights: [0.4, 0.3, 0.3]}
  failure: {weights: [-0.05, -0.05, -0.05]}
allocation:
  tolerance: 0.01
kinds:
  human:
    cost: {weights: [0.2, 0.1, 0.05]}
    trust: {form: step, update: fit, bins: 10}
  robot:
    cost: {weights: [0.05, 0.05, 0.1]}
    trust: {form: step, update: fit, bins: 10}
agents:
  - {id: alice,  kind: human, capabilities: [0.60, 0.40, 0.90]}
  - {id: bruno,  kind: human, capabilities: [0.80, 0.30, 0.70]}
  - {id: chiara, kind: human, capabilities: [0.50, 0.60, 0.85]}
  - {id: arm-1,  kind: robot, capabilities: [0.90, 0.70, 0.30]}
  - {id: arm-2,  kind: robot, capabilities: [0.75, 0.90, 0.20]}
  - {id: rover,  kind: robot, capabilities: [0.40, 0.95, 0.50]}
methods:
  trust: {}
  beta: {}                          # the peers (docs/model.md): Beta reputation,
  logistic: {}                      # Bayesian logistic regression, greedy
  logistic-ts: {}                   # and with Thompson sampling
  random: {}
  threshold: {}
  oracle: {}
