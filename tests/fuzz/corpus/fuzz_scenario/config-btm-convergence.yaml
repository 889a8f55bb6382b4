# [BTM] simulation (Figure 1 of [AIHRI]): a trustee with capabilities ≈ (0.55, 0.75) executes
# tasks drawn uniformly from [0,1]^2; its success is drawn from the finite-β trust formula with
# β = 1000 on [0.54, 0.56] × [0.74, 0.76]. The trustor learns the bounds from [0,1]^2.
name: btm-convergence
description: "[BTM] bound convergence from uniformly drawn tasks"
dimensions: 2
seed: 1
tasks:
  count: 800
  distribution: uniform
outcome:
  model: uniform_belief
  beta: 1000
  halfwidth: 0.01
reward:
  success: {weights: [0.5, 0.5]}
agents:
  - id: trustee
    kind: robot
    capabilities: [0.55, 0.75]
    cost: {weights: [0.125, 0.125]}
    belief: {lower: [0, 0], upper: [1, 1]}
    # 25 × 25 bins as in [ATTA]. [BTM] used 10 × 10, but there 0.55 and 0.75 fall exactly on
    # bin centres and a ramp two bins wide fits the centre rates as well as the truth does, so
    # no optimiser can do better than an offset of ≈ 0.2 (docs/model.md).
    trust: {form: step, update: fit, bins: 25}
convergence:
  trustee: trustee
  tasks: 800
  checkpoints: [5, 15, 400, 800]
