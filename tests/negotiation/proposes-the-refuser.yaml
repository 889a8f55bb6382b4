name: proposes-the-refuser
description: >
  In round 1 the arm proposes Alice while Alice refuses. The arm answered on time: its proposal
  is counted (the candidate left in that round), it is not missing, and with drop_after 1 it is
  not dropped; next round it proposes afresh. The arm is the conflict candidate (mean E 0.5
  against the rover's 0.47): the rover concedes to it in round 3.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0, drop_after: 1}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.6, rover: 0.5, alice: 0.9}}
  - {id: rover, kind: robot, utilities: {arm: 0.5, rover: 0.7, alice: 0.4}}
  - {id: alice, kind: human, behaviour: refuse, utilities: {arm: 0.4, rover: 0.2, alice: 0.9}}
expect:
  assignee: arm
  agreed: true
  rounds: 3
  events: [{event: refusal, agent: alice}, {event: concession, agent: rover}]
  absent: [{event: missing, agent: arm}, {event: malformed, agent: arm}, {event: dropped, agent: arm}, {event: late}]
