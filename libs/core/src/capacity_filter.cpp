#include "trustalloc/core/capacity_filter.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {
namespace {

// After resampling, copies of one particle are moved apart this much (log scale for the rates,
// absolute for F) so that the cloud does not collapse onto a few values.
constexpr double kRateJitter = 0.03;
constexpr double kFatigueJitter = 0.01;

}  // namespace

CapacityFilter::CapacityFilter(const CapacityParams& params, Mode mode, int particles,
                               std::uint64_t seed)
    : params_(params), mode_(mode), rng_(seed) {
  const int n = std::max(1, particles);
  particles_.resize(static_cast<std::size_t>(n));
  for (auto& p : particles_) {
    p.f = rng_.uniform() * params_.f0_max;
    if (mode_ == Mode::Person) {
      p.traits.m_lambda = std::exp(params_.rate_spread * rng_.normal());
      p.traits.m_mu = std::exp(params_.rate_spread * rng_.normal());
    }
    p.weight = 1.0 / n;
  }
}

void CapacityFilter::idle(double minutes) {
  for (auto& p : particles_) p.f = after_idle({0.0, p.f}, minutes, p.traits, params_).f;
}

void CapacityFilter::busy(double minutes, double iota) {
  for (auto& p : particles_) p.f = after_busy({0.0, p.f}, minutes, iota, p.traits, params_).f;
}

void CapacityFilter::observe_duration(double actual, double nominal) {
  if (actual <= 0 || nominal <= 0) return;
  const double r = std::log(actual / nominal);
  const double s2 = params_.sigma_d * params_.sigma_d;
  for (auto& p : particles_) {
    const double e = r - std::log(1.0 + params_.kappa_d * p.f);
    p.weight *= std::exp(-0.5 * e * e / s2);
  }
  normalise_and_resample();
}

void CapacityFilter::observe_outcome(bool success, const std::function<double(double)>& p_success) {
  for (auto& p : particles_) {
    const double q = std::clamp(p_success(p.f), 1e-6, 1.0 - 1e-6);
    p.weight *= success ? q : 1.0 - q;
  }
  normalise_and_resample();
}

void CapacityFilter::observe_report(double value, double sd) {
  const double s2 = std::max(sd * sd, 1e-6);
  for (auto& p : particles_) {
    const double e = value - p.f;
    p.weight *= std::exp(-0.5 * e * e / s2);
  }
  normalise_and_resample();
}

double CapacityFilter::mean_f() const {
  double m = 0;
  for (const auto& p : particles_) m += p.weight * p.f;
  return m;
}

double CapacityFilter::sd_f() const {
  const double m = mean_f();
  double v = 0;
  for (const auto& p : particles_) v += p.weight * (p.f - m) * (p.f - m);
  return std::sqrt(v);
}

void CapacityFilter::normalise_and_resample() {
  double total = 0, squares = 0;
  for (const auto& p : particles_) total += p.weight;
  const double n = static_cast<double>(particles_.size());
  if (!(total > 0) || !std::isfinite(total)) {  // every hypothesis ruled out: start over evenly
    for (auto& p : particles_) p.weight = 1.0 / n;
    return;
  }
  for (auto& p : particles_) {
    p.weight /= total;
    squares += p.weight * p.weight;
  }
  if (1.0 / squares >= 0.5 * n) return;  // effective sample size still large enough
  // Systematic resampling, then a small jitter.
  std::vector<Particle> next;
  next.reserve(particles_.size());
  const double step = 1.0 / n;
  double u = rng_.uniform() * step, cumulative = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    while (u > cumulative && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
    Particle p = particles_[i];
    p.weight = step;
    p.f = std::clamp(p.f + kFatigueJitter * rng_.normal(), 0.0, 1.0);
    if (mode_ == Mode::Person) {
      p.traits.m_lambda *= std::exp(kRateJitter * rng_.normal());
      p.traits.m_mu *= std::exp(kRateJitter * rng_.normal());
    }
    next.push_back(p);
    u += step;
  }
  particles_ = std::move(next);
}

}  // namespace trustalloc
