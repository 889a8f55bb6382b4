# One decision of the coordinator, as it is taken (ros-bridge -> /trustalloc/assignments).
uint64 task_id
string<=64 client_id      # the requesting ROS 2 client; empty: another source's task
string<=64 assignee
float64[<=64] requirements
bool agreed               # every agent preferred the assignee
uint64 sequence_number    # decisions in order, from 1
float64 arrival
