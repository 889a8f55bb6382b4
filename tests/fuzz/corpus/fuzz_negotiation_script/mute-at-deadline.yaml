name: mute-at-deadline
description: >
  Bob never answers and, with drop_after 100, is never dropped for it. The arm and the rover agree
  from round 1, but a party that has not answered blocks an agreement, until the deadline: then he
  is dropped as silent in the last round and the two agree. The deadline fallback is for real
  disagreement.
negotiation: {strategy: zeuthen, max_rounds: 20, round_timeout: 0.3, deadline: 1.0, drop_after: 100}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5, bob: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.7, rover: 0.6, bob: 0.1}}
  - {id: bob, kind: human, behaviour: silent, utilities: {arm: 0.1, rover: 0.1, bob: 0.9}}
expect:
  assignee: arm
  agreed: true
  reason: agreement
  events: [{event: missing, agent: bob}, {event: dropped, agent: bob}]
  absent: [{event: fallback}]
