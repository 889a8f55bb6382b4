name: crash-mid-negotiation
description: >
  Bob answers round 1 and then crashes (over DDS its participant is deleted). In round 2 his camp
  is the one designated (his proposal leaves the arm and the rover furthest below their conflict
  utility, their E for the rover), but he does not move. In round 3 his position is left out (a
  party that missed a round anchors no camp) and the arm concedes to the rover; Bob, silent for
  two rounds, is dropped (no candidate any more) and the two agree.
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
