#include "trustalloc/core/agent_work.hpp"

#include "trustalloc/core/random.hpp"

#include <algorithm>

namespace trustalloc {

AgentWork::AgentWork(const Scenario& scenario, std::size_t agent, const PersonTraits& traits,
                     std::optional<CapacityFilter::Mode> mode, std::uint64_t filter_seed,
                     std::uint64_t reports)
    : queue_(scenario, agent, traits), time_(*scenario.time), reports_(reports) {
  if (queue_.human() && mode) filter_.emplace(time_.capacity, *mode, time_.particles, filter_seed);
}

void AgentWork::advance(double t, const TrusteeModel& belief, const EventFn& on_event) {
  for (const ExecutionEvent& e : queue_.advance(t)) {
    if (filter_ && e.kind == ExecutionEvent::Kind::Started) {
      filter_->idle(e.idle);
      f_hat_at_start_ = filter_->mean_f();
    } else if (filter_ && e.kind == ExecutionEvent::Kind::Finished) {
      observe_finished(*filter_, time_.capacity, e.run, e.at, belief);
      if (time_.report_period > 0 && e.at - last_report_ >= time_.report_period) {
        // The person's own reading of their fatigue: the truth plus their noise.
        Rng noise(Rng::derive(reports_, report_count_++));
        filter_->observe_report(std::clamp(e.after.f + time_.report_sd * noise.normal(), 0.0, 1.0),
                                time_.report_sd);
        last_report_ = e.at;
      }
    }
    on_event(e);
  }
}

namespace {

// What a person says of their capacity: workload u, their filter's F̂ and spread, in [0, 1].
CapacityReport report_of(double u, const CapacityFilter& filter) {
  return {std::clamp(u, 0.0, 1.0), std::clamp(filter.mean_f(), 0.0, 1.0),
          std::clamp(filter.sd_f(), 0.0, 1.0)};
}

}  // namespace

std::optional<CapacityReport> AgentWork::report_after(const ExecutionEvent& e) const {
  if (!filter_) return std::nullopt;
  return report_of(e.after.u, *filter_);
}

std::optional<CapacityReport> AgentWork::report() const {
  if (!filter_) return std::nullopt;
  return report_of(queue_.state().u, *filter_);
}

ObservedWork::ObservedWork(const Scenario& scenario, std::size_t agent, std::uint64_t filter_seed)
    : scenario_(scenario),
      time_(*scenario.time),
      agent_(agent),
      filter_(time_.capacity, CapacityFilter::Mode::Person, time_.particles, filter_seed) {}

void ObservedWork::received(std::uint64_t task, const Vector& requirements, double minute) {
  pending_.push_back({task, requirements, minute});
}

std::optional<CapacityReport> ObservedWork::answered(std::uint64_t task, bool success,
                                                     double minute, const TrusteeModel& belief,
                                                     std::optional<double> minutes) {
  const auto it = std::find_if(pending_.begin(), pending_.end(),
                               [&](const Pending& p) { return p.task == task; });
  if (it == pending_.end()) return std::nullopt;
  const CapacityParams& c = time_.capacity;
  const PersonTraits population;  // U does not depend on the rates; F is the filter's
  TaskRun run;
  run.job.task = task;
  run.job.requirements = it->requirements;
  run.job.arrival = it->received;
  run.started = std::max(it->received, free_since_);
  run.finish = minutes ? run.started + *minutes : std::max(minute, run.started);
  run.nominal = nominal_duration(scenario_, agent_, it->requirements);
  run.iota = intensity(c, it->requirements);
  run.success = success;
  pending_.erase(it);
  filter_.idle(run.started - free_since_);
  state_ = after_idle(state_, run.started - free_since_, population, c);
  run.at_start = {state_.u, filter_.mean_f()};
  observe_finished(filter_, c, run, run.finish, belief);
  state_ = after_busy(state_, run.finish - run.started, run.iota, population, c);
  free_since_ = run.finish;
  return report();
}

void ObservedWork::refused(std::uint64_t task) {
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [&](const Pending& p) { return p.task == task; }),
                 pending_.end());
}

void ObservedWork::self_report(int level, double minute) {
  filter_.observe_report(std::clamp((level - 1) / 8.0, 0.0, 1.0), time_.report_sd);
  last_report_ = minute;
}

bool ObservedWork::report_due(double minute) const {
  return time_.report_period > 0 && minute - last_report_ >= time_.report_period;
}

CapacityReport ObservedWork::report() const {
  return report_of(state_.u, filter_);
}

}  // namespace trustalloc
