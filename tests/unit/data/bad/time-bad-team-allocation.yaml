name: good
dimensions: 2
tasks: {count: 20, distribution: uniform}
outcome: {model: logistic, eta: 0.02}
reward:
  success: {weights: [0.5, 0.5]}
kinds:
  robot: {cost: {weights: 0.125}}
agents:
  - id: r1
    kind: robot
    capabilities: [0.7, 0.4]
  - id: h1
    kind: human
    capabilities: [0.55, 0.75]
    cost: {weights: [0.3, 0.3], bias: 0.01}
    trust: {form: natural, update: natural, natural: {beta: 40, zeta: [1, 2]}}
methods:
  trust: {}
  capacity: {}
time:
  shift_minutes: 60
  team_allocation: greedy
