#pragma once
/// A whole team in memory: the coordinator's and every agent's state machines wired together as a
/// reliable bus would wire them (every message to every party, in publication order), with
/// simulated outcomes drawn as the trust-agent processes draw them. What a distributed team
/// computes, without DDS: the reference the real processes are checked against, and the run
/// with which a team's summary compares itself (the same seed with negotiation off).
///
/// Usage:
///   TeamSimulation team(scenario, seed);
///   team.run();                          // team.decisions, team.coordinator.counters()

#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/coordination.hpp"

#include <deque>
#include <variant>

namespace trustalloc {

/// The team of `scenario` in one process, on a frozen clock (nothing times out).
class TeamSimulation {
 public:
  using Message = std::variant<TaskRequest, TaskAnnouncement, Preference, Assignment, Outcome,
                               BeliefUpdate, negotiation::Call, negotiation::Reply, TaskResult>;

  /// `scenario` is referenced and must outlive this.
  TeamSimulation(const Scenario& scenario, std::uint64_t seed);

  /// Feeds the scenario's task stream for `seed` (run 0) and delivers until the wire is empty.
  void run();
  /// Delivers every message on the wire, and what they cause, until it is empty.
  void pump();

  const Scenario& scenario;
  std::uint64_t seed;
  Coordination coordinator;
  std::vector<AgentLogic> agents;
  std::deque<Message> wire;
  std::vector<Assignment> decisions;                 ///< in decision order
  std::vector<negotiation::Transcript> transcripts;  ///< finished negotiations
  std::vector<TaskResult> results;                   ///< the ledger's final states, as published
  double now = 0;

 private:
  void send(const Coordination::Output& out);
  void send(AgentLogic& agent, AgentLogic::Output& out);
};

/// The team's total reward of a ledger: Σ over final tasks of (r_s if it succeeded else r_f) −
/// the assignee's cost (the paper's team total reward).
double team_total_reward(const Scenario& scenario, const Coordination& coordination);

}  // namespace trustalloc
