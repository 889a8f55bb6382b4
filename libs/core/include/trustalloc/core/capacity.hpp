#pragma once
/// Time and human capacity (docs/capacity.md): how long a task takes, how workload U and fatigue
/// F evolve over busy and idle intervals (closed form, exact over any interval), and how they
/// change a person's chance of success. Times are in minutes; nothing here reads a clock.
///
/// Usage:
///   CapacityState s;                                        // rested and idle: U = F = 0
///   s = after_busy(s, 12.0, intensity(task), person, params);
///   s = after_idle(s, 15.0, person, params);
///   double p = capacity_success_probability(outcome, params, capabilities, task, s);

#include "trustalloc/core/outcome_model.hpp"
#include "trustalloc/core/types.hpp"

namespace trustalloc {

/// Every parameter of the capacity model, with the defaults of docs/capacity.md.
struct CapacityParams {
  double lambda_f = 1.0 / 60.0;  ///< fatigue build-up per minute of work at intensity 1
  double mu_f = 1.0 / 10.0;      ///< fatigue recovery per idle minute
  double tau_u = 10.0;           ///< minutes of the workload's exponential window
  double kappa_d = 0.5;          ///< a tired person's tasks take (1 + κ_d·F) as long
  double sigma_d = 0.2;          ///< log-normal spread of a person's durations
  double kappa_f = 0.10;         ///< fatigue lowers the effective capability by κ_F·F
  double epsilon0 = 0.02;        ///< lapse probability of a rested person at a good workload
  double epsilon_max = 0.9;      ///< lapses never exceed this
  double u_hi = 0.70;            ///< overload above this workload
  double u_lo = 0.40;            ///< underload below this workload
  double a_over = 4.0;           ///< lapses × (1 + a_over) at U = 1
  double a_under = 1.0;          ///< lapses × (1 + a_under) at U = 0
  double a_f = 4.0;              ///< lapses × (1 + a_f) at F = 1
  double intensity_base = 0.5;   ///< ι(λ̄) = base + slope · max_i λ̄_i
  double intensity_slope = 0.5;
  double rate_spread = 0.4;  ///< a person's rates are λ_F·m_λ, μ_F·m_μ, m ~ LogNormal(0, spread)
  double f0_max = 0.4;       ///< a shift starts with F₀ ~ U(0, f0_max)
};

/// What makes one person differ from the population: the multipliers of the fatigue rates and
/// the fatigue at the start of the shift.
struct PersonTraits {
  double m_lambda = 1.0;  ///< build-up rate multiplier
  double m_mu = 1.0;      ///< recovery rate multiplier
  double f0 = 0.0;        ///< fatigue at the start of the shift
};

/// Workload U (busy fraction, exponentially weighted) and fatigue F, both in [0, 1].
struct CapacityState {
  double u = 0.0;
  double f = 0.0;
};

/// The nominal duration d₀ = base + slope·max_i λ̄_i of a kind of agent (minutes).
struct DurationForm {
  double base = 0.4;
  double slope = 1.2;
  double operator()(const Vector& requirements) const {
    return base + slope * requirements.maxCoeff();
  }
};

/// ι(λ̄): harder tasks tire more.
double intensity(const CapacityParams& p, const Vector& requirements);
/// The state after `minutes` of work at intensity `iota`.
CapacityState after_busy(CapacityState s, double minutes, double iota, const PersonTraits& person,
                         const CapacityParams& p);
/// The state after `minutes` idle.
CapacityState after_idle(CapacityState s, double minutes, const PersonTraits& person,
                         const CapacityParams& p);
/// ε(U, F): the probability of a lapse, which fails even an easy task.
double lapse(const CapacityParams& p, double u, double f);
/// A person's true P(success): (1 − ε)·Π_i σ((λ_i − κ_F·F − λ̄_i)/η), with η from `outcome`.
double capacity_success_probability(const OutcomeModel& outcome, const CapacityParams& p,
                                    const Vector& capabilities, const Vector& requirements,
                                    CapacityState s);
/// A person's actual duration: d₀·(1 + κ_d·F)·exp(σ_d·z) for a standard normal draw z.
double human_duration(const CapacityParams& p, double nominal, double f, double z);
/// The mean of human_duration over z.
double expected_human_duration(const CapacityParams& p, double nominal, double f);
/// The requirement a rested person would have faced: λ̄ + κ_F·F, clipped to [0, 1].
Vector rested_equivalent(const CapacityParams& p, const Vector& requirements, double f);
/// The weight of a failure as evidence about capability: the probability that it came from
/// capability rather than a lapse, (1 − ε)(1 − p)/(1 − (1 − ε)p), for lapse probability ε and
/// capability success probability p.
double failure_weight(double epsilon, double p);

}  // namespace trustalloc
