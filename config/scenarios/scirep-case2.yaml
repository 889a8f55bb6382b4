# [ATTA] case II: the belief about the human starts at [0,1]^2 and is learned from the human's
# outcomes only, after every task the human executes (25 × 25 bins). The threshold baseline
# works from a wrong guess of the human's capabilities: +0.1 and −0.1 in each dimension.
name: scirep-case2
description: "[ATTA] case II — belief about the human learned online from [0,1]^2"
dimensions: 2
runs: 10
seed: 1
tasks:
  count: 500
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
kinds:
  human:
    cost: {weights: [0.3333333333333333, 0.3333333333333333]}
  robot:
    cost: {weights: [0.125, 0.125]}
agents:
  - id: human
    kind: human
    capabilities: [0.55, 0.75]
    belief: {lower: [0, 0], upper: [1, 1]}
    trust: {form: step, update: fit, bins: 25, adam: {learning_rate: 0.001, max_iterations: 2200, weight_decay: 1e-4, stop_loss: 5e-4}}
  - id: robot
    kind: robot
    capabilities: [0.70, 0.40]
    belief: {lower: [0.69, 0.39], upper: [0.71, 0.41]}
methods:
  trust: {}                         # exact bin fit after every human task
  trust-ts:                         # the same, exploring (docs/model.md, "Exploration")
    kind: trust
    exploration: thompson
  trust-voi:
    kind: trust
    exploration: value-of-information
  trust-opp:                        # value of information where trials are cheapest, on an
    kind: trust                     # EP posterior read at the tasks
    exploration: {rule: opportunistic, binned: false, sweeps: 2, patience: 10}
  trust-ucb:                        # Bayes-UCB on the same posterior: each learned agent judged
    kind: trust                     # at the 0.8 quantile of each dimension, unless a cheaper trial
                                    # is likely among 10 tasks to come
    exploration: {rule: bayes-ucb, binned: false, sweeps: 2, quantile: 0.8, patience: 10}
  trust-adam:                       # the published procedure on the same draws: Adam, lr 0.001,
    kind: trust                     # weight decay 1e-4, ≤ 2200 iterations after every human task
    learning: adam
  beta: {}                          # the peers (docs/model.md): Beta reputation,
  logistic: {}                      # Bayesian logistic regression, greedy
  logistic-ts: {}                   # and with Thompson sampling
  random: {}
  threshold:
    offsets: {human: 0.1}           # believes the human is (0.65, 0.85)
  threshold-minus:
    kind: threshold
    offsets: {human: -0.1}          # believes the human is (0.45, 0.65)
  trust-ucb-known:                  # trust-ucb, with the known robot judged as the learned agents
    kind: trust                     # are: by its belief's predictive under the rules' likelihood,
                                    # not its step trust (one model for every agent)
    exploration: {rule: bayes-ucb, binned: false, sweeps: 2, quantile: 0.8, patience: 10, known: predictive}
  full-information:                 # a reference, not a method: the EP posterior fed every
    kind: trust                     # learned agent's outcome on every task, greedy on them
    exploration: {rule: value-of-information, horizon: 1, binned: false, sweeps: 2}
    information: full
  oracle: {}
