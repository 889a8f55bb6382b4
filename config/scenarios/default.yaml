# The default team of scripts/demo.sh: two humans and two robots sharing a stream of tasks in two
# capability dimensions. Robots judge by artificial trust (bounds fitted to binned outcomes);
# humans by natural trust (Algorithm 1, with their own pragmatism β and skepticism ζ). When they
# disagree on who should take a task, they negotiate (docs/negotiation.md).
name: default
description: "2 humans + 2 robots over DDS, every belief learned online"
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
team:
  negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}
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
  beta: {}                          # the peers (docs/model.md): Beta reputation,
  logistic: {}                      # Bayesian logistic regression, greedy
  logistic-ts: {}                   # and with Thompson sampling
  random: {}
  threshold: {}
  oracle: {}
