name: two-party-concession
description: >
  The arm would lose (0.8 - 0.5) / 0.8 = 37.5 % of its proposal's value by accepting the rover's,
  the rover (0.6 - 0.3) / 0.6 = 50 %: the arm has less to lose and concedes in round 2 (equally:
  the arm's proposal has the smaller product of utilities, 0.8 × 0.3 < 0.5 × 0.6).
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.6}}
expect:
  assignee: rover
  agreed: true
  rounds: 2
  events: [{event: concession, agent: arm}]
