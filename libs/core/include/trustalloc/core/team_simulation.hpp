#pragma once
/// A whole team in memory: the coordinator's and every agent's state machines wired together as a
/// reliable bus would wire them (every message to every party, in publication order), with
/// simulated outcomes drawn as the trust-agent processes draw them. What a distributed team
/// computes, without DDS: the reference the real processes are checked against, and the run
/// with which a team's summary compares itself (the same seed with negotiation off).
///
/// With a time block the team runs the shift in virtual time, as `simulate` does (run 0 of its
/// draws): tasks arrive at their minutes, every agent executes its tasks from a FIFO queue
/// (AgentWork: a person's capacity filter runs beside it, and their outcomes carry its report),
/// and before a task is decided every outcome of a task finished by then has gone round the
/// team, in the order they finished, none later.
///
/// Usage:
///   TeamSimulation team(scenario, seed);
///   team.run();                          // team.decisions, team.coordinator.counters()

#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/agent_work.hpp"
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/shift_simulation.hpp"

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

  /// Feeds the scenario's task stream for `seed` (run 0) and delivers until the wire is empty;
  /// with time, task after task at its arrival, then to the end of every queue.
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
  /// With time: the shift's draws (run 0), each agent's work (the truth), and the minute the
  /// shift has reached.
  ShiftInputs shift;
  std::vector<AgentWork> work;
  double minute = 0;

 private:
  void send(const Coordination::Output& out);
  void send(AgentLogic& agent, AgentLogic::Output& out);
  /// Advances agent `a`'s work to minute t: its finished and missed tasks go on the wire.
  void work_until(AgentIndex a, double t);
  /// The minute of agent `a`'s next start or finish (infinity: nothing to do).
  double next_event(AgentIndex a) const;
  /// Every agent's work up to `minute`, event after event in time order, each event's messages
  /// delivered before the next.
  void settle();
};

/// The team's total reward of a ledger: Σ over final tasks of (r_s if it succeeded else r_f) −
/// the assignee's cost (the paper's team total reward).
double team_total_reward(const Scenario& scenario, const Coordination& coordination);

}  // namespace trustalloc
