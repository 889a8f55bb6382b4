name: two-party-concession
description: >
  Each party's conflict utility is its E for the candidate the fallback rule would pick: the rover
  (mean E 0.65 against the arm's 0.5), worth 0.5 to the arm and 0.7 to the rover. The arm's
  proposal would leave the rover 0.5 below its conflict utility (product of gains
  (0.8 - 0.5) (0.2 - 0.7) < 0); the rover's leaves nobody below (0 × 0): the arm concedes in
  round 2, to a candidate worth exactly its conflict utility.
negotiation: {strategy: zeuthen, max_rounds: 6, round_timeout: 0.3, deadline: 3.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, utilities: {arm: 0.8, rover: 0.5}}
  - {id: rover, kind: robot, utilities: {arm: 0.2, rover: 0.7}}
expect:
  assignee: rover
  agreed: true
  rounds: 2
  events: [{event: concession, agent: arm}]
