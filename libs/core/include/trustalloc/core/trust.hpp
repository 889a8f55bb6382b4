#pragma once
/// Trust = P(success) of a trustee on a task, from a uniform belief over its capabilities.
/// Artificial trust (step and finite-β closed forms) and natural trust (finite β, ζ, integrated).

#include "trustalloc/core/types.hpp"

namespace trustalloc {

/// ψ for one dimension with a step success function (β → ∞): 1 below ℓ, 0 above u, linear between.
/// A requirement exactly on ℓ gives 1, exactly on u gives 0; ℓ = u is a step at ℓ.
inline double psi_step(double requirement, double lower, double upper) {
  if (requirement <= lower) return 1.0;
  if (requirement >= upper) return 0.0;
  return (upper - requirement) / (upper - lower);
}

/// ψ for one dimension with a logistic success function of pragmatism β and ζ = 1 (closed form).
double psi_logistic(double requirement, double lower, double upper, double beta);

/// ψ for one dimension with pragmatism β and skepticism ζ, by composite Gauss–Legendre
/// integration over [ℓ, u] with `parts` sub-intervals (3 nodes each).
double psi_integrated(double requirement, double lower, double upper, double beta, double zeta,
                      int parts);

/// Artificial trust with the step success function: Π_i ψ_step.
double trust_step(const Bounds& belief, const Vector& requirements);

/// Artificial trust with a logistic success function of pragmatism β (ζ = 1): Π_i ψ_logistic.
double trust_logistic(const Bounds& belief, const Vector& requirements, double beta);

/// Per-person parameters of natural trust (fitted to a person's trust ratings in [BTM]).
struct NaturalTrustParams {
  Vector beta;     ///< pragmatism β_i > 0 per dimension
  Vector zeta;     ///< skepticism ζ_i > 0 per dimension
  int parts = 10;  ///< integration sub-intervals per dimension ([BTM] used 10)
};

/// Natural trust: Π_i (1/(u_i−ℓ_i)) ∫ [1/(1+exp(β_i(λ̄_i−λ)))]^ζ_i dλ.
double trust_natural(const Bounds& belief, const Vector& requirements,
                     const NaturalTrustParams& params);

/// Expected total reward of giving a task to an agent:
/// E = τ (r_s − c) + (1 − τ)(r_f − c).
inline double expected_total_reward(double trust, double reward_success, double reward_failure,
                                    double cost) {
  return trust * (reward_success - cost) + (1.0 - trust) * (reward_failure - cost);
}

}  // namespace trustalloc
