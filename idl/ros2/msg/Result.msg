# A task's final state (ros-bridge -> /trustalloc/results).
uint64 task_id
string<=64 client_id      # as in Assignment
string<=64 assignee       # who did it
bool success
bool missed               # it waited past its deadline and was never executed
bool agreed
uint64 sequence_number
