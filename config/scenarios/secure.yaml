# The default team (config/scenarios/default.yaml) with DDS Security: every process joins with
# its own certificate, reads and writes only what its signed permissions allow, and everything on
# the wire is encrypted (docs/security.md). Make the credentials once, then run it:
#
#   build/bin/trustalloc security init --team config/scenarios/secure.yaml --out build/credentials/secure
#   build/bin/trustalloc team run --scenario config/scenarios/secure.yaml --summary secure.json
#
# Two adversaries run beside it (`adversaries:` below): an intruder without credentials and an
# impostor holding alice's, both forging tasks, assignments, coordinator status and outcomes in
# bob's name. The summary's `rogue_accepted` counts the samples of theirs that any team process
# accepted (docs/security.md): 0 here. The same file without `security:` shows what they do to a
# plain team. A rogue can also be started by hand while the team runs on domain 0:
#   build/bin/trustalloc rogue --scenario config/scenarios/secure.yaml --no-credentials
#   build/bin/trustalloc rogue --scenario config/scenarios/secure.yaml --as alice --victim bob
name: secure
description: "the default team (2 humans + 2 robots) with DDS Security"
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
  random: {}
  threshold: {}
  oracle: {}
adversaries:
  - {kind: intruder, victim: bob, at: 1.0, for: 4.0}
  - {kind: impostor, as: alice, victim: bob, at: 1.0, for: 4.0}
security:
  # Relative to this file: build/credentials/secure in the source tree.
  credentials: ../../build/credentials/secure
