#pragma once
/// The online estimate of one person's fatigue (docs/capacity.md, "Estimating capacity"): a
/// particle filter over F and the person's rate multipliers m_λ, m_μ (or over F alone with the
/// population's rates), predicted with the closed form over the known busy and idle intervals and
/// updated on each finished task's duration and outcome and on self-reports. Workload U needs no
/// estimate: it follows from the known start and finish times. Seeded, so deterministic.
///
/// Usage:
///   CapacityFilter filter(params, CapacityFilter::Mode::Person, 300, seed);
///   filter.idle(3.0);                      // minutes since the last event
///   filter.busy(d, intensity(task));       // a task took d minutes
///   filter.observe_duration(d, nominal);
///   filter.observe_outcome(success, [&](double f) { return p_success_at(f); });
///   double f_hat = filter.mean_f();

#include "trustalloc/core/capacity.hpp"
#include "trustalloc/core/random.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace trustalloc {

class CapacityFilter {
 public:
  enum class Mode {
    Population,  ///< F only; everyone has the population's rates (m_λ = m_μ = 1)
    Person,      ///< F, m_λ and m_μ: learns this person's rates
  };
  /// One hypothesis about the person.
  struct Particle {
    double f = 0.0;
    PersonTraits traits;  ///< f0 unused; m_lambda, m_mu
    double weight = 1.0;
  };

  /// Particles drawn from the prior: F₀ ~ U(0, f0_max), m ~ LogNormal(0, rate_spread).
  CapacityFilter(const CapacityParams& params, Mode mode, int particles, std::uint64_t seed);

  /// Prediction over `minutes` idle / busy at intensity `iota`.
  void idle(double minutes);
  void busy(double minutes, double iota);
  /// A finished task took `actual` minutes against a nominal d₀: log(actual/d₀) ~
  /// N(log(1 + κ_d·F), σ_d²).
  void observe_duration(double actual, double nominal);
  /// A finished task's outcome; `p_success(f)` is its success probability for fatigue f under
  /// the current belief about the person's capability (never the truth).
  void observe_outcome(bool success, const std::function<double(double)>& p_success);
  /// A self-report in [0, 1] (a 1–9 scale mapped linearly), read as F plus noise of sd `sd`.
  void observe_report(double value, double sd);

  double mean_f() const;  ///< F̂
  double sd_f() const;    ///< its spread
  /// The particles with weights summing to 1.
  const std::vector<Particle>& particles() const { return particles_; }

 private:
  void normalise_and_resample();

  CapacityParams params_;
  Mode mode_;
  Rng rng_;
  std::vector<Particle> particles_;
};

}  // namespace trustalloc
