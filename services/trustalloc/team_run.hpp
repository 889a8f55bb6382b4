#pragma once
/// `trustalloc team run`: the whole team as child processes, on this machine or spread over
/// network namespaces, with the scenario's faults injected on schedule.

#include <string>

namespace trustalloc::cli {

/// The flags of `team run`.
struct TeamRunOptions {
  std::string scenario;
  std::string summary;
  int domain = 0;
  std::string transport = "default";
  std::string logs;
  double timeout = 600.0;
  double rate = 0.0;
  int hosts = 0;                  ///< 0: every process here; N: N network namespaces
  bool discovery_server = false;  ///< discover through fast-discovery-server, not multicast
};

/// Runs the team; the exit code (0 when no task was lost or duplicated). Throws
/// config::ConfigError for a bad scenario or a fault the run cannot carry out.
int run_team(const TeamRunOptions& options);

}  // namespace trustalloc::cli
