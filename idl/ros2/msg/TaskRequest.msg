# A task to allocate (ROS 2 client -> ros-bridge, /trustalloc/task_requests). docs/interop.md, "ROS 2".
string<=64 client_id      # who asks: echoed in the task's assignment and result
uint64 task_id            # unique across the team's sources
float64[<=64] requirements  # one per dimension, each in [0, 1]
float64 arrival           # shift minute it arrived (a scenario with time; else 0)
