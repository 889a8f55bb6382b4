# A team with more to learn (docs/model.md, "Peers"): two people and a robot learned from scratch
# in three dimensions, beside a robot whose capabilities are known; rewards and costs in the
# published ratios (r_s = the mean requirement, a robot costs r_s/4, a person 2·r_s/3). Every
# method meets the same tasks and outcome draws; the peers learn the same three agents.
name: team-3d
description: "two people and a robot learned from scratch, a known robot, three dimensions"
dimensions: 3
runs: 30
seed: 1
tasks:
  count: 500
  distribution: half_normal
  sigma: [0.40, 0.495, 0.45]
outcome:
  model: logistic
  eta: 0.02
reward:
  success: {weights: [0.3333333333333333, 0.3333333333333333, 0.3333333333333333]}
  failure: {weights: [0, 0, 0]}
allocation:
  tolerance: 0
kinds:
  human:
    cost: {weights: [0.2222222222222222, 0.2222222222222222, 0.2222222222222222]}
    trust: {form: step, update: fit, bins: 25}   # learned from [0, 1]^3 (no belief given)
  robot:
    cost: {weights: [0.08333333333333333, 0.08333333333333333, 0.08333333333333333]}
agents:
  - id: ann
    kind: human
    capabilities: [0.55, 0.75, 0.50]
  - id: ben
    kind: human
    capabilities: [0.80, 0.45, 0.70]
  - id: known-robot
    kind: robot
    capabilities: [0.70, 0.40, 0.60]
    belief: {lower: [0.69, 0.39, 0.59], upper: [0.71, 0.41, 0.61]}
  - id: new-robot
    kind: robot
    capabilities: [0.40, 0.70, 0.35]
    trust: {form: step, update: fit, bins: 25}   # learned from [0, 1]^3
methods:
  trust: {}                         # greedy (allocation.exploration: none)
  trust-ts: {kind: trust, exploration: thompson}
  trust-voi: {kind: trust, exploration: value-of-information}
  trust-opp:                        # value of information where trials are cheapest, on an
    kind: trust                     # EP posterior read at the tasks (docs/model.md, "Exploration")
    exploration: {rule: opportunistic, binned: false, sweeps: 2, patience: 10}
  trust-ucb:                        # Bayes-UCB on the same posterior: each learned agent judged
    kind: trust                     # at the 0.8 quantile of each dimension, unless a cheaper trial
                                    # is likely among 10 tasks to come
    exploration: {rule: bayes-ucb, binned: false, sweeps: 2, quantile: 0.8, patience: 10}
  beta: {}
  logistic: {}
  logistic-ts: {}
  random: {}
  trust-ucb-known:                  # trust-ucb, with the known robot judged as the learned agents
    kind: trust                     # are: by its belief's predictive under the rules' likelihood,
                                    # not its step trust (one model for every agent)
    exploration: {rule: bayes-ucb, binned: false, sweeps: 2, quantile: 0.8, patience: 10, known: predictive}
  trust-ucb-rollout:                # trust-ucb-known, each optimistic trial from task 50 on weighed
    kind: trust                     # by rollout against the greedy choice (100 tasks ahead, 256
                                    # draws, the rule itself after it); vetoed where the greedy
                                    # choice earns more by 2 standard errors
    exploration: {rule: bayes-ucb, binned: false, sweeps: 2, quantile: 0.8, patience: 10, known: predictive, rollout: {horizon: 100, samples: 256, margin: 2, start: 50, veto: true}}
  full-information:                 # a reference, not a method: the EP posterior fed every
    kind: trust                     # learned agent's outcome on every task, greedy on them
    exploration: {rule: value-of-information, horizon: 1, binned: false, sweeps: 2}
    information: full
  oracle: {}
