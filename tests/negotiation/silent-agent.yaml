name: silent-agent
description: >
  A party never answers; after two missed rounds it is dropped (and is no candidate any more) and
  the others agree without it: the rover concedes to the arm, the fallback's candidate.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0, drop_after: 2}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5, bob: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.6, bob: 0.1}}
  - {id: bob, kind: human, behaviour: silent, utilities: {arm: 0.1, rover: 0.1, bob: 0.9}}
expect:
  assignee: arm
  agreed: true
  max_rounds: 2
  events: [{event: missing, agent: bob}, {event: dropped, agent: bob}]
