#include "trustalloc/core/work_forecast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace trustalloc {

CapacityState Forecast::mean() const {
  CapacityState m{0.0, 0.0};
  for (int k = 0; k < count; ++k) {
    m.u += points[k].weight * points[k].u;
    m.f += points[k].weight * points[k].f;
  }
  return m;
}

double nominal_duration(const Scenario& scenario, std::size_t agent, const Vector& requirements) {
  const AgentSpec& spec = scenario.agents.at(agent);
  if (spec.duration) return (*spec.duration)(requirements);
  return spec.kind == AgentKind::Human ? scenario.time->human(requirements)
                                       : scenario.time->robot(requirements);
}

double expected_duration(const Scenario& scenario, std::size_t agent, const Vector& requirements,
                         double f) {
  const double d0 = nominal_duration(scenario, agent, requirements);
  return scenario.agents[agent].kind == AgentKind::Human
             ? expected_human_duration(scenario.time->capacity, d0, f)
             : d0;
}

double effective_trust(const Forecast& forecast, const CapacityParams& params,
                       const Vector& requirements,
                       const std::function<double(const Vector&)>& trust) {
  double tau = 0;
  for (int k = 0; k < forecast.count; ++k) {
    const Forecast::Point& p = forecast.points[k];
    if (p.start - forecast.arrival > forecast.max_wait) continue;  // missed: fails
    tau += forecast.human ? p.weight * (1.0 - lapse(params, p.u, p.f)) *
                                trust(rested_equivalent(params, requirements, p.f))
                          : p.weight * trust(requirements);
  }
  return tau;
}

Decision allocate_with_capacity(const std::vector<Candidate>& candidates,
                                const std::vector<CapacityState>& at_start,
                                const std::vector<double>& nominal, const TimeSpec& time,
                                double tolerance) {
  const std::size_t n = candidates.size();
  auto human = [&](std::size_t a) { return candidates[a].kind == AgentKind::Human; };
  auto capped = [&](std::size_t a) {
    return human(a) && (at_start[a].u > time.u_cap || at_start[a].f > time.f_cap);
  };
  bool others_earn = false;
  for (std::size_t a = 0; a < n; ++a)
    others_earn |= !capped(a) && candidates[a].expected_reward >= 0;
  std::vector<Candidate> offered = candidates;
  for (std::size_t a = 0; a < n; ++a) {
    if (others_earn && capped(a))
      offered[a].expected_reward = -std::numeric_limits<double>::infinity();
  }
  Decision best = allocate(offered, tolerance);
  if (!human(best.agent)) return best;
  // Ties between people go to the one whose workload the task brings nearest the target: the
  // largest drop in |U − target| from its start to its end. (Closest at the start alone would
  // feed whoever is busiest once they pass the target: 0.95 is nearer 0.55 than an idle 0.)
  std::optional<std::size_t> person;
  double best_gain = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < n; ++a) {
    if (!human(a) || offered[a].expected_reward < best.expected_reward - tolerance) continue;
    const CapacityState s = at_start[a];
    const double d = expected_human_duration(time.capacity, nominal[a], s.f);
    const double u_end = after_busy(s, d, 1.0, PersonTraits{}, time.capacity).u;
    const double gain = std::abs(s.u - time.u_target) - std::abs(u_end - time.u_target);
    if (gain > best_gain) {
      best_gain = gain;
      person = a;
    }
  }
  if (person) best = {*person, offered[*person].expected_reward};
  return best;
}

WorkView::WorkView(const Scenario& scenario, std::size_t agent)
    : scenario_(scenario),
      time_(scenario.time ? *scenario.time
                          : throw std::invalid_argument("WorkView: a scenario with time")),
      agent_(agent),
      human_(scenario.agents.at(agent).kind == AgentKind::Human) {
  if (human_) {  // the filter's prior: F₀ ~ U(0, f0_max)
    state_.f = 0.5 * time_.capacity.f0_max;
    state_.f_sd = time_.capacity.f0_max / std::sqrt(12.0);
  }
}

void WorkView::assigned(std::uint64_t task, const Vector& requirements, double arrival) {
  held_.push_back({task, requirements, arrival});
}

void WorkView::removed(std::uint64_t task) {
  held_.erase(
      std::remove_if(held_.begin(), held_.end(), [&](const Held& h) { return h.task == task; }),
      held_.end());
}

void WorkView::finished(std::uint64_t task, double minute,
                        const std::optional<CapacityReport>& report) {
  removed(task);
  free_since_ = std::max(free_since_, minute);
  if (report && human_) state_ = *report;
}

// Rolls one hypothesis (its F at the last finish) over the tasks held, with expected durations
// at the population's rates, to when a task arriving at t could start.
void WorkView::roll(Forecast::Point& p, double t) const {
  const CapacityParams& c = time_.capacity;
  const PersonTraits population;
  CapacityState s{state_.u, p.f};
  double clock = free_since_;
  bool first = true;
  for (const Held& h : held_) {
    const double start = std::max(clock, h.arrival);
    if (start - h.arrival > time_.max_wait) continue;  // it will be missed: takes no time
    if (human_) s = after_idle(s, start - clock, population, c);
    double d = expected_duration(scenario_, agent_, h.requirements, s.f);
    if (first && start <= t) d = std::max(d, t - start);  // running, not finished by t
    first = false;
    if (human_) s = after_busy(s, d, intensity(c, h.requirements), population, c);
    clock = start + d;
  }
  p.start = std::max(clock, t);
  if (human_) s = after_idle(s, p.start - clock, population, c);
  p.u = human_ ? s.u : 0.0;
  p.f = human_ ? s.f : 0.0;
}

Forecast WorkView::forecast(double t) const {
  Forecast f;
  f.human = human_;
  f.arrival = t;
  f.max_wait = time_.max_wait;
  if (!human_) {
    roll(f.points[0], t);
    return f;
  }
  // Three points of F ~ N(F̂, sd²) (Gauss–Hermite), clipped to [0, 1].
  const double spread = std::sqrt(3.0) * state_.f_sd;
  const std::array<double, 3> at{state_.f - spread, state_.f, state_.f + spread};
  const std::array<double, 3> weight{1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
  f.count = 3;
  for (int k = 0; k < 3; ++k) {
    f.points[k].weight = weight[k];
    f.points[k].f = std::clamp(at[k], 0.0, 1.0);
    roll(f.points[k], t);
  }
  return f;
}

}  // namespace trustalloc
