#include "trustalloc/core/trial_values.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {

LikelihoodTable likelihood_table(const CapabilityPosterior& p, const Vector& requirements) {
  const Vector at = p.binned(requirements);
  LikelihoodTable t;
  for (int i = 0; i < p.dimensions(); ++i) {
    const Vector& g = p.grid(i);
    Vector learn(g.size()), predict(g.size());
    for (Eigen::Index c = 0; c < g.size(); ++c) {
      learn[c] = p.sigma(g[c], at[i]);
      predict[c] = p.sigma(g[c], requirements[i]);
    }
    t.learn.push_back(std::move(learn));
    t.predict.push_back(std::move(predict));
  }
  return t;
}

double tabled_predictive(const std::vector<Vector>& w, const LikelihoodTable& t) {
  double q = 1;
  for (std::size_t i = 0; i < w.size(); ++i) q *= w[i].dot(t.predict[i]);
  return q;
}

void tabled_observe(std::vector<Vector>& w, const LikelihoodTable& t, bool success) {
  const std::size_t n = w.size();
  std::vector<double> others(n, 1.0);  // failures: Π_{j≠i} E_j[σ_j], before any update
  if (!success) {
    std::vector<double> e(n);
    for (std::size_t i = 0; i < n; ++i) e[i] = w[i].dot(t.learn[i]);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) others[i] *= e[j];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (success) {
      w[i] = w[i].cwiseProduct(t.learn[i]);
    } else {
      w[i] = w[i].cwiseProduct((1.0 - others[i] * t.learn[i].array()).matrix());
    }
    const double total = w[i].sum();
    if (total > 0 && std::isfinite(total)) {
      w[i] /= total;
    } else {
      w[i].setConstant(1.0 / static_cast<double>(w[i].size()));
    }
  }
}

TrialValues::TrialValues(const CapabilityPosterior& p, const std::vector<LikelihoodTable>& tables,
                         const std::vector<double>& slope, const std::vector<double>& intercept,
                         const std::vector<double>& others)
    : tables_(tables), slope_(slope), intercept_(intercept), others_(others) {
  for (int i = 0; i < p.dimensions(); ++i) w_.push_back(p.marginal(i));
  exact_ = p.exact();
  now_q_.resize(tables.size());
  for (std::size_t k = 0; k < tables.size(); ++k) now_q_[k] = predictive(w_, k);
  now_ = worth(w_);
}

double TrialValues::predictive(const std::vector<Vector>& w, std::size_t k) const {
  return tabled_predictive(w, tables_[k]);
}

double TrialValues::worth(const std::vector<Vector>& w) const {
  double v = 0;
  for (std::size_t k = 0; k < tables_.size(); ++k)
    v += std::max(slope_[k] * predictive(w, k) + intercept_[k], others_[k]);
  return v;
}

double TrialValues::value(std::size_t j) const {
  if (exact_) return 0.0;
  // The outcome's probability is the predictive at the task; the updates are
  // CapabilityPosterior::observe's, which reads the task where it learns.
  const double success = now_q_[j];
  std::vector<Vector> ws = w_, wf = w_;
  tabled_observe(ws, tables_[j], true);
  tabled_observe(wf, tables_[j], false);
  const double gain = success * worth(ws) + (1.0 - success) * worth(wf) - now_;
  return std::max(0.0, gain);
}

}  // namespace trustalloc
