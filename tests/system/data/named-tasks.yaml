# One person asked at a (piped) terminal: the prompt names the dimensions and each task.
name: named-tasks
dimensions: 2
dimension_names: [precision, reach]
seed: 1
tasks: {count: 3, distribution: list, file: named-tasks.csv}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: 0.5}}
agents:
  - {id: pat, kind: human, capabilities: [0.5, 0.5], cost: {weights: 0.1}}
