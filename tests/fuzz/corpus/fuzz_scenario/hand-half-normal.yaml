name: wide
dimensions: 1
tasks: {count: 3, distribution: half_normal, sigma: [2.5]}
outcome: {model: logistic, eta: 0.5}
reward: {success: {weights: 1}}
agents:
  - {id: a, kind: human, capabilities: [0.5], cost: {weights: 0.2}}
  - {id: b, kind: robot, capabilities: [0.7], cost: {weights: 0.1}}
