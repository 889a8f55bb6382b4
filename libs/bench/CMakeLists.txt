# Benchmarks and lab tools on a team's bus. The distributed benchmarks of `trustalloc bench`
# (fit, e2e, scale, negotiation) and what they share: a bench team started as processes and
# joined as its task source (team.hpp), the DDS rig of scripted negotiations, which is also the
# dds transport of `trustalloc negotiate`. The lab's tools: the hostile participant of
# `trustalloc rogue` (rogue.hpp) and the listener of `trustalloc team status` (team_status.hpp).
# Each is an options struct and a function returning its result; printing is the CLI's.
find_package(fmt REQUIRED)
add_library(trustalloc_bench
  src/dds_negotiation.cpp
  src/e2e.cpp
  src/fit.cpp
  src/negotiation.cpp
  src/percentile.cpp
  src/rogue.cpp
  src/scale.cpp
  src/soak.cpp
  src/team.cpp
  src/team_status.cpp
)
add_library(trustalloc::bench ALIAS trustalloc_bench)
target_include_directories(trustalloc_bench PUBLIC include)
target_link_libraries(trustalloc_bench PUBLIC trustalloc::core trustalloc::dds trustalloc::launch
                                              nlohmann_json::nlohmann_json
                                       PRIVATE trustalloc::config trustalloc::report fmt::fmt
                                               trustalloc_warnings)
