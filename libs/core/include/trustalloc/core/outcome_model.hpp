#pragma once
/// The hidden truth of a simulation: how likely a trustee is to succeed at a task.

#include "trustalloc/core/random.hpp"
#include "trustalloc/core/types.hpp"

namespace trustalloc {

/// The true success probability of an agent with capabilities λ on a task λ̄.
struct OutcomeModel {
  enum class Kind {
    Logistic,       ///< Π_i 1 / (1 + exp((λ̄_i − λ_i) / η))  ([ATTA] "true trust")
    UniformBelief,  ///< finite-β trust on [λ − h, λ + h]  ([BTM] simulation)
  };
  Kind kind = Kind::Logistic;  ///< which formula
  double eta = 1.0 / 50.0;     ///< η of the logistic model
  double beta = 1000.0;        ///< β of the uniform-belief model
  double halfwidth = 0.01;     ///< h of the uniform-belief model

  /// P(success).
  double success_probability(const Vector& capabilities, const Vector& requirements) const;
  /// Success when a uniform draw `x` ∈ [0,1) is ≤ P(success).
  bool succeeds(const Vector& capabilities, const Vector& requirements, double x) const {
    return x <= success_probability(capabilities, requirements);
  }
};

}  // namespace trustalloc
