#include "trustalloc/core/peer_learners.hpp"

#include <cmath>

namespace trustalloc {
namespace {

double sigmoid(double z) {
  return z >= 0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
}

Vector features(const Vector& requirements) {
  Vector x(requirements.size() + 1);
  x[0] = 1.0;
  x.tail(requirements.size()) = requirements;
  return x;
}

}  // namespace

LogisticLearner::LogisticLearner(int dimensions, double prior_variance)
    : prior_precision_(1.0 / prior_variance),
      x_(16, dimensions + 1),
      y_(16),
      map_(Vector::Zero(dimensions + 1)) {
  hessian_.compute(Eigen::MatrixXd::Identity(dimensions + 1, dimensions + 1) * prior_precision_);
}

void LogisticLearner::observe(const Vector& requirements, bool success) {
  if (count_ == x_.rows()) {
    x_.conservativeResize(2 * count_, Eigen::NoChange);
    y_.conservativeResize(2 * count_);
  }
  x_.row(count_) = features(requirements).transpose();
  y_[count_] = success ? 1.0 : 0.0;
  ++count_;
  fit();
}

double LogisticLearner::trust_with(const Vector& w, const Vector& requirements) const {
  return sigmoid(w.dot(features(requirements)));
}

Vector LogisticLearner::gradient(const Vector& w) const {
  const auto x = x_.topRows(count_);
  const Vector p = (x * w).unaryExpr([](double z) { return sigmoid(z); });
  return x.transpose() * (y_.head(count_) - p) - prior_precision_ * w;
}

void LogisticLearner::factor_hessian() {
  const auto x = x_.topRows(count_);
  const Vector p = (x * map_).unaryExpr([](double z) { return sigmoid(z); });
  const Vector curvature = p.array() * (1.0 - p.array());
  Eigen::MatrixXd h = x.transpose() * curvature.asDiagonal() * x;
  h.diagonal().array() += prior_precision_;
  hessian_.compute(h);
}

// Newton's method on the log posterior (concave: the prior makes it strictly so), then the
// Hessian at the final ŵ.
void LogisticLearner::fit() {
  for (int iteration = 0; iteration < 50; ++iteration) {
    factor_hessian();
    const Vector step = hessian_.solve(gradient(map_));
    map_ += step;
    if (step.lpNorm<Eigen::Infinity>() < 1e-10) break;
  }
  factor_hessian();
}

Eigen::MatrixXd LogisticLearner::covariance() const {
  return hessian_.solve(Eigen::MatrixXd::Identity(map_.size(), map_.size()));
}

Vector LogisticLearner::sample(Rng& rng) const {
  Vector z(map_.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = rng.normal();
  // H = U'U, so U⁻¹z has covariance U⁻¹U⁻ᵀ = H⁻¹.
  return map_ + hessian_.matrixU().solve(z);
}

}  // namespace trustalloc
