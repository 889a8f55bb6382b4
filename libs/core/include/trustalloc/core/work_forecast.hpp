#pragma once
/// The allocator's side of time and capacity (docs/capacity.md, "The coordinator's rule"): what
/// it knows of an agent's work — the tasks it gave the agent and has not seen finish, in the
/// agent's FIFO order, the agent's last finish, and what a person's trust-agent said of their
/// capacity then (U, F̂ and its spread) — and where that work is expected to leave a new task:
/// its predicted start, and the person's workload and fatigue then, as three points of F (the
/// reported F̂ ± √3·sd, weights 1/6, 2/3, 1/6) rolled forward at the population's rates with
/// expected durations. Shared by the coordinator and `simulate`'s `capacity-reported` method, so
/// that the two decide alike.
///
/// Usage:
///   WorkView view(scenario, agent);
///   view.assigned(id, requirements, arrival);         // the coordinator gave it the task
///   view.finished(id, minute, report);                // its outcome came back
///   Forecast f = view.forecast(now_minute);
///   double tau = effective_trust(f, params, task, [&](const Vector& x) { return trust(x); });

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/capacity.hpp"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

namespace trustalloc {

/// Where an agent's work is expected to leave a task arriving at minute t.
struct Forecast {
  /// One hypothesis about a person's fatigue, rolled forward to the task's start.
  struct Point {
    double weight = 1.0;
    double start = 0.0;  ///< the predicted start (minutes)
    double u = 0.0;      ///< workload then
    double f = 0.0;      ///< fatigue then
  };
  bool human = false;
  double arrival = 0.0;         ///< t
  double max_wait = 0.0;        ///< past this wait the task is missed
  std::array<Point, 3> points;  ///< a robot uses the first only
  int count = 1;

  /// Weighted means at the start.
  CapacityState mean() const;
};

/// The nominal duration d₀ of `requirements` for agent `agent` of `scenario` (which has time).
double nominal_duration(const Scenario& scenario, std::size_t agent, const Vector& requirements);

/// The expected duration of `requirements` for a forecast agent at fatigue f.
double expected_duration(const Scenario& scenario, std::size_t agent, const Vector& requirements,
                         double f);

/// τ_eff: the probability of success a judge whose belief about the agent is `trust` makes of
/// the forecast — over the points that start within max_wait, (1 − ε(U, F))·τ(λ̄ + κ_F·F) for a
/// person, τ(λ̄) for a robot; 0 for the points that would be missed.
double effective_trust(const Forecast& forecast, const CapacityParams& params,
                       const Vector& requirements,
                       const std::function<double(const Vector&)>& trust);

/// The capacity-aware choice (docs/capacity.md): the caps (a person above time.u_cap or
/// time.f_cap at the predicted start is offered the task only when nobody else earns), the usual
/// rule, then a tie between people goes to the one whose workload the task brings nearest
/// time.u_target. `at_start`: each candidate's predicted U and F; `nominal`: each one's d₀ of the
/// task.
Decision allocate_with_capacity(const std::vector<Candidate>& candidates,
                                const std::vector<CapacityState>& at_start,
                                const std::vector<double>& nominal, const TimeSpec& time,
                                double tolerance);

/// The allocator's view of one agent's work.
class WorkView {
 public:
  /// Agent `agent` of `scenario` (which has time; referenced, must outlive this). Until a person
  /// reports, their fatigue is the prior's: F₀ ~ U(0, f0_max).
  WorkView(const Scenario& scenario, std::size_t agent);

  /// The agent was given a task that arrived at `arrival` (it queues behind the ones it holds).
  void assigned(std::uint64_t task, const Vector& requirements, double arrival);
  /// A task it held is no longer its own (reallocated, refused) or was missed.
  void removed(std::uint64_t task);
  /// It finished `task` at `minute`, and said `report` of its capacity then (people).
  void finished(std::uint64_t task, double minute, const std::optional<CapacityReport>& report);

  /// Where its work leaves a task arriving at minute t.
  Forecast forecast(double t) const;
  std::size_t held() const { return held_.size(); }

 private:
  struct Held {
    std::uint64_t task = 0;
    Vector requirements;
    double arrival = 0;
  };
  void roll(Forecast::Point& p, double t) const;

  const Scenario& scenario_;
  const TimeSpec& time_;
  std::size_t agent_;
  bool human_;
  std::deque<Held> held_;
  double free_since_ = 0;  // the last finish heard of
  CapacityReport state_;   // then
};

}  // namespace trustalloc
