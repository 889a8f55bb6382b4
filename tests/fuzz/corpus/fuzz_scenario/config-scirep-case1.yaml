# [ATTA] (Ali et al., Scientific Reports 12:15304, 2022), case I: a human–robot dyad where the
# belief about the human has already converged. 10 runs × 500 tasks.
name: scirep-case1
description: "[ATTA] case I — converged belief about the human, fixed beliefs"
dimensions: 2
runs: 10
seed: 1
tasks:
  count: 500
  distribution: half_normal     # |N(0, σ)| per dimension, redrawn when outside [0,1]
  sigma: [0.40, 0.495]
outcome:
  model: logistic               # P = Π 1 / (1 + exp((λ̄ − λ) / η))
  eta: 0.02
reward:
  success: {weights: [0.5, 0.5]}   # r_s = (λ̄1 + λ̄2) / 2
  failure: {weights: [0, 0]}       # r_f = 0
allocation:
  tolerance: 0
kinds:
  human:
    cost: {weights: [0.3333333333333333, 0.3333333333333333]}   # c^H = (λ̄1 + λ̄2) / 3
  robot:
    cost: {weights: [0.125, 0.125]}                             # c^R = (λ̄1 + λ̄2) / 8
agents:
  - id: human
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}
  - id: robot
    kind: robot
    capabilities: [0.70, 0.40]
    belief: {lower: [0.69, 0.39], upper: [0.71, 0.41]}
methods:
  trust: {}
  random: {}
  threshold: {}        # capable when λ̄ ≤ the true capabilities in every dimension
  oracle: {}
