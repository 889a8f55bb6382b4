name: tie
description: >
  Mirror-image utilities: the mean E ties, and the allocation rule's tie-break (fewest tasks,
  human first, lowest index) makes the arm the fallback's candidate, the conflict outcome. The
  rover's proposal leaves the arm below its conflict utility, the arm's leaves nobody below: the
  rover concedes. Deterministic.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.4}}
  - {id: rover, kind: robot, utilities: {arm: 0.4, rover: 0.8}}
expect:
  assignee: arm
  agreed: true
  rounds: 2
  events: [{event: concession, agent: rover}]
