#pragma once
/// Rewards and costs as weighted linear forms of a task's requirements.

#include "trustalloc/core/types.hpp"

namespace trustalloc {

/// f(λ̄) = weights · λ̄ + bias.
struct LinearForm {
  Vector weights;   ///< one weight per dimension
  double bias = 0;  ///< constant term

  /// The form's value at `requirements`.
  double operator()(const Vector& requirements) const { return weights.dot(requirements) + bias; }
  /// A form that is zero everywhere.
  static LinearForm zero(int dimensions) { return {Vector::Zero(dimensions), 0.0}; }
  /// `scale` times the sum of the requirements.
  static LinearForm sum(int dimensions, double scale) {
    return {Vector::Constant(dimensions, scale), 0.0};
  }
};

/// Reward for success r_s and for failure r_f (a penalty when negative), both per task.
struct RewardModel {
  LinearForm success;  ///< r_s = f_r(λ̄)
  LinearForm failure;  ///< r_f
};

}  // namespace trustalloc
