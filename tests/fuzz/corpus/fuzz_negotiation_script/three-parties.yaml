name: three-parties
description: >
  Three parties, three opening proposals. Products of utilities: arm 0.9 × 0.2 × 0.1 = 0.018,
  alice 0.1 × 0.6 × 0.9 = 0.054, rover 0.5 × 0.9 × 0.5 = 0.225. The arm's camp concedes first (to
  the rover, its better alternative), then Alice's: all agree on the rover in round 3.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.9, rover: 0.5, alice: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.2, rover: 0.9, alice: 0.6}}
  - {id: alice, kind: human, utilities: {arm: 0.1, rover: 0.5, alice: 0.9}}
expect:
  assignee: rover
  agreed: true
  rounds: 3
  events: [{event: concession, agent: arm}, {event: concession, agent: alice}]
