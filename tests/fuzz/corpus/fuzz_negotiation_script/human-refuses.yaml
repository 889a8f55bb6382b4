name: human-refuses
description: >
  Everyone's favourite is Alice, who refuses the task once it is offered to her; the negotiation
  goes on without her as a candidate and the others settle on the arm.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.6, rover: 0.4, alice: 0.9}}
  - {id: rover, kind: robot, utilities: {arm: 0.5, rover: 0.45, alice: 0.9}}
  - {id: alice, kind: human, behaviour: refuse, utilities: {arm: 0.7, rover: 0.3, alice: 0.8}}
expect:
  assignee: arm
  agreed: true
  rounds: 2
  events: [{event: refusal, agent: alice}]
