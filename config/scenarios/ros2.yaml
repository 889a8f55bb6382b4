# The default team taking its tasks from ROS 2 nodes (docs/interop.md, "ROS 2"): they submit on
# the ROS 2 topic /trustalloc/task_requests, and `ros-bridge` passes each valid request on as the
# declared source `ros-bridge`. `trustalloc team run` starts the bridge because the scenario
# declares its source, and no task source of its own (the scenario does not declare
# `task-source`); it ends once `tasks.count` tasks are done.
name: ros2
description: "2 humans + 2 robots, tasks from ROS 2 nodes through ros-bridge"
dimensions: 2
runs: 1
seed: 1
sources: [ros-bridge]
tasks:
  count: 20
  distribution: half_normal
  sigma: [0.40, 0.495]
outcome:
  model: logistic
  eta: 0.02
reward:
  success: {weights: [0.5, 0.5]}
  failure: {weights: [0, 0]}
allocation:
  tolerance: 0
team:
  negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}
kinds:
  human:
    cost: {weights: 0.25}
    trust: {form: step, update: fit, bins: 25}
  robot:
    cost: {weights: 0.125}
    trust: {form: step, update: fit, bins: 25}
agents:
  - {id: alice, kind: human, capabilities: [0.55, 0.75]}
  - {id: bob,   kind: human, capabilities: [0.80, 0.45]}
  - {id: arm,   kind: robot, capabilities: [0.60, 0.30], belief: {lower: [0.55, 0.25], upper: [0.65, 0.35]}}
  - {id: rover, kind: robot, capabilities: [0.30, 0.55], belief: {lower: [0.25, 0.50], upper: [0.35, 0.60]}}
methods:
  trust: {}
