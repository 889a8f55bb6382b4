name: deadlock-fallback
description: Two stubborn parties never concede; at the round limit the mediator decides by the fallback rule.
negotiation: {strategy: zeuthen, max_rounds: 4, round_timeout: 0.3, deadline: 5.0}
task: {requirements: [0.5, 0.5]}
agents:
  - {id: arm, kind: robot, behaviour: stubborn, utilities: {arm: 0.8, rover: 0.4}}
  - {id: rover, kind: robot, behaviour: stubborn, utilities: {arm: 0.5, rover: 0.6}}
expect:
  assignee: arm        # mean E: arm 0.65, rover 0.50
  agreed: false
  rounds: 4
  events: [{event: fallback}]
