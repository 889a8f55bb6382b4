# A person in the loop over a shift (trust-agent --outcomes-from-stdin with --time-scale) and a
# robot as able but dearer: the coordinator prefers the person while she is rested and gives the
# robot the work once she says she is exhausted (a self-report, "load 9", carried to the
# coordinator in her next outcome).
name: person-on-shift
dimensions: 2
seed: 1
tasks: {count: 60, distribution: list, file: person-on-shift.csv}   # every task 0.8, 0.8
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: 0.5}}
agents:
  - id: pat
    kind: human
    capabilities: [0.9, 0.9]
    belief: {lower: [0.89, 0.89], upper: [0.91, 0.91]}
    trust: {form: step, update: none}   # fixed: only her capacity moves the allocation
    cost: {weights: 0}
  - id: bot
    kind: robot
    capabilities: [0.9, 0.9]
    belief: {lower: [0.89, 0.89], upper: [0.91, 0.91]}
    trust: {form: step, update: none}
    cost: {weights: 0.45}
team:
  human_trust: artificial   # everyone judges by the fixed beliefs above
  negotiation: {enabled: false}
time:
  shift_minutes: 30
  mean_gap: 2.0
  # A tired person's effective capability drops by 0.5·F; a shift may start anywhere from rested
  # to exhausted (the filter's prior).
  capacity: {kappa_f: 0.5, f0_max: 1.0}
