#pragma once
/// A trust-agent as a pure state machine: it learns from every outcome it observes (its own and
/// its peers'), answers announced tasks, and tells its process which tasks to execute.
///
/// Usage:
///   AgentLogic agent(scenario, self);
///   AgentLogic::Output out;
///   agent.on_assignment(assignment, out);            // out.to_execute: tasks for this agent
///   Outcome o = agent.complete(task_id, success, out);  // publish o and out.snapshot

#include "trustalloc/core/id_ranges.hpp"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/team_beliefs.hpp"

#include <array>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace trustalloc {

/// An outcome an agent processed, in the order it processed them: its evidence. Replaying these
/// in order into a fresh agent reproduces its beliefs exactly (every learning rule is
/// deterministic given the sequence).
struct LearnedOutcome {
  std::uint64_t task_id = 0;
  AgentIndex assignee = 0;
  Vector requirements;
  bool success = false;
  bool own = false;      ///< this agent executed it
  bool observed = true;  ///< learned from (false: the assignee is not observed, only counted)
  bool missed = false;   ///< it waited past max_wait in the queue (never executed; not observed)
};

/// The agent's logic.
class AgentLogic {
 public:
  /// What to send or do after an input.
  struct Output {
    std::vector<Preference> preferences;      ///< answers to publish
    std::vector<Assignment> to_execute;       ///< tasks assigned to this agent, in order
    bool beliefs_changed = false;             ///< publish a new snapshot
    std::vector<negotiation::Reply> replies;  ///< answers to negotiation rounds
    std::vector<Assignment> accepted;         ///< assignments taken in (to persist)
    std::vector<LearnedOutcome> learned;      ///< outcomes processed (to persist)
    /// Own outcomes to publish again: the coordinator published again a decision this agent
    /// had finished, so its ledger never got the outcome (a reader it had not matched yet).
    std::vector<Outcome> to_republish;
    void clear() {
      preferences.clear();
      to_republish.clear();
      replies.clear();
      accepted.clear();
      learned.clear();
      to_execute.clear();
      beliefs_changed = false;
    }
  };

  /// Agent `self` of `scenario`'s team (referenced, must outlive this).
  AgentLogic(const Scenario& scenario, AgentIndex self);

  /// A task announcement; answered now, or once the agent has seen `outcomes_before` outcomes.
  std::optional<Rejection> on_announcement(const TaskAnnouncement& a, Output& out);
  /// A decision. A later decision about an unfinished task (a reallocation, with a higher
  /// sequence number) supersedes the earlier one; any other repeat is a duplicate. The decision
  /// in force again is no news, except for one of our own tasks that we finished: then the
  /// coordinator is still waiting for its outcome, which comes back in `out.to_republish`.
  std::optional<Rejection> on_assignment(const Assignment& a, Output& out);
  /// A decision sent to this agent alone, ahead of the broadcast (the direct delivery of
  /// docs/architecture.md): acted on as by on_assignment. Whichever copy comes second is no
  /// news: the broadcast copy of a decision first heard directly is not a coordinator asking
  /// again, so a finished task is not republished for it; a direct copy never republishes. A
  /// direct decision for another agent is refused (not_assignee).
  std::optional<Rejection> on_direct_assignment(const Assignment& a, Output& out);
  /// A peer's outcome: learned from once, only from the task's assignee. An outcome that
  /// arrives before its assignment waits for it.
  std::optional<Rejection> on_outcome(const Outcome& o, Output& out);
  /// A final state from the coordinator's ledger. What this agent had not learned yet — it was
  /// down, or joined late — it learns now, taking the decision from the result if it never heard
  /// it; what it knows already is ignored (results repeat outcomes by design: not a rejection).
  std::optional<Rejection> on_result(const TaskResult& r, Output& out);
  /// A negotiation round: answered as a party, by the team's strategy, from this agent's own
  /// beliefs (and, with the evidence strategy, the evidence the call shares). A call for a task
  /// already decided is stale. A call that needs results this agent has not learned yet
  /// (Call::outcomes_before) is answered once it has (the latest round of each task waits).
  std::optional<Rejection> on_negotiation_call(const negotiation::Call& call, Output& out);
  /// True when `task_id` is assigned to this agent and not finished (it was not reallocated).
  bool holds(std::uint64_t task_id) const {
    auto it = known_.find(task_id);
    return it != known_.end() && it->second.assignment.assignee == self_ &&
           !it->second.outcome_seen && !it->second.refused;
  }
  /// This agent finished a task of its own: learns from it and returns the outcome to publish
  /// (a task reallocated meanwhile is not learned from; check holds() before publishing).
  Outcome complete(std::uint64_t task_id, bool success, Output& out);
  /// The task waited past max_wait in this agent's queue (a scenario with time): reported as
  /// missed, not learned from.
  Outcome miss(std::uint64_t task_id, Output& out);
  /// This agent (a person) refuses a task of its own: it no longer holds it and learns nothing;
  /// returns the refusal to publish. When the coordinator hands the same decision out again (a
  /// restart), the refusal comes back in `out.to_republish`; a later decision giving the task
  /// back to this agent is executed again.
  Outcome refuse(std::uint64_t task_id);
  /// Own outcomes the coordinator's ledger has not confirmed with a result yet: what to publish
  /// again when a coordinator restarts (it may have died before it heard them).
  std::vector<Outcome> unconfirmed() const;

  /// Rebuilds the state of a previous incarnation from what it persisted: the assignments it
  /// accepted and the outcomes it processed, each in its original order. Own tasks accepted but
  /// not executed come back in `out.to_execute`; nothing else is reported as new.
  void restore(const std::vector<Assignment>& accepted, const std::vector<LearnedOutcome>& learned,
               Output& out);

  /// Counts a message dropped before it got here (e.g. by validation in libs/dds).
  void count_rejection(Rejection r) { reject(r); }

  /// The current beliefs.
  BeliefSnapshot snapshot() const { return beliefs_.snapshot(); }
  /// What to publish of them: all (`full`), or what changed since the previous update taken.
  BeliefUpdate take_belief_update(bool full) { return beliefs_.take_update(full); }
  const TeamBeliefs& beliefs() const { return beliefs_; }  ///< the learning models
  AgentIndex self() const { return self_; }                ///< this agent
  std::uint64_t executed() const { return executed_; }     ///< own tasks finished
  std::uint64_t successes() const { return successes_; }   ///< of which succeeded
  std::uint64_t load() const { return load_; }             ///< assigned, not finished
  /// Dropped inputs, per Rejection.
  const std::array<std::uint64_t, kRejectionKinds>& rejected() const { return rejected_; }
  /// Dropped inputs in all.
  std::uint64_t rejected_total() const;
  /// Outcomes waiting for their assignment.
  std::size_t waiting_outcomes() const { return early_.size(); }
  /// What the agent holds per task, in entries of all its per-task containers. In an open-ended
  /// team (Scenario::open_ended) a task whose result it learned leaves memory once
  /// kOpenEndedKeptTasks later ones have (remembered by id only: a decision, result or round of
  /// it heard again does nothing), so this stays bounded.
  std::size_t held() const;
  /// Outcomes processed (learned from or only counted): what the coordinator compares with its
  /// ledger's completed tasks before it decides (the snapshot's version).
  std::uint64_t outcomes_processed() const { return beliefs_.version(); }

 private:
  struct Known {
    Assignment assignment;
    bool outcome_seen = false;
    std::optional<bool> from_result;  ///< learned from the ledger's result, with this outcome
    bool direct_first =
        false;             ///< this decision came directly; its broadcast copy is still to come
    bool refused = false;  ///< we refused the decision held
    bool final = false;    ///< its result heard
    /// `a` is the decision held (a copy of it, not a later one).
    bool holds(const Assignment& a) const {
      return a.sequence_number == assignment.sequence_number && a.assignee == assignment.assignee;
    }
  };
  std::optional<Rejection> reject(Rejection r);
  void learn(Known& task, bool success, Output& out, bool evidence = true);
  void answer_ready(Output& out);
  std::optional<Rejection> answer_call(const negotiation::Call& call, Output& out);
  /// Own decision `a` to execute now, or once the results it was taken on are learned.
  void execute(const Assignment& a, Output& out);
  bool observes(AgentIndex peer) const { return peer == self_ || observed_[peer]; }
  /// Its result heard: in an open-ended team the oldest final tasks beyond the kept ones go.
  void finished(Known& k);

  const Scenario& scenario_;
  AgentIndex self_;
  TeamBeliefs beliefs_;
  std::unordered_map<std::uint64_t, Known> known_;
  std::unordered_map<std::uint64_t, Outcome> early_;
  std::map<std::uint64_t, TaskAnnouncement> pending_answers_;  // asked, not yet answerable
  std::vector<int> assigned_;
  std::vector<bool> observed_;         // peers whose outcomes it learns from
  std::vector<TrustModelSpec> specs_;  // how it reads each member's belief
  std::unique_ptr<negotiation::Strategy> strategy_;
  std::map<std::uint64_t, negotiation::Party> parties_;     // negotiations under way, by task
  std::map<std::uint64_t, negotiation::Call> early_calls_;  // ahead of our beliefs, by task
  std::vector<Assignment> early_decisions_;  // own, ahead of our beliefs (outcomes_before)
  std::uint64_t executed_ = 0, successes_ = 0, load_ = 0;
  std::map<std::uint64_t, Outcome> unconfirmed_;  // own task's outcome, until its result is heard
  std::array<std::uint64_t, kRejectionKinds> rejected_{};
  std::deque<std::uint64_t> finished_;  // open-ended: final tasks held, in the order they ended
  IdRanges forgotten_;                  // open-ended: final tasks no longer held
};

/// Most negotiations an agent keeps open at once; beyond this the oldest is forgotten.
inline constexpr std::size_t kMaxNegotiations = 64;

/// Most outcomes kept waiting for their assignment; beyond this the oldest is dropped as unknown.
inline constexpr std::size_t kMaxWaitingOutcomes = 4096;

}  // namespace trustalloc
