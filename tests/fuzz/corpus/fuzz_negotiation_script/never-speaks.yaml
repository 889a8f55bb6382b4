name: never-speaks
description: >
  Bob never speaks; the coordinator's estimate of his views (`predicted`) stands for him, in the
  conflict candidate and in the fallback, and the transcript says so. The arm and the rover are
  stubborn: at the round limit the fallback decides, and Bob's estimate (the rover at 0.9) tips
  the mean to the rover (0.63 against 0.47); without it, it would be the arm (0.65 against 0.5).
negotiation: {strategy: zeuthen, max_rounds: 3, round_timeout: 0.2, deadline: 3.0, drop_after: 10}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: stubborn, utilities: {arm: 0.8, rover: 0.4, bob: 0.1}}
  - {id: rover, kind: robot, behaviour: stubborn, utilities: {arm: 0.5, rover: 0.6, bob: 0.1}}
  - {id: bob, kind: human, behaviour: silent, utilities: {arm: 0.1, rover: 0.9, bob: 0.2}, predicted: {arm: 0.1, rover: 0.9, bob: 0.2}}
expect:
  assignee: rover
  agreed: false
  reason: max_rounds
  events: [{event: predicted, agent: bob}]
