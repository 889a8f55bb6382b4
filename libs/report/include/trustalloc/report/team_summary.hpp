#pragma once
/// The summary of a team run (written by the coordinator, printed by `trustalloc team run`).
/// Keys of the contract: tasks_published, tasks_completed, tasks_lost, tasks_duplicated,
/// negotiations, fallbacks, and per agent its task count, successes and learned bounds.

#include "trustalloc/core/coordination.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace trustalloc::report {

/// What the coordinator heard from each agent at the end of the run.
struct AgentReport {
  std::optional<AgentStatus> status;  ///< its last status, if any arrived
  bool lost = false;                  ///< its liveliness expired during the run
};

/// A run to compare the team with (reported under "baseline").
struct Baseline {
  std::string description;
  double team_total_reward = 0;
  std::uint64_t successes = 0;
};

/// The summary object.
nlohmann::ordered_json team_summary_json(const Scenario& scenario, const Coordination& coordination,
                                         const std::vector<AgentReport>& agents,
                                         double duration_seconds,
                                         const std::optional<Baseline>& baseline = std::nullopt,
                                         double started_at = 0.0);

/// A readable table of a summary object (as read back from the file).
std::string team_summary_table(const nlohmann::ordered_json& summary);

}  // namespace trustalloc::report
