# Running a team as processes: spawning and reaping them, network namespaces for a multi-host
# lab, the faults a scenario injects, the hostile processes it starts, what a killed one leaves in
# /dev/shm, and `team run` putting it all together (team_run.hpp); and the other side, how such a
# process stops on SIGTERM and logs (runtime.hpp). Used by `trustalloc team run`, the benches,
# the services and the tests; no DDS here.
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
add_library(trustalloc_launch
  src/adversaries.cpp
  src/fault_injection.cpp
  src/netns.cpp
  src/process.cpp
  src/runtime.cpp
  src/shared_memory.cpp
  src/team_run.cpp
)
add_library(trustalloc::launch ALIAS trustalloc_launch)
target_include_directories(trustalloc_launch PUBLIC include)
target_link_libraries(trustalloc_launch PUBLIC trustalloc::config trustalloc::report
                                               nlohmann_json::nlohmann_json spdlog::spdlog
                                        PRIVATE fmt::fmt trustalloc_warnings)
