#pragma once
/// The summary of a team run: its schema (report::TeamSummary, docs/summary.md), its one writer
/// (to_json) and its one reader (team_summary_from_json, read_team_summary). The coordinator
/// builds it (make_team_summary) and writes it; `trustalloc team run` reads it back, adds what only
/// it knows (`extra`) and prints it (team_summary_table); the benches read it too.
///
/// Usage:
///   const report::TeamSummary s = report::read_team_summary("summary.json");  // throws
///   if (s.tasks_lost == 0) ...;
///   write(report::to_json(s).dump(2));

#include "trustalloc/core/coordination.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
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

/// Bounds as the summary holds them: per dimension, [lower, upper].
using SummaryBounds = std::vector<std::array<double, 2>>;

/// A JSON object keyed by id, in order (the scenario's order of the agents).
template <class T>
using ById = std::vector<std::pair<std::string, T>>;

/// "faults": an agent the coordinator lost. Times from started_at_monotonic_s.
struct FaultSummary {
  std::string agent;
  double lost_at_s = 0;
  std::optional<double> back_at_s;  ///< null: never back
  std::vector<std::uint64_t> reallocated;
  std::optional<double> reallocation_after_s;  ///< null: nothing reallocated
};

/// "negotiation".
struct NegotiationSummary {
  bool enabled = false;
  std::string strategy;
  std::uint64_t negotiations = 0, rounds = 0, agreements = 0, fallbacks = 0;
  double mean_rounds = 0;
};

/// "baseline": the same seed decided by the fallback rule alone.
struct BaselineSummary {
  std::string description;
  double team_total_reward = 0;
  std::uint64_t successes = 0;
  double reward_difference = 0;  ///< the team's reward minus the baseline's
};

/// "belief_updates". With replicated beliefs, `checked`: published beliefs found equal to the
/// coordinator's replica; `divergences`: agents whose published beliefs differed.
struct BeliefUpdateSummary {
  std::uint64_t full = 0, deltas = 0, delta_entries = 0, gaps = 0;
  bool replicated = false;
  std::uint64_t checked = 0, divergences = 0;
};

/// "rejected": dropped samples per reason (indexed by Rejection, keyed by rejection_key), total.
struct RejectedSummary {
  std::array<std::uint64_t, kRejectionKinds> by_reason{};
  std::uint64_t total = 0;
};

/// One entry of "agents" (TeamSummary::agents holds it with its id).
/// A person's capacity as their last status said (a scenario with time).
struct CapacitySummary {
  double workload = 0, fatigue = 0, fatigue_sd = 0;  ///< U, F̂ and its spread
};

struct AgentSummary {
  std::string kind;  ///< "human" | "robot"
  std::uint64_t tasks = 0, successes = 0, executed = 0, rejected_samples = 0;
  bool lost = false;
  std::optional<CapacitySummary> capacity;  ///< null but for a person over a shift
  std::vector<double> true_capabilities;
  SummaryBounds learned_bounds;  ///< as `learned_by` sees this agent
  std::string learned_by;
  ById<SummaryBounds> beliefs;  ///< per trustor id, of this agent
};

/// One entry of "assignments".
struct AssignmentSummary {
  std::uint64_t task = 0;
  std::string agent;
  bool success = false, agreed = false;
  int negotiation_rounds = 0;
};

/// "failover": when a standby took over. Times from started_at_monotonic_s.
struct FailoverSummary {
  double primary_lost_at_s = 0, took_over_at_s = 0, took_over_after_s = 0;
};

/// The summary, key for key (docs/summary.md "Written by the coordinator"), in the file's order.
struct TeamSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string protocol;  ///< "predict" | "ask"
  int max_in_flight = 1;
  double duration_s = 0;
  double started_at_monotonic_s = 0;  ///< every *_at_s counts from it
  int tasks_expected = 0;
  std::uint64_t tasks_published = 0, tasks_completed = 0, tasks_lost = 0, tasks_duplicated = 0;
  /// An open-ended team (tasks_expected 0) stopped: tasks not final yet, in its ledger (never
  /// counted lost). 0 for a finite run.
  std::uint64_t tasks_in_flight = 0;
  std::uint64_t successes = 0, agreements = 0, disagreements = 0;
  std::uint64_t negotiations = 0, rounds = 0, negotiated_agreements = 0, fallbacks = 0;
  double team_total_reward = 0;
  std::uint64_t agents_lost = 0, reallocations = 0;
  std::uint64_t refusals = 0;  ///< tasks a person refused (given to another agent)
  std::uint64_t missed = 0;    ///< tasks that waited past max_wait in a queue (with time)
  std::vector<FaultSummary> faults;
  NegotiationSummary negotiation;
  std::optional<BaselineSummary> baseline;  ///< null when negotiation is off
  std::uint64_t timeouts = 0, preferences_asked = 0, preferences_predicted = 0;
  BeliefUpdateSummary belief_updates;
  RejectedSummary rejected;
  ById<AgentSummary> agents;  ///< per agent id, in the scenario's order
  std::vector<AssignmentSummary> assignments;
  std::optional<FailoverSummary> failover;  ///< absent unless a standby took over
  /// Keys after these (what `team run` adds: network, faults_injected, adversaries, ...), kept
  /// as they are and written last, in their order. Empty for the coordinator's summary.
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();
};

/// The summary of a finished coordination (everything but `failover` and `extra`).
/// `started_at`: the coordinator's start on the monotonic clock (every *_at_s counts from it).
TeamSummary make_team_summary(const Scenario& scenario, const Coordination& coordination,
                              const std::vector<AgentReport>& agents, double duration_seconds,
                              const std::optional<Baseline>& baseline = std::nullopt,
                              double started_at = 0.0);

/// The one writer: the summary's JSON object, in the schema's order, `extra` last.
nlohmann::ordered_json to_json(const TeamSummary& summary);

/// to_json(make_team_summary(...)).
nlohmann::ordered_json team_summary_json(const Scenario& scenario, const Coordination& coordination,
                                         const std::vector<AgentReport>& agents,
                                         double duration_seconds,
                                         const std::optional<Baseline>& baseline = std::nullopt,
                                         double started_at = 0.0);

/// The one reader. Throws std::runtime_error naming the first missing or ill-typed key (e.g.
/// `team summary: missing key "tasks_lost"`). Takes an ordered object: the agents keep their
/// order (a nlohmann::json would sort them by id).
TeamSummary team_summary_from_json(const nlohmann::ordered_json& json);

/// team_summary_from_json of the file at `path`; the error names the file too.
TeamSummary read_team_summary(const std::string& path);

/// A readable table of a summary.
std::string team_summary_table(const TeamSummary& summary);

}  // namespace trustalloc::report
