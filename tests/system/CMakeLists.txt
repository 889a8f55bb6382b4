# System tests: the real processes (coordinator, trust-agents, task source) over DDS on this
# machine, each test on its own domain id. `ctest -L system`.
add_executable(system_tests team_run_test.cpp team_status_test.cpp rogue_publisher_test.cpp
                            stdin_agent_test.cpp agent_restart_test.cpp
                            reallocation_test.cpp failover_test.cpp faults_test.cpp bench_e2e_test.cpp
                            scale_test.cpp cyclone_client_test.cpp ros_bridge_test.cpp
                            team_up_test.cpp soak_test.cpp
                            instance_limits_test.cpp)
target_compile_definitions(system_tests PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRUSTALLOC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(system_tests PRIVATE trustalloc::core trustalloc::config trustalloc::dds trustalloc::launch trustalloc::store trustalloc::service trustalloc_idl fastrtps
                                           fastcdr nlohmann_json::nlohmann_json trustalloc_test_support
                                           GTest::gtest_main trustalloc_warnings)
add_dependencies(system_tests trustalloc coordinator trust-agent task-source ros-bridge)
gtest_discover_tests(system_tests TEST_FILTER "-Soak.*:BenchE2e.Secured*"
                     PROPERTIES LABELS system DISCOVERY_TIMEOUT 60)
# RUN_SERIAL: the soak measures loss and memory on a machine with time for its processes; the
# secured bench is a secured team, run alone as the security tests are. Beside
# a 100-agent test a process can get no CPU for longer than its peers' lease (3 s); the peer
# drops it, and Fast DDS 2.9.1 does not always match the pair's endpoints again once it is back
# (docs/reliability.md, "A process stalled past its lease"): a source's stream stops for good.
gtest_discover_tests(system_tests TEST_FILTER "Soak.*:BenchE2e.Secured*"
                     PROPERTIES LABELS system RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
