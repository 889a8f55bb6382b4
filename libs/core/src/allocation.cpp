#include "trustalloc/core/allocation.hpp"

namespace trustalloc {

bool wins_tie(const Candidate& a, std::size_t index_a, const Candidate& b, std::size_t index_b) {
  if (a.assigned != b.assigned) return a.assigned < b.assigned;
  if (a.kind != b.kind) return a.kind == AgentKind::Human;
  return index_a < index_b;
}

Decision allocate(const std::vector<Candidate>& candidates, double tolerance) {
  double best = candidates[0].expected_reward;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    if (candidates[i].expected_reward > best) best = candidates[i].expected_reward;
  }
  // Exact ties must stay ties when α = 0, whatever the rounding of the E computation.
  const double floor = best - tolerance - 1e-12;
  std::size_t chosen = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].expected_reward < floor) continue;
    if (chosen == candidates.size() || wins_tie(candidates[i], i, candidates[chosen], chosen)) {
      chosen = i;
    }
  }
  return {chosen, candidates[chosen].expected_reward};
}

}  // namespace trustalloc
