name: concede-after-k
description: >
  Three camps; the conflict candidate is the rover (mean E 0.63). The arm's proposal and Alice's
  each leave two parties below their conflict utility; the arm's asks more of them, so the arm is
  designated in round 2. It holds out for two rounds; seeing that, the others designate Alice's
  camp in round 3, and she concedes to the rover. The arm, a holdout, never moves: the round
  limit decides, by the fallback rule, the rover.
negotiation: {strategy: zeuthen, max_rounds: 5, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: {kind: concede_after, rounds: 2}, utilities: {arm: 0.9, rover: 0.5, alice: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.2, rover: 0.9, alice: 0.6}}
  - {id: alice, kind: human, utilities: {arm: 0.1, rover: 0.5, alice: 0.9}}
expect:
  assignee: rover
  agreed: false
  reason: max_rounds
  events: [{event: concession, agent: alice}]
