name: concede-after-k
description: >
  The arm should concede in round 2 but holds out for two rounds; the rover, seeing the arm hold
  out when it was its turn, concedes instead in round 3.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: {kind: concede_after, rounds: 2}, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.6}}
expect:
  assignee: arm
  agreed: true
  rounds: 3
  events: [{event: concession, agent: rover}]
