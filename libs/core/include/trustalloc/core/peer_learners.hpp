#pragma once
/// What a practitioner would use instead of the trust model (docs/model.md, "Peers"): each learns
/// one agent's chance of success from that agent's outcomes, from its own description.
///
/// Usage:
///   BetaReputation beta;            beta.observe(true);          beta.trust();
///   LogisticLearner lr(n);          lr.observe(task, success);   lr.trust(task);
///   Vector w = lr.sample(rng);      lr.trust_with(w, task);      // Thompson sampling

#include "trustalloc/core/random.hpp"
#include "trustalloc/core/types.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace trustalloc {

/// Beta reputation (Jøsang & Ismail 2002): the agent's successes s and failures f, whatever the
/// task; P(success) = (s + 1)/(s + f + 2), the mean of Beta(s + 1, f + 1).
class BetaReputation {
 public:
  void observe(bool success) { (success ? successes_ : failures_) += 1.0; }
  double trust() const { return (successes_ + 1.0) / (successes_ + failures_ + 2.0); }

 private:
  double successes_ = 0.0, failures_ = 0.0;
};

/// Bayesian logistic regression of success on x = [1, λ̄]: prior w ~ N(0, v·I) (v = 10), the
/// posterior approximated by Laplace as N(ŵ, H⁻¹) — ŵ the maximum a posteriori (Newton's method
/// from the previous ŵ, refitted on every outcome), H the Hessian of the negative log posterior
/// there: Σ pᵢ(1 − pᵢ)xᵢxᵢᵀ + I/v.
class LogisticLearner {
 public:
  explicit LogisticLearner(int dimensions, double prior_variance = 10.0);

  void observe(const Vector& requirements, bool success);
  /// σ(ŵᵀx): the plug-in estimate (greedy).
  double trust(const Vector& requirements) const { return trust_with(map_, requirements); }
  /// σ(wᵀx) for weights w.
  double trust_with(const Vector& w, const Vector& requirements) const;
  /// One draw from the approximate posterior (Thompson sampling).
  Vector sample(Rng& rng) const;

  const Vector& map() const { return map_; }  ///< ŵ
  Eigen::MatrixXd covariance() const;         ///< H⁻¹
  /// The gradient of the log posterior at w (zero at ŵ).
  Vector gradient(const Vector& w) const;

 private:
  void fit();
  void factor_hessian();  // at map_

  double prior_precision_;
  Eigen::MatrixXd x_;  // one row [1, λ̄] per outcome (capacity doubles)
  Eigen::VectorXd y_;
  Eigen::Index count_ = 0;
  Vector map_;
  Eigen::LLT<Eigen::MatrixXd> hessian_;
};

}  // namespace trustalloc
