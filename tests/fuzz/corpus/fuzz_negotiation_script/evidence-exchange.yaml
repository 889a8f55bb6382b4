name: evidence-exchange
description: >
  The arm has watched the rover fail at tasks like this one (40 outcomes); the rover has no
  record of itself and believes it is strong. After the exchange of evidence both read the arm's
  bounds of the rover, re-evaluate, and agree on the arm without a concession.
negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.6]}
agents:
  - id: arm
    kind: robot
    trust: {form: step}
    beliefs:
      arm: {lower: 0.7, upper: 0.9, observations: 30}
      rover: {lower: 0.2, upper: 0.4, observations: 40}
  - id: rover
    kind: robot
    trust: {form: step}
    beliefs:
      arm: {lower: 0.5, upper: 0.7, observations: 5}
      rover: {lower: 0.8, upper: 1.0, observations: 0}
expect:
  assignee: arm
  agreed: true
  rounds: 2
  events: [{event: reevaluation, agent: rover}]
