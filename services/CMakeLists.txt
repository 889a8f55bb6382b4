# Thin mains. Each service directory is one executable in build/bin/.
add_subdirectory(common)

add_executable(coordinator coordinator/main.cpp)
target_link_libraries(coordinator PRIVATE trustalloc::service trustalloc::node trustalloc_warnings)

add_executable(trust-agent trust_agent/main.cpp)
target_link_libraries(trust-agent PRIVATE trustalloc::service trustalloc::node trustalloc_warnings)

add_executable(task-source task_source/main.cpp)
target_link_libraries(task-source PRIVATE trustalloc::service trustalloc_warnings)

add_executable(ros-bridge ros_bridge/main.cpp)
target_link_libraries(ros-bridge PRIVATE trustalloc::service trustalloc_warnings)

add_subdirectory(trustalloc)
