#pragma once
/// Basic value types shared by the whole core: capability vectors, agent kinds, belief bounds.

#include <Eigen/Core>

#include <optional>
#include <string>

namespace trustalloc {

/// A point in the capability hypercube [0,1]^n: an agent's capabilities or a task's requirements.
using Vector = Eigen::VectorXd;

/// Whether an agent is a person or a machine; it selects default costs and the trust form.
enum class AgentKind { Human, Robot };

/// "human" or "robot".
const char* to_string(AgentKind kind);

/// Why `point` is not a valid point of [0,1]^dimensions, or nothing when it is.
/// Checks size, finiteness and range; the message names the first offending component.
std::optional<std::string> check_point(const Vector& point, int dimensions);

/// A trustor's belief about one trustee: per dimension, the capability is uniform on [lower,
/// upper].
struct Bounds {
  Vector lower;  ///< ℓ_i, one per dimension
  Vector upper;  ///< u_i, one per dimension

  /// Nothing known: [0, 1] in every dimension.
  static Bounds uninformed(int dimensions);
  /// A box of half-width `halfwidth` around `centre`, clipped to [0, 1].
  static Bounds around(const Vector& centre, double halfwidth);
  /// Number of capability dimensions.
  int dimensions() const { return static_cast<int>(lower.size()); }
};

/// Why `bounds` is not a valid belief in n dimensions (0 ≤ ℓ ≤ u ≤ 1, finite), or nothing.
std::optional<std::string> check_bounds(const Bounds& bounds, int dimensions);

}  // namespace trustalloc
