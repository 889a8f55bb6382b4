name: late-after-deadline
description: >
  The rover answers 1.5 s after each call, past the 1 s deadline. At the deadline a party that has
  not answered blocks nothing: the rover is dropped, the arm alone agrees, and the rover's reply,
  when it comes, is named late.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 2.0, deadline: 1.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, behaviour: {kind: late, delay: 1.5}, utilities: {arm: 0.3, rover: 0.6}}
expect:
  assignee: arm
  agreed: true
  rounds: 1
  events: [{event: missing, agent: rover}, {event: dropped, agent: rover}, {event: late, agent: rover}]
