#pragma once
/// One agent's trust in every member of its team (itself included), and the preference it
/// derives from it for a task. Shared by trust-agent (which learns) and the coordinator (which
/// evaluates the same function on belief snapshots).

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/work_forecast.hpp"

#include <vector>

namespace trustalloc {

/// How `trustor` reads and learns its belief about `trustee` (see AgentSpec::judgement).
TrustModelSpec trustor_model(const Scenario& scenario, AgentIndex trustor, AgentIndex trustee);

/// Per team member, whether `trustor` learns from its outcomes (AgentSpec::observes; its own
/// always).
std::vector<bool> observed_peers(const Scenario& scenario, AgentIndex trustor);

/// trustor_model for every pair: [trustor][trustee].
std::vector<std::vector<TrustModelSpec>> trustor_models(const Scenario& scenario);

/// The preference of `trustor` for a task, from its beliefs about every member: E per
/// candidate, and the candidate the allocation rule picks given `assigned` task counts.
/// `models` is trustor_models(scenario)[trustor].
/// With `work` (one Forecast per agent: a team with time that allocates with capacity), the
/// trust of each candidate is its effective trust at its predicted start and the choice is
/// allocate_with_capacity (docs/capacity.md, "The coordinator's rule").
Preference preference_from(const Scenario& scenario, AgentIndex trustor,
                           const std::vector<TrustModelSpec>& models,
                           const std::vector<Bounds>& beliefs, std::uint64_t task_id,
                           const Vector& requirements, const std::vector<int>& assigned,
                           const std::vector<Forecast>& work = {});

/// What the allocation rule's tie-breaks need to know about `scenario`'s team, given the task
/// counts so far (for negotiation, reallocation and the fallback rule).
negotiation::Context decision_context(const Scenario& scenario, const std::vector<int>& assigned);

/// What applying a BeliefUpdate to the beliefs held did.
enum class BeliefApply {
  Applied,  ///< the held beliefs are now the update's version
  Stale,    ///< older than what is held: nothing changed
  Gap,      ///< a delta that follows an update never held: nothing changed until a full one comes
};

/// Applies `update` to `held`, the same agent's beliefs. A delta carries every member changed
/// since its base version, so it applies to any state between that base and its own version.
BeliefApply apply_update(const BeliefUpdate& update, BeliefSnapshot& held);

/// `snapshot` as a full update.
BeliefUpdate full_update(const BeliefSnapshot& snapshot);

/// A trustor's learning models of every team member.
class TeamBeliefs {
 public:
  /// Starts from every member's prior in the scenario.
  TeamBeliefs(const Scenario& scenario, AgentIndex trustor);

  /// Learns from an outcome of `trustee` and counts it.
  void observe(AgentIndex trustee, const Vector& requirements, bool success);
  /// Counts an outcome this trustor does not learn from (it does not observe that trustee).
  void skip() { ++version_; }
  /// The preference for a task given the task counts so far.
  Preference preference(std::uint64_t task_id, const Vector& requirements,
                        const std::vector<int>& assigned) const;
  /// The current beliefs, tagged with the number of outcomes processed.
  BeliefSnapshot snapshot() const;
  /// What to publish: every belief (`full`), or those changed since the previous update taken.
  /// Either way the next delta starts from here.
  BeliefUpdate take_update(bool full);
  /// The beliefs about `peers` (each once), at the current version: what to persist.
  BeliefUpdate beliefs_of(const std::vector<AgentIndex>& peers) const;

  std::uint64_t version() const { return version_; }  ///< outcomes processed
  const TrusteeModel& model(AgentIndex trustee) const { return models_[trustee]; }  ///< one belief

 private:
  const Scenario& scenario_;
  AgentIndex trustor_;
  std::vector<TrustModelSpec> specs_;
  std::vector<TrusteeModel> models_;
  std::uint64_t version_ = 0;
  std::vector<bool> changed_;    // since the last take_update
  std::uint64_t published_ = 0;  // version of the last take_update
};

}  // namespace trustalloc
