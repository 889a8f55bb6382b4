#pragma once
/// `trustalloc team status`: a snapshot of a running team, heard on its bus as the `status`
/// participant (with the scenario's credentials when the team is secured).

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace trustalloc::bench {

/// Where the team runs and how long to listen.
struct TeamStatusOptions {
  /// The team's scenario file; empty: the team is learned from its description on
  /// `trustalloc/team` (the active coordinator writes it, durable: docs/interop.md).
  std::string scenario;
  int domain = 0;                     ///< DDS domain id
  std::string transport = "default";  ///< default | udp
  double seconds = 3.0;               ///< the longest time to listen
  std::string discovery_server;       ///< IPv4:PORT of a discovery server; empty: multicast
};

/// What was heard of the team.
struct TeamStatus {
  Scenario scenario;                                   ///< the team, as its file describes it
  std::vector<std::optional<AgentStatus>> status;      ///< by agent; empty: not heard
  std::vector<std::optional<BeliefSnapshot>> beliefs;  ///< by agent: its beliefs, as heard
  std::optional<CoordinatorStatus> coordinator;
  int lost = 0;  ///< participants whose liveliness was lost while listening
  /// The first robot whose beliefs were heard: whose learned bounds are shown.
  std::optional<AgentIndex> viewer;
};

/// Listens until the coordinator and every agent (its status and its full beliefs) have been
/// heard, or `seconds` are up (discovery of a new participant can take a few hundred
/// milliseconds on a busy machine). Throws config::ConfigError on a bad scenario file, and
/// std::runtime_error when, without one, no team description came within `seconds`.
TeamStatus team_status(const TeamStatusOptions& options);

}  // namespace trustalloc::bench
