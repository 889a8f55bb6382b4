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

TrialValues::TrialValues(const CapabilityPosterior& p, const std::vector<LikelihoodTable>& tables,
                         const std::vector<double>& slope, const std::vector<double>& intercept,
                         const std::vector<double>& others)
    : p_(p), tables_(tables), slope_(slope), intercept_(intercept), others_(others) {
  for (int i = 0; i < p.dimensions(); ++i) w_.push_back(p.marginal(i));
  exact_ = p.exact();
  now_q_.resize(tables.size());
  for (std::size_t k = 0; k < tables.size(); ++k) now_q_[k] = predictive(w_, k);
  now_ = worth(w_);
}

double TrialValues::predictive(const std::vector<Vector>& w, std::size_t k) const {
  double q = 1;
  for (std::size_t i = 0; i < w.size(); ++i) q *= w[i].dot(tables_[k].predict[i]);
  return q;
}

double TrialValues::worth(const std::vector<Vector>& w) const {
  double v = 0;
  for (std::size_t k = 0; k < tables_.size(); ++k)
    v += std::max(slope_[k] * predictive(w, k) + intercept_[k], others_[k]);
  return v;
}

double TrialValues::value(std::size_t j) const {
  if (exact_) return 0.0;
  const std::vector<Vector>& s = tables_[j].learn;
  const std::size_t n = w_.size();
  // The outcome's probability is the predictive at the task; the updates are
  // CapabilityPosterior::observe's, which reads the task where it learns.
  const double success = now_q_[j];
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) e[i] = w_[i].dot(s[i]);
  std::vector<Vector> ws(n), wf(n);
  for (std::size_t i = 0; i < n; ++i) {
    double others = 1;
    for (std::size_t k = 0; k < n; ++k) {
      if (k != i) others *= e[k];
    }
    ws[i] = w_[i].cwiseProduct(s[i]);
    wf[i] = w_[i].cwiseProduct((1.0 - others * s[i].array()).matrix());
    for (Vector* v : {&ws[i], &wf[i]}) {
      const double total = v->sum();
      if (total > 0 && std::isfinite(total)) {
        *v /= total;
      } else {
        v->setConstant(1.0 / static_cast<double>(v->size()));
      }
    }
  }
  const double gain = success * worth(ws) + (1.0 - success) * worth(wf) - now_;
  return std::max(0.0, gain);
}

}  // namespace trustalloc
