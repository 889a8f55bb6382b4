#include "trustalloc/core/capability_posterior.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {

CapabilityPosterior::CapabilityPosterior(const Bounds& prior, int bins, int cells, double eta)
    : dims_(static_cast<int>(prior.lower.size())), cells_(cells), bins_(bins), eta_(eta) {
  for (int i = 0; i < dims_; ++i) {
    const double lo = prior.lower[i], hi = prior.upper[i];
    Vector g(cells_);
    for (int c = 0; c < cells_; ++c)
      g[c] = cells_ == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * c / (cells_ - 1.0);
    grid_.push_back(g);
    weights_.push_back(Vector::Constant(cells_, 1.0 / cells_));
  }
}

Vector CapabilityPosterior::binned(const Vector& requirements) const {
  if (bins_ <= 0) return requirements;
  Vector x(requirements.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double b = std::min(std::floor(requirements[i] * bins_), bins_ - 1.0);
    x[i] = (b + 0.5) / bins_;
  }
  return x;
}

double CapabilityPosterior::sigma(double lambda, double requirement) const {
  return 1.0 / (1.0 + std::exp(-(lambda - requirement) / eta_));
}

double CapabilityPosterior::expected_sigma(int i, double x) const {
  double e = 0;
  for (int c = 0; c < cells_; ++c) e += weights_[i][c] * sigma(grid_[i][c], x);
  return e;
}

void CapabilityPosterior::observe(const Vector& requirements, bool success) {
  const Vector x = binned(requirements);
  std::vector<double> others(dims_, 1.0);  // failures: Π_{j≠i} E_j[σ_j], before any update
  if (!success) {
    std::vector<double> e(dims_);
    for (int i = 0; i < dims_; ++i) e[i] = expected_sigma(i, x[i]);
    for (int i = 0; i < dims_; ++i) {
      for (int j = 0; j < dims_; ++j) {
        if (j != i) others[i] *= e[j];
      }
    }
  }
  for (int i = 0; i < dims_; ++i) {
    Vector& w = weights_[i];
    for (int c = 0; c < cells_; ++c) {
      const double s = sigma(grid_[i][c], x[i]);
      w[c] *= success ? s : 1.0 - s * others[i];
    }
    const double total = w.sum();
    if (total > 0 && std::isfinite(total)) {
      w /= total;
    } else {
      w.setConstant(1.0 / cells_);  // evidence the grid cannot hold: start this dimension again
    }
  }
}

double CapabilityPosterior::likelihood(const Vector& lambda, const Vector& requirements) const {
  double p = 1;
  for (int i = 0; i < dims_; ++i) p *= sigma(lambda[i], requirements[i]);
  return p;
}

double CapabilityPosterior::predictive(const Vector& requirements) const {
  double p = 1;
  for (int i = 0; i < dims_; ++i) p *= expected_sigma(i, requirements[i]);
  return p;
}

std::vector<Vector> CapabilityPosterior::sigma_table(const Vector& requirements) const {
  std::vector<Vector> table(dims_, Vector(cells_));
  for (int i = 0; i < dims_; ++i) {
    for (int c = 0; c < cells_; ++c) table[i][c] = sigma(grid_[i][c], requirements[i]);
  }
  return table;
}

double CapabilityPosterior::predictive_from(const std::vector<Vector>& table) const {
  double p = 1;
  for (int i = 0; i < dims_; ++i) {
    double e = 0;  // expected_sigma's sum, term for term
    for (int c = 0; c < cells_; ++c) e += weights_[i][c] * table[i][c];
    p *= e;
  }
  return p;
}

int draw_cell(const Vector& w, Rng& rng) {
  const double u = rng.uniform();
  double acc = 0;
  int c = 0;
  for (const int last = static_cast<int>(w.size()) - 1; c < last; ++c) {
    acc += w[c];
    if (u < acc) break;
  }
  return c;
}

Vector CapabilityPosterior::sample(Rng& rng) const {
  Vector lambda(dims_);
  for (int i = 0; i < dims_; ++i) lambda[i] = grid_[i][draw_cell(weights_[i], rng)];
  return lambda;
}

Vector CapabilityPosterior::mean() const {
  Vector m(dims_);
  for (int i = 0; i < dims_; ++i) m[i] = weights_[i].dot(grid_[i]);
  return m;
}

Vector CapabilityPosterior::sd() const {
  const Vector m = mean();
  Vector s(dims_);
  for (int i = 0; i < dims_; ++i) {
    const Vector d = grid_[i].array() - m[i];
    s[i] = std::sqrt(weights_[i].dot(d.cwiseProduct(d)));
  }
  return s;
}

double marginal_quantile(const Vector& g, const Vector& w, double level) {
  const Eigen::Index cells = g.size();
  double below = 0;
  for (Eigen::Index c = 0; c < cells; ++c) {
    if (below + w[c] >= level) {
      const double lo = c == 0 ? g[0] : 0.5 * (g[c - 1] + g[c]);
      const double hi = c == cells - 1 ? g[c] : 0.5 * (g[c] + g[c + 1]);
      const double f = w[c] > 0 ? (level - below) / w[c] : 0.0;
      return lo + std::clamp(f, 0.0, 1.0) * (hi - lo);
    }
    below += w[c];
  }
  return g[cells - 1];
}

Vector CapabilityPosterior::quantile(double level) const {
  Vector q(dims_);
  for (int i = 0; i < dims_; ++i) q[i] = marginal_quantile(grid_[i], weights_[i], level);
  return q;
}

void CapabilityPosterior::set_marginal(int i, const Vector& weights) {
  const double total = weights.sum();
  if (total > 0 && std::isfinite(total)) {
    weights_[i] = weights / total;
  } else {
    weights_[i].setConstant(1.0 / cells_);
  }
}

bool CapabilityPosterior::exact() const {
  for (const Vector& w : weights_) {
    if (w.maxCoeff() < 1.0 - 1e-12) return false;
  }
  return true;
}

namespace {

// Σ over the future tasks of the best of the agent's E under `q` and the best other's.
double future_value(const CapabilityPosterior& q, const std::vector<Vector>& future,
                    const std::vector<double>& others,
                    const std::function<double(const Vector&, double)>& reward,
                    const std::vector<std::vector<Vector>>* tables) {
  double v = 0;
  for (std::size_t k = 0; k < future.size(); ++k) {
    const double p = tables ? q.predictive_from((*tables)[k]) : q.predictive(future[k]);
    v += std::max(reward(future[k], p), others[k]);
  }
  return v;
}

}  // namespace

double value_of_trial(const CapabilityPosterior& p, const Vector& x,
                      const std::vector<Vector>& future, const std::vector<double>& others,
                      const std::function<double(const Vector&, double)>& reward,
                      const std::vector<std::vector<Vector>>* tables) {
  if (p.exact()) return 0.0;
  auto value = [&](const CapabilityPosterior& q) {
    return future_value(q, future, others, reward, tables);
  };
  const double success = p.predictive(x);
  CapabilityPosterior after_success = p, after_failure = p;
  after_success.observe(x, true);
  after_failure.observe(x, false);
  const double gain =
      success * value(after_success) + (1.0 - success) * value(after_failure) - value(p);
  return std::max(0.0, gain);
}

double value_of_trials(const CapabilityPosterior& p, const Vector& x, int m,
                       const std::vector<Vector>& future, const std::vector<double>& others,
                       const std::function<double(const Vector&, double)>& reward,
                       const std::vector<std::vector<Vector>>* tables) {
  if (m <= 1) return value_of_trial(p, x, future, others, reward, tables);
  if (p.exact()) return 0.0;
  auto value = [&](const CapabilityPosterior& q) {
    return future_value(q, future, others, reward, tables);
  };
  // Branch k: k successes, then m − k failures; its probability along that order, times the
  // orders (the binomial coefficient), normalised over the branches.
  CapabilityPosterior successes = p;
  double p_successes = 1, choose = 1, total = 0, norm = 0;
  for (int k = 0; k <= m; ++k) {
    CapabilityPosterior q = successes;
    double prob = p_successes * choose;
    for (int f = k; f < m; ++f) {
      prob *= 1.0 - q.predictive(x);
      q.observe(x, false);
    }
    total += prob * value(q);
    norm += prob;
    if (k < m) {
      p_successes *= successes.predictive(x);
      successes.observe(x, true);
      choose = choose * (m - k) / (k + 1.0);
    }
  }
  if (!(norm > 0)) return 0.0;
  return std::max(0.0, total / norm - value(p));
}

}  // namespace trustalloc
