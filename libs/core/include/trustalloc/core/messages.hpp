#pragma once
/// The messages a team exchanges, as core values. Agents are indices into the scenario's team;
/// libs/dds turns ids into indices (and rejects unknown ones) before a message gets here.

#include "trustalloc/core/types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace trustalloc {

/// Index of an agent in Scenario::agents.
using AgentIndex = std::size_t;

/// A task to allocate (task source → coordinator).
struct TaskRequest {
  std::uint64_t task_id = 0;           ///< unique per run
  Vector requirements;                 ///< λ̄
  double arrival = 0;                  ///< minute of the shift it arrived (a scenario with time)
  std::string source = "task-source";  ///< who asked: one of Scenario::task_sources
};

/// A task being allocated (coordinator → agents).
struct TaskAnnouncement {
  std::uint64_t task_id = 0;
  Vector requirements;
  double reward_success = 0;          ///< r_s
  double reward_failure = 0;          ///< r_f
  std::uint64_t outcomes_before = 0;  ///< outcomes the answer must reflect
  bool ask = false;                   ///< every agent must answer with a Preference
};

/// An agent's view of who should take a task.
struct Preference {
  std::uint64_t task_id = 0;
  AgentIndex agent = 0;                  ///< who answers
  AgentIndex preferred = 0;              ///< whom it would pick
  std::vector<double> expected_rewards;  ///< E per candidate, in team order
  std::uint64_t belief_version = 0;      ///< outcomes it had learned from
};

/// The coordinator's decision.
struct Assignment {
  std::uint64_t task_id = 0;
  AgentIndex assignee = 0;
  Vector requirements;
  bool agreed = true;                 ///< every preference named the assignee
  std::uint64_t sequence_number = 0;  ///< decisions in order, from 1
  /// The task's arrival (a scenario with time): it waits in the assignee's queue from then and
  /// is missed if it has not started max_wait minutes later.
  double arrival = 0;
  /// The assignee executes it once it has learned this many results (replicated beliefs: the
  /// results the decision was taken on), so that it learns in the ledger's order. 0: at once.
  std::uint64_t outcomes_before = 0;
};

/// What a person's trust-agent says of their capacity when one of their tasks finishes: the
/// workload then (known exactly from their schedule) and their capacity filter's F̂ and spread.
struct CapacityReport {
  double u = 0.0;
  double f = 0.0;
  double f_sd = 0.0;
};

/// How an executed task went.
struct Outcome {
  std::uint64_t task_id = 0;
  AgentIndex agent = 0;  ///< who executed it
  bool success = false;
  /// The assignee (a person) refused the task instead of doing it: the coordinator gives it to
  /// someone else; `success` means nothing then.
  bool refused = false;
  /// It waited in the assignee's queue past max_wait and was never executed: a failure, and no
  /// evidence about the assignee's capability (`success` is false).
  bool missed = false;
  /// With time: the minute it finished (or, missed, would have started), and what a person's
  /// capacity filter said then (what the coordinator allocates with: WorkView).
  double finished = 0;
  std::optional<CapacityReport> capacity{};
};

/// A task's final state as the coordinator's ledger recorded it: the decision in force and its
/// outcome. What a process that missed the outcome learns from.
struct TaskResult {
  Assignment decision;
  bool success = false;
  bool missed = false;  ///< never executed (Outcome::missed): nobody learns from it
};

/// Everything one agent believes about the team, after `version` outcomes.
struct BeliefSnapshot {
  AgentIndex agent = 0;
  std::uint64_t version = 0;                ///< outcomes processed
  std::vector<Bounds> beliefs;              ///< per team member, in team order
  std::vector<std::uint64_t> observations;  ///< outcomes learned from, per team member
};

/// One trustor's belief about one team member.
struct PeerBelief {
  AgentIndex peer = 0;             ///< whom it is about
  Bounds bounds;                   ///< the belief
  std::uint64_t observations = 0;  ///< outcomes learned from
};

/// What an agent publishes about its beliefs after `version` outcomes: every one of them
/// (`full`: at introduction, and when a new reader joins), or only those that changed since its
/// previous update, so that a sample does not grow with the team (docs/architecture.md, "Beliefs").
struct BeliefUpdate {
  AgentIndex agent = 0;
  std::uint64_t version = 0;       ///< outcomes processed
  bool full = true;                ///< every member, in team order; else only those that changed
  std::uint64_t base_version = 0;  ///< a delta: the version of the update it follows
  std::vector<PeerBelief> beliefs;
};

/// An agent's health and workload, for tools (`trustalloc team status`).
struct AgentStatus {
  AgentIndex agent = 0;
  std::uint64_t incarnation = 0;  ///< changes when the process restarts
  std::uint64_t load = 0;         ///< assigned, not yet executed
  std::uint64_t executed = 0;     ///< own tasks finished
  std::uint64_t successes = 0;    ///< of which succeeded
  std::uint64_t rejected = 0;     ///< inputs dropped
  /// A person over a shift (a scenario with time): their workload U (from the schedule), their
  /// estimated fatigue F̂ and its spread, as of their last task's start or finish.
  bool capacity = false;
  double workload = 0, fatigue = 0, fatigue_sd = 0;
  /// A shift in virtual time (docs/capacity.md): the shift minute the agent's work has reached
  /// (negative: none), and the outcomes this incarnation has published by then.
  double clock_reached = -1;
  std::uint64_t outcomes_published = 0;
};
inline bool operator==(const AgentStatus& a, const AgentStatus& b) {
  return a.agent == b.agent && a.incarnation == b.incarnation && a.load == b.load &&
         a.executed == b.executed && a.successes == b.successes && a.rejected == b.rejected &&
         a.capacity == b.capacity && a.workload == b.workload && a.fatigue == b.fatigue &&
         a.fatigue_sd == b.fatigue_sd && a.clock_reached == b.clock_reached &&
         a.outcomes_published == b.outcomes_published;
}

/// The coordinator's progress.
struct CoordinatorStatus {
  std::string coordinator_id;
  std::uint64_t incarnation = 0;
  std::uint64_t tasks_published = 0;
  std::uint64_t tasks_completed = 0;
  std::uint64_t tasks_pending = 0;
  std::uint64_t rejected = 0;
  bool finished = false;  ///< every task of the run is final
  /// Agents whose beliefs it holds with a gap (a delta it never received): each sends all its
  /// beliefs again when it hears its name here.
  std::vector<AgentIndex> beliefs_wanted;
  /// A shift in virtual time (docs/capacity.md): the shift minute the agents may work to
  /// (negative: none; kEndOfShift: to the end of their queues), once each holds the latest task
  /// it has been given: `latest_task[agent]` = 1 + its id (0: none). (Not a count of tasks: an
  /// agent that restarted without its state holds none of those it had.)
  double clock = -1;
  std::vector<std::uint64_t> latest_task;
  /// Replicated beliefs (replicates_beliefs): the agents whose published beliefs every decision
  /// waits for (they differed from the replica's), which publish every change at once instead
  /// of a delta per belief period.
  std::vector<AgentIndex> beliefs_awaited;
};

/// CoordinatorStatus::clock once every task of the shift is decided.
inline constexpr double kEndOfShift = 1e12;

/// Why a received message was dropped; counted per reason in the summary. (A sample that does not
/// even deserialise is dropped by Fast DDS before the bus sees it.)
enum class Rejection {
  WrongDimension,
  NotFinite,
  OutOfRange,
  UnknownAgent,
  UnknownTask,
  NotAssignee,  ///< an outcome from someone the task was not assigned to
  Duplicate,    ///< a second outcome, request or preference for the same thing
  Stale,        ///< an old version or a previous incarnation
  Undecodable,  ///< bytes that do not decode as the topic's type (CDR)
  /// DDS Security on: a sample in an agent's name from a writer outside that agent's partition
  /// (which only that agent's permissions let it publish in): another agent posing as it.
  Impostor,
  /// A task request from a source the scenario does not declare (Scenario::task_sources).
  UnknownSource,
};

/// "wrong_dimension", "not_finite", ... (summary keys).
const char* rejection_key(Rejection r);
/// Number of Rejection values.
inline constexpr int kRejectionKinds = 11;

}  // namespace trustalloc
