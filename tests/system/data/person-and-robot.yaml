# A person whose answers come from outside (trust-agent --outcomes-from-stdin) and a weaker,
# dearer robot: every task goes to the person first; what the person refuses, the robot does.
name: person-and-robot
dimensions: 2
seed: 1
tasks: {count: 5, distribution: uniform}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: 0.5}}
agents:
  - id: pat
    kind: human
    capabilities: [0.9, 0.9]
    belief: {lower: [0.89, 0.89], upper: [0.91, 0.91]}
    trust: {form: step, update: none}   # fixed: a failure does not move the allocation
    cost: {weights: 0.1}
  - id: bot
    kind: robot
    capabilities: [0.3, 0.3]
    belief: {lower: [0.29, 0.29], upper: [0.31, 0.31]}
    trust: {form: step, update: none}
    cost: {weights: 0.125}
team:
  human_trust: artificial   # everyone judges by the fixed beliefs above
  negotiation: {enabled: false}
