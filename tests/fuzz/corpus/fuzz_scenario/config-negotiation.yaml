# Humans (natural trust) and robots (artificial trust) who disagree on part of the tasks, and
# negotiate. The team of default.yaml, with two more sources of disagreement: bob only watches
# the robots (partial observation), and the rover keeps a narrow, wrong prior about alice.
# `trustalloc team run --scenario config/scenarios/negotiation.yaml --summary out.json`
# reports negotiations, rounds, agreements and fallbacks, and the team total reward against the
# same seed with negotiation off (the coordinator deciding alone by the fallback rule).
name: negotiation
description: "2 humans + 2 robots that disagree and negotiate (evidence exchange, then Zeuthen)"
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
kinds:
  human:
    cost: {weights: 0.25}
    trust: {form: step, update: fit, bins: 25}
  robot:
    cost: {weights: 0.125}
    trust: {form: step, update: fit, bins: 25}
team:
  human_trust: natural
  negotiation:
    strategy: evidence
    max_rounds: 6
    round_timeout: 0.5
    deadline: 3.0
    drop_after: 2
agents:
  - {id: alice, kind: human, capabilities: [0.55, 0.75]}
  - {id: bob,   kind: human, capabilities: [0.80, 0.45], observes: [arm, rover]}
  - {id: arm,   kind: robot, capabilities: [0.60, 0.30], belief: {lower: [0.55, 0.25], upper: [0.65, 0.35]}}
  - {id: rover, kind: robot, capabilities: [0.30, 0.55], belief: {lower: [0.25, 0.50], upper: [0.35, 0.60]}}
methods:
  trust: {}
