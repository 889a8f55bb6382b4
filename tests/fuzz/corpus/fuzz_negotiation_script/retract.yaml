name: retract
description: >
  The arm concedes its own candidacy to the rover in round 2, then in round 3 proposes itself
  again. The mediator refuses the retraction (it names it in the transcript and keeps the arm's
  concession); a retraction is no answer, so the arm agrees to nothing in round 3. Alice concedes
  in round 3; all three propose the rover in round 4.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: retract, utilities: {arm: 0.9, rover: 0.5, alice: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.2, rover: 0.9, alice: 0.6}}
  - {id: alice, kind: human, utilities: {arm: 0.1, rover: 0.5, alice: 0.9}}
expect:
  assignee: rover
  agreed: true
  rounds: 4
  events: [{event: retraction, agent: arm}, {event: missing, agent: arm}, {event: concession, agent: alice}]
