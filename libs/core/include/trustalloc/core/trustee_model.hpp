#pragma once
/// One trustor's model of one trustee: a belief, how trust is read from it, how it learns.
///
/// Usage:
///   TrusteeModel model(Bounds::uninformed(2), TrustModelSpec::artificial_learned(25));
///   double tau = model.trust(task);      // P(success) on any task, seen before or not
///   model.observe(task, /*success=*/true);

#include "trustalloc/core/bound_fit.hpp"
#include "trustalloc/core/trust.hpp"

#include <optional>

namespace trustalloc {

/// How a belief changes after an observed outcome.
enum class UpdateRule {
  None,     ///< fixed belief (known or already converged)
  Fit,      ///< exact bin fit, incremental (artificial trust)
  Adam,     ///< the published Adam procedure after every outcome (baseline)
  Natural,  ///< [BTM] Algorithm 1 (natural trust)
};

/// How trust is computed from a belief.
enum class TrustForm {
  Step,      ///< β → ∞ closed form
  Logistic,  ///< finite β, ζ = 1 closed form
  Natural,   ///< finite β_i, ζ_i, integrated numerically
};

/// Everything that defines a trust model apart from its current belief.
struct TrustModelSpec {
  UpdateRule update = UpdateRule::None;    ///< learning rule
  TrustForm form = TrustForm::Step;        ///< trust formula
  int bins = 25;                           ///< bins per dimension for Fit and Adam
  double beta = 1000.0;                    ///< β of the Logistic form
  NaturalTrustParams natural;              ///< β_i, ζ_i of the Natural form
  AdamOptions adam = AdamOptions::atta();  ///< settings of the Adam rule

  /// Robot trustor with a fixed belief.
  static TrustModelSpec artificial_fixed() { return {}; }
  /// Robot trustor learning by exact bin fit.
  static TrustModelSpec artificial_learned(int bins);
  /// Human trustor: Algorithm 1 updates, natural trust with β, ζ.
  static TrustModelSpec natural_trust(NaturalTrustParams params);
};

/// τ under `spec` from `bounds` alone (no learning state needed).
double trust_of(const TrustModelSpec& spec, const Bounds& bounds, const Vector& requirements);

/// A belief about one trustee, updated from its outcomes.
class TrusteeModel {
 public:
  /// Starts from `initial` (checked by the caller).
  TrusteeModel(Bounds initial, TrustModelSpec spec);

  /// τ = P(success) on a task with `requirements`.
  double trust(const Vector& requirements) const;
  /// Learns from one outcome of this trustee. For the Fit rule the outcome goes into the bins
  /// at once and the belief is fitted again when it is next read (bounds(), trust(), loss()),
  /// always from the initial belief: the belief is a function of the initial belief and the
  /// evidence alone, the same to the bit whether read after every outcome or once after a
  /// burst (which then costs one fit, not one per outcome).
  void observe(const Vector& requirements, bool success);
  /// The same with the outcome counted as `weight` observations in the bins (Fit and Adam); the
  /// other rules take it whole when weight ≥ 0.5 and ignore it otherwise.
  void observe(const Vector& requirements, bool success, double weight);

  const Bounds& bounds() const {
    refresh();
    return bounds_;
  }                                                     ///< the current belief
  const TrustModelSpec& spec() const { return spec_; }  ///< the model's settings
  long observations() const { return observations_; }   ///< outcomes seen
  /// The bin objective at the current belief (0 for rules without bins).
  double loss() const {
    refresh();
    return loss_;
  }
  /// The binned history (present for Fit and Adam).
  const std::optional<OutcomeBins>& bins() const { return bins_; }

 private:
  void refresh() const;  // the pending fit, if any

  TrustModelSpec spec_;
  Bounds initial_;  // where every fit starts (Fit rule)
  // The belief is a cache of the fit of bins_ (Fit rule): refreshed on read, hence mutable.
  mutable Bounds bounds_;
  std::optional<OutcomeBins> bins_;
  long observations_ = 0;
  mutable double loss_ = 0.0;
  mutable bool fit_pending_ = false;
};

}  // namespace trustalloc
