# Faults on a shop floor (issue 5): the default team (two humans, two robots, negotiation) on
# three network namespaces, 500 tasks, three agent kills (kill -9) with restarts from SQLite, one
# coordinator kill (a hot standby takes over) and one link cut of 10 s. Run it with
#
#   trustalloc team run --scenario config/scenarios/faults.yaml --hosts 3 --rate 10 \
#       --summary faults.json --domain 137
#
# (root: the run makes and removes the namespaces ta137-h0..h2 and ta137-sw). Host 0 holds the
# coordinator, its standby and the task source; alice and arm run on host 1, bob and rover on
# host 2. `at` counts from the moment `team run` has started every process; the summary's
# `faults_injected` says when each fault happened and what the coordinator saw of it.
#
# Measured (2026-12-13, the command above, one run): 500 of 500 tasks in 50.2 s, tasks_lost 0,
# tasks_duplicated 0, no fallback. Agent kills declared lost 1.92, 1.70 and 2.00 s after the
# kill (liveliness lease 2 s); the standby took over 1.29 s after the coordinator kill (loss seen
# after 0.99 s); the cut: alice lost after 1.73 s and her task reallocated 0.51 s later (2.23 s
# after the cut; lease + grace = 2.5 s), arm lost after 1.82 s. Details: docs/reliability.md.
name: faults
description: "500 tasks on 3 hosts: 3 agent kills with restarts, a coordinator kill, a 10 s link cut"
dimensions: 2
runs: 1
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
team:
  negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}
  reallocation_grace: 0.5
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
  - {id: arm,   kind: robot, capabilities: [0.60, 0.30], belief: {lower: [0.55, 0.25], upper: [0.65, 0.35]}}
  - {id: rover, kind: robot, capabilities: [0.30, 0.55], belief: {lower: [0.25, 0.50], upper: [0.35, 0.60]}}
methods:
  trust: {}
  random: {}
  threshold: {}
  oracle: {}
faults:
  - {kill: bob, at: 5.0, restart_after: 3.0}
  - {kill: rover, at: 12.0, restart_after: 3.0}
  - {kill: coordinator, at: 20.0}
  - {cut: alice, at: 26.0, for: 10.0}      # host 1: alice and arm
  - {kill: bob, at: 42.0, restart_after: 3.0}
