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
    kind: robot
    capabilities: [0.55, 0.75]
    person: {f0: 0.2}
methods:
  trust: {}
time: {shift_minutes: 60}
