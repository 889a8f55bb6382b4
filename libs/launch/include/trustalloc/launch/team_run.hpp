#pragma once
/// `trustalloc team run`: the whole team as child processes, on this machine or spread over
/// network namespaces, with the scenario's faults injected on schedule and its adversaries
/// started; the coordinator's summary completed with what only the run knows.

#include "trustalloc/report/team_summary.hpp"

#include <string>

namespace trustalloc::launch {

/// What `team run` runs, and how.
struct TeamRunOptions {
  std::string scenario;  ///< the team's scenario file (its faults and adversaries too)
  std::string summary;   ///< where the coordinator writes the summary
  int domain = 0;
  std::string transport = "default";  ///< default | udp (always udp across namespaces)
  std::string logs;                   ///< the processes' logs; empty: next to the summary
  double timeout = 600.0;             ///< seconds before giving up
  double rate = 0.0;                  ///< tasks per second from the task source; 0: as taken
  int hosts = 0;                      ///< 0: every process here; N: N network namespaces
  bool discovery_server = false;      ///< discover through fast-discovery-server, not multicast
  double time_scale = 0.0;  ///< a scenario with time: shift seconds per real second (every process)
  /// `team up`: an open-ended scenario's team (no tasks.count), without a task source of its own
  /// (its tasks come from whatever sources the scenario declares, at any time), run until
  /// SIGINT/SIGTERM, no timeout; then the coordinator stops first and writes its summary. The
  /// coordinator keeps its ledger in `logs`/coordinator.sqlite.
  bool until_stopped = false;
};

/// How a run ended.
struct TeamRunResult {
  /// Empty when a coordinator wrote its summary; otherwise why there is none, one line
  /// ("interrupted", "no result after 600 s; see DIR", "FILE: team summary: missing key ...").
  std::string failure;
  /// The summary as written, with the network, the faults as injected and the adversaries (in
  /// `summary.extra`).
  report::TeamSummary summary;
  /// A summary, and no task lost or duplicated.
  bool passed() const;
};

/// Runs the team to the end (`until_stopped`: until SIGINT/SIGTERM): progress (the processes
/// started, the faults injected) on stderr, every process stopped and every namespace removed
/// before it returns. Throws config::ConfigError for a bad scenario (an open-ended one for `team
/// run`, a finite one for `team up`) or a fault the run cannot carry out.
TeamRunResult run_team(const TeamRunOptions& options);

}  // namespace trustalloc::launch
