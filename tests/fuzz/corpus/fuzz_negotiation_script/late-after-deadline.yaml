name: late-after-deadline
description: >
  The rover answers 1.5 s after each call, past the 1 s deadline: the mediator decides by the
  fallback at the deadline, and the rover's reply, when it comes, is named late.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 2.0, deadline: 1.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, behaviour: {kind: late, delay: 1.5}, utilities: {arm: 0.3, rover: 0.6}}
expect:
  assignee: arm
  agreed: false
  rounds: 1
  events: [{event: missing, agent: rover}, {event: late, agent: rover}, {event: fallback}]
