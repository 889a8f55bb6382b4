name: crash-mid-negotiation
description: >
  Bob answers round 1 and then crashes (over DDS its participant is deleted). The arm and the
  rover go on without him (a party that missed a round anchors no camp): the arm's proposal has
  the smaller product of utilities (0.8 × 0.3 < 0.5 × 0.6), the arm concedes, and once Bob has
  missed two rounds he is dropped and the two agree.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0, drop_after: 2}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5, bob: 0.1}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.6, bob: 0.1}}
  - {id: bob, kind: human, behaviour: {kind: crash, rounds: 2}, utilities: {arm: 0.1, rover: 0.2, bob: 0.9}}
expect:
  assignee: rover
  agreed: true
  max_rounds: 3
  events: [{event: missing, agent: bob}, {event: dropped, agent: bob}]
