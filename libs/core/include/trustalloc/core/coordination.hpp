#pragma once
/// The coordinator as a pure state machine: messages in, messages out, time as an argument.
/// It keeps the ledger (every task ends in exactly one final state), decides tasks in arrival
/// order, and never lets more than `max_in_flight` decided tasks be unfinished at once.
///
/// Usage:
///   Coordination c(scenario);
///   Coordination::Output out;
///   c.on_task(request, now, out);        // and on_snapshot / on_preference / on_outcome / on_tick
///   for (auto& a : out.assignments) publish(a);

#include "trustalloc/core/belief_replica.hpp"
#include "trustalloc/core/exploration.hpp"
#include "trustalloc/core/id_ranges.hpp"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/team_beliefs.hpp"
#include "trustalloc/core/work_forecast.hpp"

#include <array>
#include <deque>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

namespace trustalloc {

/// Where a task is in its life. Succeeded and Failed are final.
enum class TaskState { Queued, Deciding, Assigned, Succeeded, Failed };

/// One task of the ledger.
struct LedgerEntry {
  Vector requirements;
  TaskState state = TaskState::Queued;
  AgentIndex assignee = 0;               ///< valid from Assigned on
  bool agreed = true;                    ///< the preferences agreed (at once, or by negotiation)
  int negotiation_rounds = 0;            ///< rounds of its negotiation (0: none held)
  double decided_at = 0;                 ///< when the decision in force was last published
  std::uint64_t sequence = 0;            ///< sequence number of the decision in force
  std::vector<AgentIndex> refused_by{};  ///< who refused it (not offered it again)
  double arrival = 0;                    ///< TaskRequest::arrival
  bool missed = false;                   ///< Failed because it was never executed
};

/// A task of the ledger with its id (what a durable ledger stores).
struct LedgerRecord {
  std::uint64_t task_id = 0;
  LedgerEntry entry;
};

/// Counters of a run, for the summary.
struct CoordinationCounters {
  std::uint64_t tasks_published = 0;        ///< accepted task requests
  std::uint64_t tasks_completed = 0;        ///< tasks in a final state
  std::uint64_t successes = 0;              ///< of which succeeded
  std::uint64_t agreements = 0;             ///< decisions where every preference agreed at once
  std::uint64_t disagreements = 0;          ///< decisions where the preferences differed
  std::uint64_t negotiations = 0;           ///< disagreements negotiated
  std::uint64_t negotiation_rounds = 0;     ///< rounds held in all negotiations
  std::uint64_t negotiated_agreements = 0;  ///< negotiations that ended in agreement
  std::uint64_t fallbacks = 0;  ///< disagreements decided by the fallback rule (negotiated or not)
  std::uint64_t agents_lost = 0;    ///< times an agent's liveliness was lost
  std::uint64_t reallocations = 0;  ///< tasks taken from a lost agent and given to another
  std::uint64_t refusals = 0;       ///< tasks an assignee refused (given to another)
  std::uint64_t missed = 0;  ///< tasks that waited past max_wait in a queue (a scenario with time)
  std::uint64_t timeouts = 0;              ///< decisions made without every agent's current view
  std::uint64_t asked = 0;                 ///< preferences received as answers
  std::uint64_t predicted = 0;             ///< preferences evaluated from belief snapshots
  std::uint64_t belief_full = 0;           ///< full belief updates received
  std::uint64_t belief_deltas = 0;         ///< belief deltas received
  std::uint64_t belief_delta_entries = 0;  ///< beliefs those deltas carried in all
  std::uint64_t belief_gaps = 0;           ///< belief deltas that did not follow the beliefs held
  std::uint64_t beliefs_checked = 0;       ///< replicated: published beliefs equal to the replica's
  std::uint64_t belief_divergences = 0;    ///< replicated: agents whose published beliefs differed
  std::array<std::uint64_t, kRejectionKinds> rejected{};  ///< per Rejection
};

/// What an open-ended coordinator still knows of the final tasks that left its memory
/// (Coordination::forget_finished): their ids, and what the summary counts of them.
struct ForgottenTasks {
  IdRanges ids;
  std::vector<std::uint64_t> tasks;      ///< per agent: forgotten tasks it was the assignee of
  std::vector<std::uint64_t> successes;  ///< per agent: of which succeeded
  double reward = 0;                     ///< their task_reward, summed
};

/// A final task's reward minus its assignee's cost (what team_total_reward adds up).
double task_reward(const Scenario& scenario, const LedgerEntry& e);

/// A fault the coordinator saw and what it did about it (for the summary).
struct FaultEvent {
  AgentIndex agent = 0;
  double lost_at = 0;                      ///< liveliness lost (detection)
  std::optional<double> back_at;           ///< heard again (a new incarnation)
  std::vector<std::uint64_t> reallocated;  ///< tasks taken from it
  std::optional<double> reallocated_at;    ///< when the first was reallocated
};

/// Who takes part in the negotiation of a disagreement (docs/negotiation.md): given every
/// voter's view (E per candidate) and preferred candidate, when one camp holds a majority, the
/// parties are the voters outside it and every candidate some voter prefers, and the other
/// voters of the majority are `silent`, counted as agreeing with their own preference; without a
/// majority every voter is a party. Both ascending.
void split_parties(const std::vector<std::vector<double>>& views,
                   const std::vector<AgentIndex>& preferred, const std::vector<bool>& voters,
                   std::vector<AgentIndex>& parties, std::vector<AgentIndex>& silent);

/// The coordinator's logic.
class Coordination {
 public:
  /// What to send after an input.
  struct Output {
    std::vector<TaskAnnouncement> announcements;
    std::vector<Assignment> assignments;
    std::vector<negotiation::Call> calls;              ///< negotiation rounds to publish
    std::vector<negotiation::Transcript> transcripts;  ///< finished negotiations
    std::vector<TaskResult> results;                   ///< tasks that reached a final state
    /// Agents whose published beliefs differ from the replica's: waited for from now on.
    std::vector<AgentIndex> diverged;
    void clear() {
      results.clear();
      diverged.clear();
      announcements.clear();
      assignments.clear();
      calls.clear();
      transcripts.clear();
    }
  };

  /// Whether this coordinator decides, or follows another's decisions (hot standby).
  enum class Role { Active, Standby };

  /// A coordinator for `scenario`'s team (referenced, must outlive this). A standby keeps the
  /// ledger from the same traffic (tasks, beliefs, outcomes, agent status) and the active
  /// coordinator's decisions (on_decision), and sends nothing until take_over().
  explicit Coordination(const Scenario& scenario, Role role = Role::Active);

  /// A task to allocate. Duplicate ids are rejected.
  std::optional<Rejection> on_task(const TaskRequest& task, double now, Output& out);
  /// An agent's beliefs, all or what changed (BeliefUpdate); an older version than the one held
  /// is rejected as stale. A delta that does not follow what is held waits for the agent's next
  /// full update (it sends one when a reader of its beliefs joins), counted in `belief_gaps`.
  /// When the beliefs are replicated (replicates_beliefs) the update only checks the replica,
  /// once the ledger has reached its version (the agent may be ahead: it learns its own outcome
  /// before the coordinator hears it; the latest such update of each agent waits): each belief
  /// the replica has not learned more about since must equal the replica's. One that differs ends
  /// the replication of that agent (Output::diverged): its own beliefs are held and waited for
  /// from then on, from its next full update.
  std::optional<Rejection> on_beliefs(const BeliefUpdate& update, double now, Output& out);
  /// on_beliefs with every belief of an agent.
  std::optional<Rejection> on_snapshot(const BeliefSnapshot& snapshot, double now, Output& out) {
    return on_beliefs(full_update(snapshot), now, out);
  }
  /// An agent's answer to an announced task.
  std::optional<Rejection> on_preference(const Preference& preference, double now, Output& out);
  /// An executed task: accepted once, and only from its assignee.
  std::optional<Rejection> on_outcome(const Outcome& outcome, double now, Output& out);
  /// A party's answer to a negotiation round; for a task not being negotiated it is stale.
  std::optional<Rejection> on_negotiation_reply(const negotiation::Reply& reply, double now,
                                                Output& out);
  /// A negotiation message that failed validation before it got here: named in the transcript.
  void on_negotiation_malformed(const std::string& what, double now);
  /// An agent is gone (liveliness lost): it is no longer a candidate nor waited for; a
  /// negotiation under way goes on without it; after `team.reallocation_grace` the tasks it
  /// holds are reallocated (the new decision supersedes: a late outcome from it is rejected).
  void on_agent_lost(AgentIndex agent, double now, Output& out);
  /// An agent's status. A lost agent heard again is back (the same incarnation: it was cut off;
  /// a new one: it restarted); a restarted agent that holds none of the tasks it was given (it
  /// kept no state) has them reallocated at once.
  void on_agent_status(const AgentStatus& status, double now, Output& out);
  /// A lost agent's lease renewed (over DDS: its status writer alive again, by a sample or by a
  /// liveliness assertion): it is back, as when its status is heard. True when it was lost.
  bool on_agent_back(AgentIndex agent, double now, Output& out);
  /// Time passes: decides tasks whose wait has run out; publishes again a decision in force that
  /// has had no outcome for 2 s (agents ignore one they hold).
  void on_tick(double now, Output& out);

  /// Standby only: a decision the active coordinator published. Applied to the ledger (a later
  /// sequence number supersedes, as at the agents); an outcome that arrived before it is
  /// applied now. Rejected as stale when active, or for a task already in a final state.
  std::optional<Rejection> on_decision(const Assignment& decision, double now);
  /// Standby only: a final state the active coordinator recorded (authoritative: it also covers
  /// an outcome or a decision this standby never heard, e.g. while it was restarting).
  std::optional<Rejection> on_result(const TaskResult& result, double now);
  /// The active coordinator is gone: this one decides from now on. Every decision in force for
  /// an unfinished task is published again with its own sequence number (an agent that already
  /// holds it ignores it; one that the old coordinator never reached gets it now), and every final
  /// state as a result (for late joiners: the old results died with their writer); every task
  /// not decided yet — including one whose negotiation was under way — is announced, and if
  /// need be negotiated, afresh, in arrival order.
  void take_over(double now, Output& out);
  Role role() const { return role_; }  ///< Active, or Standby until take_over()

  /// A shift in virtual time (docs/capacity.md, "The team over a shift"): before it decides the
  /// task that arrives at minute t, the coordinator moves its clock to t (clock(), published in
  /// its status with latest_given()) and waits until every agent holding an unfinished task has
  /// said (AgentStatus::clock_reached) that its work reached t — every task it finished or missed
  /// by then reported (AgentStatus::outcomes_published, all of them heard here) — and until the
  /// team's beliefs reflect those outcomes. Once every task of the shift is decided the clock is
  /// kEndOfShift. Before any input.
  void run_in_virtual_time() { virtual_time_ = true; }
  bool virtual_time() const { return virtual_time_; }
  double clock() const { return clock_; }  ///< negative: not in virtual time
  /// Per agent, 1 + the id of the latest task given to it (0: none), reallocations included.
  const std::vector<std::uint64_t>& latest_given() const { return latest_given_; }

  /// A previous incarnation's ledger (in arrival order), before any input. Final tasks are
  /// published again as results, decisions in force for unfinished ones as assignments (an agent
  /// that holds one ignores it), undecided tasks are decided anew; requests for these tasks that
  /// arrive again are not duplicates.
  void restore(const std::vector<LedgerRecord>& saved, double now, Output& out);
  /// Tasks whose entry changed since the last call (to save), each once, in first-change order.
  std::vector<std::uint64_t> take_changed();
  /// The entries of `ids`.
  std::vector<LedgerRecord> records(const std::vector<std::uint64_t>& ids) const;
  /// An open-ended team, after what changed was saved: the final tasks beyond the latest `keep`
  /// (in the order they became final) leave memory. Their ids stay known (IdRanges): a request
  /// for one again is a duplicate, its outcome a duplicate, a decision or result of it stale or
  /// known; the summary's counts keep them (forgotten()).
  void forget_finished(std::size_t keep);
  const ForgottenTasks& forgotten() const { return forgotten_; }
  /// What the coordinator holds per task, in entries of all its per-task containers: bounded by
  /// the tasks in flight and the `keep` of forget_finished when the team is open-ended.
  std::size_t held() const;
  /// Counts a message dropped before it got here (e.g. by validation in libs/dds).
  void count_rejection(Rejection r) { ++counters_.rejected[static_cast<int>(r)]; }

  const CoordinationCounters& counters() const { return counters_; }    ///< run counters
  const std::vector<FaultEvent>& faults() const { return faults_; }     ///< agents lost, in order
  bool lost(AgentIndex a) const { return lost_since_[a].has_value(); }  ///< liveliness lost now
  /// The ledger entry of a task, if known.
  const LedgerEntry* entry(std::uint64_t task_id) const;
  /// Task ids in arrival order.
  const std::vector<std::uint64_t>& order() const { return order_; }
  /// Tasks assigned to each agent so far.
  const std::vector<int>& assigned() const { return assigned_; }
  /// The latest snapshot of each agent (the scenario priors at version 0 until one arrives;
  /// the replica's beliefs for a replicated agent).
  const std::vector<BeliefSnapshot>& beliefs() const { return mirror_; }
  /// Whether this coordinator learns `agent`'s beliefs itself (replicates_beliefs, and no
  /// published belief of that agent has differed).
  bool replicated(AgentIndex agent) const { return replica_ && replicated_[agent]; }
  /// With replicated beliefs, the agents that are not replicated (their beliefs differed): every
  /// decision waits for their published beliefs (CoordinatorStatus::beliefs_awaited).
  std::vector<AgentIndex> beliefs_awaited() const;
  /// Agents whose beliefs this coordinator holds with a gap, until their next full update: what
  /// its status asks for (CoordinatorStatus::beliefs_wanted).
  std::vector<AgentIndex> beliefs_wanted() const;
  /// Tasks known but not in a final state.
  std::uint64_t unfinished() const { return counters_.tasks_published - counters_.tasks_completed; }

 private:
  void advance(double now, Output& out);
  bool ready(std::uint64_t task_id) const;
  /// Decides now, or opens a negotiation and returns false.
  bool decide(std::uint64_t task_id, double now, Output& out);
  void conclude(std::uint64_t task_id, double now, Output& out);
  void assign(std::uint64_t task_id, AgentIndex assignee, bool agreed, double now, Output& out);
  void finish(std::uint64_t task_id, bool success, Output& out);
  /// Replicated beliefs: takes out of `parties` those that follow another alike (no candidates,
  /// learning every member as that one does) and returns them as (follower, party) pairs.
  std::vector<std::pair<AgentIndex, AgentIndex>> delegate(std::vector<AgentIndex>& parties,
                                                          const std::vector<AgentIndex>& preferred,
                                                          const std::vector<bool>& voters) const;
  /// The replica learns a final state; every replicated agent's view follows it, and the
  /// updates that were ahead of it are checked.
  void replicate(const TaskResult& result, Output& out);
  /// A replicated agent's published beliefs against the replica (at most one ahead of it
  /// waits); ends its replication when they differ.
  void check_replica(const BeliefUpdate& update, Output& out);
  void collect(negotiation::Mediator::Output& m, Output& out);
  /// The results a decision or negotiation round taken now rests on, which its recipient must
  /// have learned before acting on it (Assignment / Call `outcomes_before`): with replicated
  /// beliefs every result so far; otherwise 0 (the views were the agents' own, already learned).
  std::uint64_t rests_on() const { return replica_ ? counters_.tasks_completed : 0; }
  void reallocate(double now, Output& out);
  void republish(double now, Output& out);
  void reassign(std::uint64_t task_id, double now, Output& out);
  std::optional<Rejection> on_refusal(LedgerEntry& e, const Outcome& refusal, double now,
                                      Output& out);
  // The ledger's transitions to Assigned: a decision (from Queued or Deciding), a reallocation.
  void decided(std::uint64_t task_id, AgentIndex assignee, bool agreed, std::uint64_t sequence,
               double now);
  void reallocated(std::uint64_t task_id, AgentIndex to, bool agreed, std::uint64_t sequence,
                   double now);
  std::vector<bool> alive() const;
  /// Virtual time: whether every agent holding an unfinished task has reported its work up to
  /// `minute`, with every outcome it published heard here.
  bool busy_agents_reached(double minute) const;
  /// alive() without the agents that refused task `e`: who may be offered it.
  std::vector<bool> offerable(const LedgerEntry& e) const;
  std::optional<Rejection> reject(Rejection r);
  /// With time and a capacity-aware team: each agent's forecast for task `e` (else empty).
  std::vector<Forecast> forecasts(const LedgerEntry& e) const;
  /// Exploring: the rule's E of each learned agent for task `e` (drawn once per task).
  std::vector<double> explored(const LedgerEntry& e);
  /// A voter's view with the learned agents' E replaced by `exploring`, and its choice again.
  void explore_view(const std::vector<double>& exploring, Preference& p) const;

  const Scenario& scenario_;
  Role role_;
  std::vector<std::vector<TrustModelSpec>> models_;  // [trustor][trustee]
  CoordinationCounters counters_;
  std::unordered_map<std::uint64_t, LedgerEntry> ledger_;
  std::vector<std::uint64_t> order_;
  std::deque<std::uint64_t> queue_;
  std::vector<BeliefSnapshot> mirror_;
  std::vector<bool> gap_;                 // per agent: a delta did not follow what mirror_ holds
  std::optional<BeliefReplica> replica_;  // replicates_beliefs: every agent's beliefs, learned here
  std::vector<bool> replicated_;          // per agent: its view comes from replica_
  std::vector<std::optional<BeliefUpdate>> ahead_;  // per agent: one the ledger has not reached
  std::vector<std::uint64_t> published_;  // per replicated agent: the latest version it published
  std::vector<WorkView> work_;        // with time, per agent: its queue and capacity as known here
  std::optional<Explorer> explorer_;  // allocation.exploration (a scenario without time)
  std::vector<int> assigned_;
  // Preferences received for the task being decided, per agent.
  std::vector<std::optional<Preference>> answers_;
  std::optional<std::uint64_t> deciding_;
  std::optional<negotiation::Mediator> negotiation_;       // of the task being decided
  std::vector<std::optional<double>> lost_since_;          // per agent
  std::vector<std::optional<std::uint64_t>> incarnation_;  // per agent, last heard
  std::vector<std::size_t> open_fault_;  // per agent: index in faults_ (valid while lost)
  std::vector<FaultEvent> faults_;
  std::set<std::uint64_t> in_flight_tasks_;  // Assigned, not final
  // Standby: outcomes heard before the decision they answer (bounded), and tasks known from a
  // decision before their request arrived (that request is then not a duplicate).
  std::unordered_map<std::uint64_t, Outcome> early_outcomes_;
  std::set<std::uint64_t> decided_unrequested_;
  std::vector<std::uint64_t> changed_;  // since take_changed()
  std::deque<std::uint64_t> finished_;  // open-ended: final tasks held, in the order they ended
  ForgottenTasks forgotten_;
  double deciding_since_ = 0;
  std::uint64_t in_flight_ = 0;
  std::uint64_t sequence_ = 0;
  // Virtual time: the clock, and per agent the latest task given, what its status said (its work's
  // minute, the outcomes it published) and the outcomes heard from it.
  bool virtual_time_ = false;
  double clock_ = -1;
  std::vector<std::uint64_t> latest_given_;
  std::vector<double> agent_clock_;
  std::vector<std::uint64_t> outcomes_published_, outcomes_heard_;
};

}  // namespace trustalloc
