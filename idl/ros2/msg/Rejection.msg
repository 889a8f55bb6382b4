# A request ros-bridge refused (-> /trustalloc/rejections); nothing else comes of it.
uint64 task_id
string<=64 client_id
string<=32 reason         # wrong_dimension, not_finite, out_of_range, unknown_source, duplicate
