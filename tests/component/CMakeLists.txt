# Component tests: real Fast DDS participants inside one process, each test on its own private
# domain (150–199; the ROS 2 bridge's 224–225; arrival order 210) so that parallel ctest runs never see each other. `ctest -L component`.
add_executable(component_tests
  bus_round_trip_test.cpp
  bus_validation_test.cpp
  bus_undecodable_test.cpp
  bus_direct_test.cpp
  bus_discovery_test.cpp
  bus_unregister_test.cpp
  key_only_payload_test.cpp
  arrival_order_test.cpp
  bus_logging_test.cpp
  ros_bridge_test.cpp
  event_loop_test.cpp
  topics_test.cpp
)
target_compile_definitions(component_tests PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(component_tests PRIVATE trustalloc::dds trustalloc::config trustalloc::service trustalloc_idl trustalloc_ros2_idl
                                              fastrtps fastcdr GTest::gtest_main
                                              trustalloc_test_support trustalloc_warnings)
gtest_discover_tests(component_tests PROPERTIES LABELS component DISCOVERY_TIMEOUT 60)
# key_only_payload_test.cpp tests the bus's type support (libs/dds/src/guarded_type.hpp) itself.
target_include_directories(component_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/dds/src)
