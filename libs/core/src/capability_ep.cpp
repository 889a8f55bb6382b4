#include "trustalloc/core/capability_ep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trustalloc {
namespace {

constexpr double kTiny = 1e-300;

// E over the distribution ∝ exp(log_w) of `values`.
double expectation(const Vector& log_w, const Vector& values) {
  const double top = log_w.maxCoeff();
  double num = 0, den = 0;
  for (Eigen::Index c = 0; c < log_w.size(); ++c) {
    const double w = std::exp(log_w[c] - top);
    num += w * values[c];
    den += w;
  }
  return den > 0 ? num / den : 0.0;
}

}  // namespace

CapabilityEp::CapabilityEp(const CapabilityPosterior& prior, int window)
    : dims_(prior.dimensions()), window_(static_cast<std::size_t>(std::max(0, window))) {
  for (int i = 0; i < dims_; ++i) {
    const Vector& w = prior.marginal(i);
    Vector l(w.size());
    for (Eigen::Index c = 0; c < w.size(); ++c) l[c] = std::log(std::max(w[c], kTiny));
    log_base_.push_back(l);
  }
  log_post_ = log_base_;
}

void CapabilityEp::refine(Failure& f) {
  // The cavity: the posterior without this failure's factors.
  std::vector<double> e(dims_);
  std::vector<Vector> cavity(dims_);
  for (int j = 0; j < dims_; ++j) {
    cavity[j] = log_post_[j] - f.log_site[j];
    e[j] = expectation(cavity[j], f.sigma[j]);
  }
  for (int i = 0; i < dims_; ++i) {
    double c = 1;
    for (int j = 0; j < dims_; ++j) {
      if (j != i) c *= e[j];
    }
    Vector& site = f.log_site[i];
    for (Eigen::Index k = 0; k < site.size(); ++k)
      site[k] = std::log(std::max((1.0 - c) + c * f.rest[i][k], kTiny));
    log_post_[i] = cavity[i] + site;
  }
}

void CapabilityEp::observe(const Vector& requirements, bool success, CapabilityPosterior& posterior,
                           int sweeps) {
  const Vector x = posterior.binned(requirements);
  if (success) {
    for (int i = 0; i < dims_; ++i) {
      const Vector& g = posterior.grid(i);
      for (Eigen::Index c = 0; c < g.size(); ++c) {
        const double l = std::log(std::max(posterior.sigma(g[c], x[i]), kTiny));
        log_base_[i][c] += l;
        log_post_[i][c] += l;
      }
    }
  } else {
    Failure f;
    for (int i = 0; i < dims_; ++i) {
      const Vector& g = posterior.grid(i);
      Vector s(g.size()), r(g.size());
      for (Eigen::Index c = 0; c < g.size(); ++c) {
        s[c] = posterior.sigma(g[c], x[i]);
        r[c] = posterior.sigma(2 * x[i] - g[c], x[i]);  // σ(−z) = 1 − σ(z)
      }
      f.sigma.push_back(s);
      f.rest.push_back(r);
      f.log_site.push_back(Vector::Zero(g.size()));
    }
    failures_.push_back(std::move(f));
    refine(failures_.back());
    if (window_ > 0 && failures_.size() > window_) {
      // The oldest failure leaves the window: its factors stay as they are, in the base.
      for (int i = 0; i < dims_; ++i) log_base_[i] += failures_.front().log_site[i];
      failures_.pop_front();
    }
  }
  for (int s = 0; s < sweeps; ++s) {
    for (Failure& f : failures_) refine(f);
  }
  // Against drift of the running sums: the posterior again from its factors.
  log_post_ = log_base_;
  for (const Failure& f : failures_) {
    for (int i = 0; i < dims_; ++i) log_post_[i] += f.log_site[i];
  }
  for (int i = 0; i < dims_; ++i) {
    const double top = log_post_[i].maxCoeff();
    Vector w = (log_post_[i].array() - top).exp();
    posterior.set_marginal(i, w);
  }
}

}  // namespace trustalloc
