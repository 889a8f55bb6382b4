#pragma once
/// The allocation rule: the task goes to the candidate with the largest expected total reward;
/// candidates within `tolerance` of the best are split by fewest tasks so far, then human before
/// robot, then lowest index. Deterministic.

#include "trustalloc/core/types.hpp"

#include <cstddef>
#include <vector>

namespace trustalloc {

/// What the rule needs to know about one candidate.
struct Candidate {
  double expected_reward = 0.0;       ///< E of giving the task to this agent
  int assigned = 0;                   ///< tasks this agent has had so far
  AgentKind kind = AgentKind::Robot;  ///< for the human-first tie-break
};

/// The chosen candidate and its expected total reward.
struct Decision {
  std::size_t agent = 0;         ///< index into the candidates
  double expected_reward = 0.0;  ///< its E
};

/// Picks the candidate as above. `candidates` must be non-empty; `tolerance` ≥ 0 (α).
Decision allocate(const std::vector<Candidate>& candidates, double tolerance);

/// True when candidate `a` wins the tie-break against `b` (both within tolerance).
bool wins_tie(const Candidate& a, std::size_t index_a, const Candidate& b, std::size_t index_b);

}  // namespace trustalloc
