#pragma once
/// Learning one trustee's bounds from a stream of observed tasks ([BTM] simulation, Figure 1 of
/// [AIHRI]).

#include "trustalloc/core/scenario.hpp"

namespace trustalloc {

/// The belief after a number of observed tasks.
struct ConvergencePoint {
  int tasks = 0;    ///< outcomes observed
  Bounds bounds;    ///< the learned belief
  double loss = 0;  ///< bin objective at that belief
};

/// Result of a convergence experiment.
struct ConvergenceResult {
  std::string trustee;                        ///< the learned agent's id
  Vector truth;                               ///< true capabilities
  Bounds bounds;                              ///< final belief
  double loss = 0;                            ///< final bin objective
  Vector offset;                              ///< |ℓ_i − λ_i| + |u_i − λ_i| per dimension
  std::vector<ConvergencePoint> trajectory;   ///< after every task
  std::vector<ConvergencePoint> checkpoints;  ///< at the scenario's checkpoints that were reached
};

/// Observes `tasks` tasks of the scenario's convergence trustee, learning after each one.
ConvergenceResult converge(const Scenario& scenario, int tasks, std::uint64_t seed);

/// |ℓ_i − λ_i| + |u_i − λ_i| per dimension.
Vector bound_offset(const Bounds& bounds, const Vector& truth);

}  // namespace trustalloc
