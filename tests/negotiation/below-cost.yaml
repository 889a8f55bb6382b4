name: below-cost
description: >
  Costs above the rewards: every E is negative. Each party's conflict utility is its E for the
  fallback's candidate, the rover (mean E -0.25 against the arm's -0.35). The arm's proposal
  would leave the rover 0.4 below its conflict utility; the rover's leaves nobody below: the arm
  concedes. (Utilities clamped to a small positive number would tie here and make the rover, the
  better candidate, concede.)
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: -0.1, rover: -0.3}}
  - {id: rover, kind: robot, utilities: {arm: -0.6, rover: -0.2}}
expect:
  assignee: rover
  agreed: true
  rounds: 2
  events: [{event: concession, agent: arm}]
  absent: [{event: override}]
