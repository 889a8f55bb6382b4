# The service nodes: a process's lifecycle (assembly, resume, persist-before-publish, republish)
# as classes driven through a narrow port, so that it is tested without DDS or processes. The
# Fast DDS ports and the event-loop wiring are in services/common.
find_package(spdlog REQUIRED)
add_library(trustalloc_node src/agent_node.cpp src/coordinator_node.cpp)
add_library(trustalloc::node ALIAS trustalloc_node)
target_include_directories(trustalloc_node PUBLIC include)
target_link_libraries(trustalloc_node PUBLIC trustalloc::core trustalloc::store trustalloc::report spdlog::spdlog PRIVATE trustalloc_warnings)
