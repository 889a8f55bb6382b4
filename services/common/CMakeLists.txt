# What every service main shares: config flags, the event loop, the Fast DDS ports of the nodes.
# Signals and logging are libs/launch's (launch/runtime.hpp), the handshake watch libs/dds's.
find_package(spdlog REQUIRED)
add_library(trustalloc_service
  src/agent_service.cpp
  src/coordinator_service.cpp
  src/runtime.cpp
  src/task_source_service.cpp
  src/ros_bridge_service.cpp
  src/service_config.cpp
)
add_library(trustalloc::service ALIAS trustalloc_service)
target_include_directories(trustalloc_service PUBLIC include)
target_link_libraries(trustalloc_service PUBLIC trustalloc::config trustalloc::dds trustalloc::launch trustalloc::node spdlog::spdlog
                                          CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json trustalloc_warnings)
