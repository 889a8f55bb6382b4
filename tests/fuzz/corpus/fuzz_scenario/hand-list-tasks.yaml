name: list
dimensions: 2
tasks: {count: 3, distribution: list, file: tasks.csv}
outcome: {model: logistic}
reward: {success: {weights: [1, 1]}}
agents:
  - {id: a, kind: robot, capabilities: [0.5, 0.5], cost: {weights: [0, 0]}}
