# Every key of docs/scenarios.md once (hand-written seed).
name: every-key
description: all the keys
dimensions: 3
runs: 2
seed: 7
tasks: {count: 50, distribution: uniform}
outcome: {model: uniform_belief, beta: 5, halfwidth: 0.1}
reward:
  success: {weights: [0.5, 0.25, 0.25], bias: 0.1}
  failure: {weights: [-0.1, 0, 0]}
allocation: {tolerance: 0.01}
kinds:
  human:
    cost: {weights: [0.2, 0.2, 0.2]}
    trust: {form: natural, update: natural, natural: {beta: [40, 40, 40], zeta: 1, parts: 20}}
  robot:
    cost: {weights: 0.1, bias: 0.01}
    trust: {form: logistic, update: adam, bins: 10, beta: 500,
            adam: {learning_rate: 0.01, max_iterations: 200, weight_decay: 0.001, stop_loss: 0.0001}}
agents:
  - {id: h1, kind: human, capabilities: [0.5, 0.6, 0.7], threshold_capabilities: [0.4, 0.5, 0.6]}
  - id: r1
    kind: robot
    capabilities: [0.9, 0.1, 0.5]
    belief: {lower: [0.8, 0.0, 0.4], upper: [1.0, 0.2, 0.6]}
    judgement: {form: step, update: fit, bins: 5}
    observes: [h1]
  - {id: r2, kind: robot, capabilities: [0.2, 0.8, 0.5], cost: {weights: [0.05, 0.05, 0.05]}, trust: {update: none}}
methods:
  trust: {}
  adam: {kind: trust, learning: adam}
  random:
  threshold: {offsets: {h1: [0.1, 0, -0.1]}}
  oracle: {}
convergence: {trustee: r1, tasks: 100, checkpoints: [5, 50, 100]}
team:
  human_trust: artificial
  natural: {beta: 30, zeta: [1, 1, 2], parts: 10}
  max_in_flight: 2
  staleness: 1
  protocol: ask
  decision_timeout: 1.5
  negotiation: {enabled: false, strategy: zeuthen, max_rounds: 3, round_timeout: 0.1, deadline: 1, drop_after: 1}
