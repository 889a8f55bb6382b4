# DDS Security (docs/security.md): credentials from `trustalloc security init` in a temporary
# directory, secured buses and processes on private domains 193–199, 186, 188, 189 and 219, a rogue and an impostor, a
# capture of the loopback traffic. `ctest -L security`.
add_executable(security_tests security_fixture.cpp secure_bus_test.cpp secure_capture_test.cpp
                              secure_revocation_test.cpp secure_startup_test.cpp secure_team_test.cpp)
target_compile_definitions(security_tests PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRUSTALLOC_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_include_directories(security_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/component)
target_link_libraries(security_tests PRIVATE trustalloc::dds trustalloc::config nlohmann_json::nlohmann_json
                                             GTest::gtest_main trustalloc_test_support trustalloc_warnings)
add_dependencies(security_tests trustalloc coordinator trust-agent task-source)
# RUN_SERIAL: a secured team shares the two cores with nothing else. Under load, a secured team
# with an impostor present was seen to crawl (5 of ~24 runs; 45 of 300 tasks in 90 s; docs/security.md, known
# limits) — measured, not hidden: the test still requires every task done.
gtest_discover_tests(security_tests PROPERTIES LABELS security RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
