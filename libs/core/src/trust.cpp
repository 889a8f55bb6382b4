#include "trustalloc/core/trust.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {
namespace {

// log(1 + e^x) without overflow.
double softplus(double x) {
  return std::max(x, 0.0) + std::log1p(std::exp(-std::abs(x)));
}

// P(success | λ) for one dimension: [1 / (1 + exp(β(λ̄ − λ)))]^ζ.
double success_given(double capability, double requirement, double beta, double zeta) {
  const double p = 1.0 / (1.0 + std::exp(beta * (requirement - capability)));
  return zeta == 1.0 ? p : std::pow(p, zeta);
}

}  // namespace

double psi_logistic(double requirement, double lower, double upper, double beta) {
  const double width = upper - lower;
  if (width <= 1e-12) return success_given(lower, requirement, beta, 1.0);
  const double psi =
      1.0 - (softplus(beta * (requirement - lower)) - softplus(beta * (requirement - upper))) /
                (beta * width);
  return std::clamp(psi, 0.0, 1.0);
}

double psi_integrated(double requirement, double lower, double upper, double beta, double zeta,
                      int parts) {
  const double width = upper - lower;
  if (width <= 1e-12) return success_given(lower, requirement, beta, zeta);
  // Three-point Gauss–Legendre on each part: exact for polynomials up to degree 5.
  static const double kNode = std::sqrt(3.0 / 5.0);
  static const double kNodes[3] = {-kNode, 0.0, kNode};
  static const double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  parts = std::max(parts, 1);
  const double h = width / parts;
  double sum = 0.0;
  for (int k = 0; k < parts; ++k) {
    const double mid = lower + (k + 0.5) * h;
    for (int j = 0; j < 3; ++j) {
      sum += kWeights[j] * success_given(mid + 0.5 * h * kNodes[j], requirement, beta, zeta);
    }
  }
  // Σ w = 2 per part; the mean over the interval is sum / (2 · parts).
  return std::clamp(sum / (2.0 * parts), 0.0, 1.0);
}

double trust_step(const Bounds& belief, const Vector& requirements) {
  double t = 1.0;
  for (Eigen::Index i = 0; i < requirements.size() && t > 0.0; ++i) {
    t *= psi_step(requirements[i], belief.lower[i], belief.upper[i]);
  }
  return t;
}

double trust_logistic(const Bounds& belief, const Vector& requirements, double beta) {
  double t = 1.0;
  for (Eigen::Index i = 0; i < requirements.size(); ++i) {
    t *= psi_logistic(requirements[i], belief.lower[i], belief.upper[i], beta);
  }
  return t;
}

double trust_natural(const Bounds& belief, const Vector& requirements,
                     const NaturalTrustParams& params) {
  double t = 1.0;
  for (Eigen::Index i = 0; i < requirements.size(); ++i) {
    // ζ = 1 has a closed form: no need to integrate.
    t *= params.zeta[i] == 1.0
             ? psi_logistic(requirements[i], belief.lower[i], belief.upper[i], params.beta[i])
             : psi_integrated(requirements[i], belief.lower[i], belief.upper[i], params.beta[i],
                              params.zeta[i], params.parts);
  }
  return t;
}

}  // namespace trustalloc
