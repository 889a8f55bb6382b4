name: crashed-favourite
description: >
  Bob, the arm's favourite and the conflict candidate, answers round 1 and crashes (over DDS his
  participant is deleted). The rover concedes to him in round 2, but Bob did not answer that
  round, so there is no agreement. Silent for two rounds he is dropped, and a dropped party is no
  candidate: the others settle without him, on the arm, since the rover gave itself up for good.
  The rover's conflict utility is now its E for itself (the fallback's choice without Bob): the
  transcript records that the agreement leaves it (and Bob) below it, as an override.
negotiation: {strategy: zeuthen, max_rounds: 8, round_timeout: 0.3, deadline: 4.0, drop_after: 2}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.6, rover: 0.5, bob: 0.9}}
  - {id: rover, kind: robot, utilities: {arm: 0.5, rover: 0.8, bob: 0.7}}
  - {id: bob, kind: human, behaviour: {kind: crash, rounds: 2}, utilities: {arm: 0.1, rover: 0.2, bob: 0.9}}
expect:
  assignee: arm
  agreed: true
  rounds: 4
  events: [{event: dropped, agent: bob}, {event: override, agent: rover}]
