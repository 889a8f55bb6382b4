# Running a team as processes: spawning and reaping them, network namespaces for a multi-host
# lab, the faults a scenario injects, the hostile processes it starts. Used by `trustalloc team
# run` and the benches; no DDS here.
add_library(trustalloc_launch src/adversaries.cpp src/fault_injection.cpp src/netns.cpp src/process.cpp)
add_library(trustalloc::launch ALIAS trustalloc_launch)
target_include_directories(trustalloc_launch PUBLIC include)
target_link_libraries(trustalloc_launch PUBLIC trustalloc::config nlohmann_json::nlohmann_json
                                        PRIVATE trustalloc_warnings)
