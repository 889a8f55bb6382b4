#pragma once
/// The value of a trial (value_of_trial, capability_posterior.hpp) at every task of a sample at
/// once, for the opportunistic rule (docs/model.md, "Exploration"). The likelihood at each grid
/// point is tabulated once per task (`LikelihoodTable`), so a trial's value costs
/// O(tasks · dims · cells) and all of them O(tasks² · dims · cells), with no exponentials.
///
/// Usage:
///   std::vector<LikelihoodTable> t;  for (x : sample) t.push_back(likelihood_table(p, x));
///   TrialValues v(p, t, slope, intercept, others);   // E_k(q) = slope_k q + intercept_k
///   double g = v.value(j);                           // = value_of_trial(p, sample[j], ...)

#include "trustalloc/core/capability_posterior.hpp"
#include "trustalloc/core/types.hpp"

#include <vector>

namespace trustalloc {

/// P(success | λ_i) of one task at each grid point, per dimension: where the posterior learns
/// from it (its bin's centre, or the task) and where it is predicted (the task).
struct LikelihoodTable {
  std::vector<Vector> learn;
  std::vector<Vector> predict;
};

LikelihoodTable likelihood_table(const CapabilityPosterior& p, const Vector& requirements);

/// On marginals `w` (per dimension, as CapabilityPosterior::marginal): the predictive of the
/// table's task, Π_i E[σ_i]; and CapabilityPosterior::observe's one-pass update on its outcome.
double tabled_predictive(const std::vector<Vector>& w, const LikelihoodTable& t);
void tabled_observe(std::vector<Vector>& w, const LikelihoodTable& t, bool success);

class TrialValues {
 public:
  /// The agent's E on task k at success probability q is slope[k]·q + intercept[k]; others[k]
  /// the best E of the rest of the team. All four are referenced and must outlive this.
  TrialValues(const CapabilityPosterior& p, const std::vector<LikelihoodTable>& tables,
              const std::vector<double>& slope, const std::vector<double>& intercept,
              const std::vector<double>& others);

  /// The agent's predictive on task k now.
  double predictive(std::size_t k) const { return now_q_[k]; }
  /// Σ_y P(y | j) Σ_k max(E_y(k), others[k]) − Σ_k max(E(k), others[k]), never negative.
  double value(std::size_t j) const;

 private:
  double worth(const std::vector<Vector>& w) const;
  double predictive(const std::vector<Vector>& w, std::size_t k) const;

  const std::vector<LikelihoodTable>& tables_;
  const std::vector<double>& slope_;
  const std::vector<double>& intercept_;
  const std::vector<double>& others_;
  std::vector<Vector> w_;  // the marginals
  std::vector<double> now_q_;
  double now_ = 0;  // worth(w_)
  bool exact_ = false;
};

}  // namespace trustalloc
