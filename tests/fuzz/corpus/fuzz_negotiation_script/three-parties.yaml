name: three-parties
description: >
  Three parties, three opening proposals. The conflict candidate (the fallback's: mean E 0.63) is
  the rover, worth 0.5, 0.9 and 0.5 to the arm, the rover and Alice. Gains over those: the arm's
  proposal 0.4 × -0.7 × -0.4, Alice's -0.4 × -0.3 × 0.4, the rover's 0 × 0 × 0. The two that
  leave two parties below their conflict utility concede first, the one asking more of them
  (the arm's, |0.112| > |0.048|) before the other: the arm concedes to the rover in round 2,
  Alice in round 3, and all agree on the rover.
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
