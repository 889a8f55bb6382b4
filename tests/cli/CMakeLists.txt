# The trustalloc command run as a process, as users run it. `ctest -L cli`.
add_executable(cli_tests cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRUSTALLOC_BIN="$<TARGET_FILE:trustalloc>")
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main
                                        trustalloc_warnings)
add_dependencies(cli_tests trustalloc coordinator trust-agent task-source ros-bridge)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
