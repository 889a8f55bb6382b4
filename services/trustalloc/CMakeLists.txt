# The `trustalloc` command line: simulate, converge, bench, team, negotiate, security, rogue.
# Command wiring: options, parsing, printing, exit codes. The benches, `rogue` and the listening
# of `team status` are libs/bench, `team run` is libs/launch, `security` libs/dds.
add_executable(trustalloc
  main.cpp
  bench_command.cpp
  bench_e2e_command.cpp
  bench_negotiation_command.cpp
  bench_scale_command.cpp
  bench_soak_command.cpp
  converge_command.cpp
  simulate_command.cpp
  cli_support.cpp
  team_command.cpp
  negotiate_command.cpp
  security_command.cpp
  rogue_command.cpp
)
target_compile_definitions(trustalloc PRIVATE
  TRUSTALLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trustalloc PRIVATE trustalloc::bench trustalloc::config trustalloc::launch trustalloc::report trustalloc::dds trustalloc::service CLI11::CLI11
                                         trustalloc_warnings)
