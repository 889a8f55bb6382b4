name: duplicates-and-garbage
description: >
  One party sends every reply twice, another sends a malformed reply (utilities not finite, an
  unknown candidate) before each good one. Both are named in the transcript and ignored.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: duplicate, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, behaviour: garbage, utilities: {arm: 0.3, rover: 0.6}}
expect:
  assignee: arm
  agreed: true
  rounds: 2
  events: [{event: duplicate, agent: arm}, {event: malformed}]
