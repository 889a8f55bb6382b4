name: everyone-refuses
description: >
  The operator is a voter, no candidate. Alice and Bob, the only candidates, refuse in the same
  round (round 2, once each is named). They would leave nobody: the one the fallback rule picks
  among them (Alice, mean E 0.70 against Bob's 0.53) is overruled, whichever refusal arrived
  first, and as the one candidate left she is decided in that round.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: operator, kind: human, candidate: false, utilities: {alice: 0.9, bob: 0.6, operator: 0.0}}
  - {id: alice, kind: human, behaviour: refuse, utilities: {alice: 0.5, bob: 0.6, operator: 0.0}}
  - {id: bob, kind: human, behaviour: refuse, utilities: {alice: 0.7, bob: 0.4, operator: 0.0}}
expect:
  assignee: alice
  agreed: false
  reason: only_candidate
  rounds: 2
  events: [{event: refusal, agent: alice}, {event: refusal, agent: bob}]
