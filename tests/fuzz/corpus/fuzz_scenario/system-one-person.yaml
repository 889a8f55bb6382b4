# One person whose outcomes come from outside (trust-agent --outcomes-from-stdin).
name: one-person
dimensions: 2
seed: 1
tasks: {count: 5, distribution: uniform}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: 0.5}}
agents:
  - {id: pat, kind: human, capabilities: [0.5, 0.5], cost: {weights: 0.1}}
