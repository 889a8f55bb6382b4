find_package(GTest REQUIRED)
include(GoogleTest)

# Builders shared by the tests (make_task, make_scenario, ...).
add_library(trustalloc_test_support INTERFACE)
target_include_directories(trustalloc_test_support INTERFACE support)

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(negotiation)
if(TRUSTALLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(docker)
add_subdirectory(component)
add_subdirectory(system)
add_subdirectory(security)
