# The team and its progress (ros-bridge -> /trustalloc/status).
string<=64 coordinator_id   # empty until a coordinator has been heard
uint32 dimensions           # the length every request's requirements must have
string<=64[<=128] agents    # the members, in team order
uint64 tasks_published
uint64 tasks_completed
uint64 tasks_pending
bool finished               # every task of a finite run is final
uint64 requests_bridged     # ROS 2 requests passed to the team
uint64 requests_rejected    # ROS 2 requests refused (on /trustalloc/rejections), or undecodable
