#include "trustalloc/core/capacity.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {
namespace {

double clip01(double x) {
  return std::clamp(x, 0.0, 1.0);
}

double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace

double intensity(const CapacityParams& p, const Vector& requirements) {
  return p.intensity_base + p.intensity_slope * requirements.maxCoeff();
}

CapacityState after_busy(CapacityState s, double minutes, double iota, const PersonTraits& person,
                         const CapacityParams& p) {
  if (minutes <= 0) return s;
  s.f = 1.0 - (1.0 - s.f) * std::exp(-p.lambda_f * person.m_lambda * iota * minutes);
  s.u = 1.0 + (s.u - 1.0) * std::exp(-minutes / p.tau_u);
  return s;
}

CapacityState after_idle(CapacityState s, double minutes, const PersonTraits& person,
                         const CapacityParams& p) {
  if (minutes <= 0) return s;
  s.f *= std::exp(-p.mu_f * person.m_mu * minutes);
  s.u *= std::exp(-minutes / p.tau_u);
  return s;
}

double lapse(const CapacityParams& p, double u, double f) {
  const double over = clip01((u - p.u_hi) / (1.0 - p.u_hi));
  const double under = clip01((p.u_lo - u) / p.u_lo);
  const double m_u = 1.0 + p.a_over * over + p.a_under * under;
  const double m_f = 1.0 + p.a_f * f;
  return std::min(p.epsilon_max, p.epsilon0 * m_u * m_f);
}

double capacity_success_probability(const OutcomeModel& outcome, const CapacityParams& p,
                                    const Vector& capabilities, const Vector& requirements,
                                    CapacityState s) {
  double q = 1.0 - lapse(p, s.u, s.f);
  for (Eigen::Index i = 0; i < requirements.size(); ++i) {
    q *= logistic((capabilities[i] - p.kappa_f * s.f - requirements[i]) / outcome.eta);
  }
  return q;
}

double human_duration(const CapacityParams& p, double nominal, double f, double z) {
  return nominal * (1.0 + p.kappa_d * f) * std::exp(p.sigma_d * z);
}

double expected_human_duration(const CapacityParams& p, double nominal, double f) {
  return nominal * (1.0 + p.kappa_d * f) * std::exp(0.5 * p.sigma_d * p.sigma_d);
}

Vector rested_equivalent(const CapacityParams& p, const Vector& requirements, double f) {
  return (requirements.array() + p.kappa_f * f).min(1.0).max(0.0).matrix();
}

double failure_weight(double epsilon, double p) {
  const double capable = (1.0 - epsilon) * p;
  const double denominator = 1.0 - capable;
  if (denominator <= 0) return 1.0;
  return std::clamp((1.0 - epsilon) * (1.0 - p) / denominator, 0.0, 1.0);
}

}  // namespace trustalloc
