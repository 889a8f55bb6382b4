#pragma once
/// `trustalloc bench soak`: an open-ended team under a steady load for a long time. The
/// coordinator and the agents run as `trustalloc team up`; tasks come from two sources at once,
/// half the rate each: the team's own `task-source` (Fast DDS) and the Cyclone DDS client of
/// examples/cyclone_client. Every process's resident memory is read as it runs. The result says
/// whether a task was lost or done twice, and how much each process grew from minute 5 (half the
/// run, when shorter than 10 minutes) to the end.

#include <nlohmann/json.hpp>

#include <string>

namespace trustalloc::bench {

struct SoakOptions {
  std::string scenario;    ///< an open-ended scenario declaring task-source and cyclone-client
  std::string source_dir;  ///< the source tree: examples/cyclone_client is built from it
  std::string client;      ///< a built trustalloc-client; empty: built under `dir` (cmake)
  double minutes = 60;     ///< how long the sources submit
  double rate = 20;        ///< tasks per second in all, half from each source
  int domain = 92;
  double sample_seconds = 60;  ///< how often every process's resident memory is read
  std::string dir;             ///< the team's directory and the logs; empty: a temp directory
};

/// Growth above this, from the window's start to the end, is not flat.
inline constexpr double kSoakFlat = 0.10;

/// Runs the soak; throws std::runtime_error when the team or a source cannot start.
nlohmann::ordered_json run_soak(const SoakOptions& options);

/// The result as text: counts, then per process its memory at the window's start and end.
std::string soak_table(const nlohmann::ordered_json& result);

}  // namespace trustalloc::bench
