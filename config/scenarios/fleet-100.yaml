# A fleet of 100: 20 operators and 80 robots of four models (20 AMRs, 20 arms, 20 drones, 20 carts)
# sharing one stream of 1,000 tasks in two capability dimensions, lockstep (one task at a time,
# every view current: the same decisions as `simulate`), negotiating disagreements by the
# evidence strategy. Robots of a model share capabilities and come with the same datasheet, a
# narrow prior; the operators are learned from scratch. The agents are those that `trustalloc
# bench scale` measures at N = 100 (libs/bench/src/scale.cpp writes the same fleet for any N);
# this file runs that fleet on its own, 101 processes:
#   build/bin/trustalloc team run --scenario config/scenarios/fleet-100.yaml --summary fleet.json
name: fleet-100
description: "20 humans + 80 robots of 4 models, datasheet priors, negotiating, lockstep"
dimensions: 2
runs: 1
seed: 3
tasks:
  count: 1000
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
    cost: {weights: 0.25}          # people cost twice as much as robots per unit of difficulty
    trust: {update: fit, bins: 25}
  robot:
    cost: {weights: 0.125}
    trust: {update: fit, bins: 25}
team:
  max_in_flight: 1
  staleness: 0
  negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}
agents:
  # The operators: people, learned from scratch (no prior).
  - {id: op01, kind: human, capabilities: [0.40, 0.65]}
  - {id: op02, kind: human, capabilities: [0.75, 0.80]}
  - {id: op03, kind: human, capabilities: [0.60, 0.45]}
  - {id: op04, kind: human, capabilities: [0.45, 0.60]}
  - {id: op05, kind: human, capabilities: [0.80, 0.75]}
  - {id: op06, kind: human, capabilities: [0.65, 0.40]}
  - {id: op07, kind: human, capabilities: [0.50, 0.55]}
  - {id: op08, kind: human, capabilities: [0.85, 0.70]}
  - {id: op09, kind: human, capabilities: [0.70, 0.85]}
  - {id: op10, kind: human, capabilities: [0.55, 0.50]}
  - {id: op11, kind: human, capabilities: [0.40, 0.65]}
  - {id: op12, kind: human, capabilities: [0.75, 0.80]}
  - {id: op13, kind: human, capabilities: [0.60, 0.45]}
  - {id: op14, kind: human, capabilities: [0.45, 0.60]}
  - {id: op15, kind: human, capabilities: [0.80, 0.75]}
  - {id: op16, kind: human, capabilities: [0.65, 0.40]}
  - {id: op17, kind: human, capabilities: [0.50, 0.55]}
  - {id: op18, kind: human, capabilities: [0.85, 0.70]}
  - {id: op19, kind: human, capabilities: [0.70, 0.85]}
  - {id: op20, kind: human, capabilities: [0.55, 0.50]}
  # 20 mobile robots (AMRs): strong in the second dimension; datasheet ±0.05 around [0.35, 0.70].
  - {id: amr01, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr02, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr03, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr04, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr05, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr06, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr07, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr08, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr09, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr10, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr11, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr12, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr13, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr14, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr15, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr16, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr17, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr18, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr19, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  - {id: amr20, kind: robot, capabilities: [0.35, 0.70], belief: {lower: [0.30, 0.65], upper: [0.40, 0.75]}}
  # 20 arms: strong in the first; datasheet ±0.05 around [0.75, 0.35].
  - {id: arm01, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm02, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm03, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm04, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm05, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm06, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm07, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm08, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm09, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm10, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm11, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm12, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm13, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm14, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm15, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm16, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm17, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm18, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm19, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  - {id: arm20, kind: robot, capabilities: [0.75, 0.35], belief: {lower: [0.70, 0.30], upper: [0.80, 0.40]}}
  # 20 drones: middling in both; datasheet ±0.05 around [0.55, 0.55].
  - {id: drone01, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone02, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone03, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone04, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone05, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone06, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone07, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone08, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone09, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone10, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone11, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone12, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone13, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone14, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone15, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone16, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone17, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone18, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone19, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  - {id: drone20, kind: robot, capabilities: [0.55, 0.55], belief: {lower: [0.50, 0.50], upper: [0.60, 0.60]}}
  # 20 carts: weak in both, cheap; datasheet ±0.05 around [0.30, 0.40].
  - {id: cart01, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart02, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart03, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart04, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart05, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart06, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart07, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart08, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart09, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart10, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart11, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart12, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart13, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart14, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart15, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart16, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart17, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart18, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart19, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
  - {id: cart20, kind: robot, capabilities: [0.30, 0.40], belief: {lower: [0.25, 0.35], upper: [0.35, 0.45]}}
