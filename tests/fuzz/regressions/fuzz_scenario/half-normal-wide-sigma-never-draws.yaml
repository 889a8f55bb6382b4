# Accepted by the loader, but TaskGenerator::next() redraws until all 8 |N(0,1)|*100 <= 1: p ~ 1e-17.
name: wide
dimensions: 8
tasks: {count: 3, distribution: half_normal, sigma: [100, 100, 100, 100, 100, 100, 100, 100]}
outcome: {model: logistic}
reward: {success: {weights: 1}}
agents:
  - {id: a, kind: robot, capabilities: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5], cost: {weights: 0.1}}
