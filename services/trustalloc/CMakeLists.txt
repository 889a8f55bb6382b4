# The `trustalloc` command line: simulate, converge, bench, team, negotiate.
add_executable(trustalloc
  main.cpp
  bench_command.cpp
  converge_command.cpp
  simulate_command.cpp
  cli_support.cpp
  team_command.cpp
  bench_team.cpp
  bench_e2e.cpp
  bench_scale.cpp
  negotiate_command.cpp
  negotiate_dds.cpp
  bench_negotiation.cpp
  security_command.cpp
  rogue_command.cpp
)
target_compile_definitions(trustalloc PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trustalloc PRIVATE trustalloc::config trustalloc::launch trustalloc::report trustalloc::dds trustalloc::service CLI11::CLI11
                                         trustalloc_warnings)
