name: individually-rational
description: >
  Nobody proposes the crane, yet it is the fallback's candidate (mean E 0.6 against 0.55 and 0.55)
  and so every party's conflict utility. The rover is designated in round 2 (its camp is the
  smaller of two equally bad ones); the arm's proposal is worth 0.3 to it, below its conflict
  utility 0.7, so it moves to the crane instead. In round 3 the arm's camp concedes to the crane
  too: nobody ends below what the fallback would give it.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.9, rover: 0.3, crane: 0.7}}
  - {id: rover, kind: robot, utilities: {arm: 0.3, rover: 0.9, crane: 0.7}}
  - {id: crane, kind: robot, utilities: {arm: 0.45, rover: 0.45, crane: 0.4}}
expect:
  assignee: crane
  agreed: true
  rounds: 3
  events: [{event: concession, agent: rover}]
  absent: [{event: override}]
