#pragma once
/// Streams of task requirements in [0,1]^n.

#include "trustalloc/core/random.hpp"
#include "trustalloc/core/types.hpp"

#include <vector>

namespace trustalloc {

/// Draws task requirements: uniform, half-normal per dimension (a draw outside [0,1] is drawn
/// again, the whole vector), or a fixed list replayed in order (cycled when exhausted).
class TaskGenerator {
 public:
  enum class Kind { Uniform, HalfNormal, List };

  /// Uniform on [0,1]^n.
  static TaskGenerator uniform(int dimensions);
  /// |N(0, σ_i)| per dimension, truncated to [0,1] by redrawing the vector.
  static TaskGenerator half_normal(Vector sigma);
  /// The given tasks in order; `tasks` must be non-empty and valid.
  static TaskGenerator list(std::vector<Vector> tasks);

  /// The next task's requirements.
  Vector next(Rng& rng);
  /// Restarts a list from its first task.
  void reset() { cursor_ = 0; }

  Kind kind() const { return kind_; }                          ///< the distribution
  int dimensions() const { return dimensions_; }               ///< n
  const Vector& sigma() const { return sigma_; }               ///< σ of the half-normal
  const std::vector<Vector>& tasks() const { return tasks_; }  ///< the fixed list

 private:
  Kind kind_ = Kind::Uniform;
  int dimensions_ = 0;
  Vector sigma_;
  std::vector<Vector> tasks_;
  std::size_t cursor_ = 0;
};

}  // namespace trustalloc
