#pragma once
/// Every agent's beliefs as the coordinator learns them itself from the ledger's results, in
/// lockstep (docs/architecture.md, "Replicated beliefs"): an agent's belief is a function of the
/// scenario and the results it has learned from (TeamBeliefs, AgentLogic::learn), so a
/// coordinator that learns the same results in the same order holds the same beliefs without
/// waiting for N agents to publish theirs. The agents' published beliefs check it.
///
/// Trustors that learn a trustee alike (the same model, the same prior, both observing it or
/// both not) hold the same belief about it, so one model serves them all: a team whose agents
/// learn alike costs a few fits per result, not one per agent.
///
/// Usage:
///   BeliefReplica replica(scenario);
///   replica.learn(result);                                   // every final state, in order
///   const Bounds& b = replica.belief(trustor, trustee);
///   if (replica.check(trustor, entry, update.version) == BeliefCheck::Different) ...

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <vector>

namespace trustalloc {

/// Whether lockstep decisions of `scenario` use replicated beliefs: `team.beliefs` is
/// `replicated` (the default), the coordinator predicts
/// the agents' preferences (Protocol::Predict), decides one task at a time with every view
/// current (max_in_flight 1, staleness 0) and the team has no time (no queues: an agent learns
/// its own outcome when the ledger does). Agents of such a team publish their beliefs as a
/// check, not for every decision.
bool replicates_beliefs(const Scenario& scenario);

/// What a published belief says about the replica.
enum class BeliefCheck {
  Same,       ///< the replica held the same belief at that version
  Different,  ///< the agent learns otherwise (another belief, or other evidence)
  Unknown,    ///< the replica is not there yet, or has learned more about that member since
};

/// The beliefs of every trustor about every trustee, learned from results.
class BeliefReplica {
 public:
  /// Every belief at its prior.
  explicit BeliefReplica(const Scenario& scenario);

  /// Learns a final state as every agent learns it from the result: a missed task is counted
  /// and learned from by nobody; a trustor that does not observe the assignee only counts it.
  void learn(const TaskResult& result);
  /// Results learned: the version of every replicated agent's beliefs.
  std::uint64_t version() const { return version_; }
  /// What `trustor` believes about `trustee` now.
  const Bounds& belief(AgentIndex trustor, AgentIndex trustee) const;
  /// The outcomes of `trustee` that `trustor` has learned from.
  std::uint64_t observations(AgentIndex trustor, AgentIndex trustee) const;
  /// `trustor`'s published belief `entry`, part of an update at `version`, against what the
  /// replica held at that version.
  BeliefCheck check(AgentIndex trustor, const PeerBelief& entry, std::uint64_t version) const;
  /// Whether two trustors learn every trustee alike (one model serves both for each): they hold
  /// the same beliefs, read them the same way, and so answer the same question the same way.
  bool alike(AgentIndex a, AgentIndex b) const;
  /// Models held (one per trustee and way of learning it): what a result costs in fits.
  std::size_t models() const;

 private:
  struct Learner {
    TrusteeModel model;
    bool observes;                 // its trustors learn from this trustee's outcomes
    std::uint64_t changed_at = 0;  // the version at which it last learned
  };
  const Learner& learner(AgentIndex trustor, AgentIndex trustee) const {
    return learners_[trustee][of_[trustee][trustor]];
  }

  std::vector<std::vector<Learner>> learners_;  // [trustee]
  std::vector<std::vector<std::uint32_t>> of_;  // [trustee][trustor]: index in learners_
  std::uint64_t version_ = 0;
};

}  // namespace trustalloc
