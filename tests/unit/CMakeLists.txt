# Unit tests: no network, no processes, milliseconds. `ctest -L unit`.
add_executable(unit_tests
  agent_node_test.cpp
  agent_store_test.cpp
  coordinator_node_test.cpp
  allocation_test.cpp
  belief_replica_test.cpp
  bridge_logic_test.cpp
  belief_update_test.cpp
  bound_fit_test.cpp
  capacity_test.cpp
  execution_queue_test.cpp
  exploration_test.cpp
  natural_trust_test.cpp
  open_ended_test.cpp
  negotiation_property_test.cpp
  negotiation_test.cpp
  peer_learners_test.cpp
  scenario_loader_test.cpp
  team_logic_test.cpp
  team_summary_test.cpp
  standby_test.cpp
  simulation_test.cpp
  svg_plot_test.cpp
  trust_test.cpp
  types_test.cpp
  work_forecast_test.cpp
)
target_compile_definitions(unit_tests PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRUSTALLOC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(unit_tests PRIVATE trustalloc::core trustalloc::config trustalloc::report trustalloc::store trustalloc::node trustalloc::dds
                                         trustalloc_test_support GTest::gtest_main
                                         trustalloc_warnings)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
