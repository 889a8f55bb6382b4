#include "trustalloc/core/belief_replica.hpp"

#include "trustalloc/core/team_beliefs.hpp"

#include <cmath>

namespace trustalloc {
namespace {

bool same(const Vector& a, const Vector& b) {
  return a.size() == b.size() && a == b;
}

// Two specs that learn and read a belief alike: from the same prior and evidence they hold the
// same belief.
bool same_learning(const TrustModelSpec& a, const TrustModelSpec& b) {
  return a.update == b.update && a.form == b.form && a.bins == b.bins && a.beta == b.beta &&
         same(a.natural.beta, b.natural.beta) && same(a.natural.zeta, b.natural.zeta) &&
         a.natural.parts == b.natural.parts && a.adam.learning_rate == b.adam.learning_rate &&
         a.adam.max_iterations == b.adam.max_iterations &&
         a.adam.weight_decay == b.adam.weight_decay && a.adam.stop_loss == b.adam.stop_loss &&
         a.adam.initial_lower == b.adam.initial_lower &&
         a.adam.initial_upper == b.adam.initial_upper;
}

// A published belief and the replica's agree to a margin far below any difference learning makes
// (the same code on the same inputs gives the same bits; another CPU may round otherwise).
constexpr double kAgree = 1e-9;

bool close(const Vector& a, const Vector& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!(std::abs(a[i] - b[i]) <= kAgree)) return false;
  }
  return true;
}

}  // namespace

bool replicates_beliefs(const Scenario& scenario) {
  return scenario.team.replicate_beliefs && scenario.team.protocol == Protocol::Predict &&
         scenario.team.max_in_flight == 1 && scenario.team.staleness == 0 && !scenario.time;
}

BeliefReplica::BeliefReplica(const Scenario& scenario)
    : learners_(scenario.agents.size()),
      of_(scenario.agents.size(), std::vector<std::uint32_t>(scenario.agents.size(), 0)) {
  const std::size_t n = scenario.agents.size();
  std::vector<std::vector<bool>> observed(n);
  for (AgentIndex trustor = 0; trustor < n; ++trustor)
    observed[trustor] = observed_peers(scenario, trustor);
  for (AgentIndex trustee = 0; trustee < n; ++trustee) {
    auto& learners = learners_[trustee];
    for (AgentIndex trustor = 0; trustor < n; ++trustor) {
      const TrustModelSpec spec = trustor_model(scenario, trustor, trustee);
      const bool observes = observed[trustor][trustee];
      std::uint32_t k = 0;
      while (k < learners.size() &&
             !(learners[k].observes == observes && same_learning(learners[k].model.spec(), spec)))
        ++k;
      if (k == learners.size())
        learners.push_back({TrusteeModel(scenario.agents[trustee].belief, spec), observes});
      of_[trustee][trustor] = k;
    }
  }
}

void BeliefReplica::learn(const TaskResult& result) {
  ++version_;
  if (result.missed) return;  // counted, learned from by nobody
  const AgentIndex trustee = result.decision.assignee;
  if (trustee >= learners_.size()) return;
  for (Learner& l : learners_[trustee]) {
    if (!l.observes) continue;
    l.model.observe(result.decision.requirements, result.success);
    l.changed_at = version_;
  }
}

const Bounds& BeliefReplica::belief(AgentIndex trustor, AgentIndex trustee) const {
  return learner(trustor, trustee).model.bounds();
}

std::uint64_t BeliefReplica::observations(AgentIndex trustor, AgentIndex trustee) const {
  return static_cast<std::uint64_t>(learner(trustor, trustee).model.observations());
}

BeliefCheck BeliefReplica::check(AgentIndex trustor, const PeerBelief& entry,
                                 std::uint64_t version) const {
  if (trustor >= of_.size() || entry.peer >= of_.size() || version > version_)
    return BeliefCheck::Unknown;
  if (learner(trustor, entry.peer).changed_at > version)
    return BeliefCheck::Unknown;  // learned more since
  const Bounds& held = belief(trustor, entry.peer);
  const bool same = entry.observations == observations(trustor, entry.peer) &&
                    close(held.lower, entry.bounds.lower) && close(held.upper, entry.bounds.upper);
  return same ? BeliefCheck::Same : BeliefCheck::Different;
}

bool BeliefReplica::alike(AgentIndex a, AgentIndex b) const {
  for (const auto& of : of_) {
    if (of[a] != of[b]) return false;
  }
  return true;
}

std::size_t BeliefReplica::models() const {
  std::size_t m = 0;
  for (const auto& l : learners_) m += l.size();
  return m;
}

}  // namespace trustalloc
