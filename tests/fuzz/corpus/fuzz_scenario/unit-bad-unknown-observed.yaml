name: good
dimensions: 2
tasks: {count: 20, distribution: list, file: tasks.csv}
outcome: {model: logistic, eta: 0.02}
reward:
  success: {weights: [0.5, 0.5]}
kinds:
  robot: {cost: {weights: 0.125}}
agents:
  - id: r1
    kind: robot
    capabilities: [0.7, 0.4]
  - id: r2
    kind: robot
    capabilities: [0.5, 0.4]
    observes: [r1, r3]
