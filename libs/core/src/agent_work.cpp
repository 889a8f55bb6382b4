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

std::optional<CapacityReport> AgentWork::report_after(const ExecutionEvent& e) const {
  if (!filter_) return std::nullopt;
  return CapacityReport{std::clamp(e.after.u, 0.0, 1.0), std::clamp(filter_->mean_f(), 0.0, 1.0),
                        std::clamp(filter_->sd_f(), 0.0, 1.0)};
}

std::optional<CapacityReport> AgentWork::report() const {
  if (!filter_) return std::nullopt;
  return CapacityReport{std::clamp(queue_.state().u, 0.0, 1.0),
                        std::clamp(filter_->mean_f(), 0.0, 1.0),
                        std::clamp(filter_->sd_f(), 0.0, 1.0)};
}

}  // namespace trustalloc
