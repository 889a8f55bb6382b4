name: refusals-in-one-round
description: >
  Alice and Bob, the two favourites, both refuse in round 1; their refusals race each other over
  DDS. The round is settled on the set of its replies: both refusals stand (the arm is left), and
  the one candidate left is decided in that round.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.5, alice: 0.9, bob: 0.8}}
  - {id: alice, kind: human, behaviour: refuse, utilities: {arm: 0.4, alice: 0.9, bob: 0.3}}
  - {id: bob, kind: human, behaviour: refuse, utilities: {arm: 0.4, alice: 0.3, bob: 0.9}}
expect:
  assignee: arm
  agreed: false
  reason: only_candidate
  rounds: 1
  events: [{event: refusal, agent: alice}, {event: refusal, agent: bob}]
  absent: [{event: malformed}, {event: missing}]
