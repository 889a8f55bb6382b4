name: unanimity
description: Everyone prefers the arm from the start; no concession is needed.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.4, 0.6]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.4, alice: 0.3}}
  - {id: rover, kind: robot, utilities: {arm: 0.7, rover: 0.5, alice: 0.2}}
  - {id: alice, kind: human, utilities: {arm: 0.9, rover: 0.1, alice: 0.6}}
expect:
  assignee: arm
  agreed: true
  rounds: 1
