name: voter-not-candidate
description: >
  The operator takes part but is no candidate (`candidate: false`): it would value doing the task
  itself most (1.0) but proposes the arm. Its view counts in the fallback's mean: the arm (0.67
  against the rover's 0.47) is the conflict candidate, and the rover concedes to it.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5, operator: 0.0}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.7, operator: 0.0}}
  - {id: operator, kind: human, candidate: false, utilities: {arm: 0.9, rover: 0.2, operator: 1.0}}
expect:
  assignee: arm
  agreed: true
  rounds: 2
  events: [{event: concession, agent: rover}]
