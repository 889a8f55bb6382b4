#include "trustalloc/core/execution_queue.hpp"

#include "trustalloc/core/trustee_model.hpp"
#include "trustalloc/core/work_forecast.hpp"

#include <algorithm>
#include <stdexcept>

namespace trustalloc {

void observe_finished(CapacityFilter& filter, const CapacityParams& c, const TaskRun& run,
                      double finish, const TrusteeModel& belief) {
  const double d = finish - run.started;
  filter.busy(d, run.iota);
  filter.observe_duration(d, run.nominal);
  filter.observe_outcome(run.success, [&](double f) {
    return (1.0 - lapse(c, run.at_start.u, f)) *
           belief.trust(rested_equivalent(c, run.job.requirements, f));
  });
}

ExecutionQueue::ExecutionQueue(const Scenario& scenario, std::size_t agent,
                               const PersonTraits& traits)
    : scenario_(scenario),
      time_(scenario.time ? *scenario.time
                          : throw std::invalid_argument("ExecutionQueue: a scenario with time")),
      agent_(agent),
      human_(scenario.agents.at(agent).kind == AgentKind::Human),
      traits_(traits) {
  if (human_) state_.f = traits.f0;
}

void ExecutionQueue::push(QueuedTask task) {
  queue_.push_back(std::move(task));
}

bool ExecutionQueue::remove(std::uint64_t task) {
  const auto it = std::find_if(queue_.begin(), queue_.end(),
                               [&](const QueuedTask& q) { return q.task == task; });
  if (it == queue_.end()) return false;
  queue_.erase(it);
  return true;
}

double ExecutionQueue::nominal(const Vector& requirements) const {
  return nominal_duration(scenario_, agent_, requirements);
}

double ExecutionQueue::success_probability(const Vector& requirements, CapacityState s) const {
  const AgentSpec& spec = scenario_.agents[agent_];
  if (!human_) return scenario_.outcome.success_probability(spec.capabilities, requirements);
  return capacity_success_probability(scenario_.outcome, time_.capacity, spec.capabilities,
                                      requirements, s);
}

TaskRun ExecutionQueue::start(const QueuedTask& job, double s) {
  if (human_) state_ = after_idle(state_, s - free_since_, traits_, time_.capacity);
  TaskRun run;
  run.job = job;
  run.started = s;
  run.at_start = state_;
  run.nominal = nominal(job.requirements);
  run.iota = intensity(time_.capacity, job.requirements);
  const double d = human_ ? human_duration(time_.capacity, run.nominal, state_.f, job.duration_draw)
                          : run.nominal;
  run.finish = s + d;
  run.success = job.outcome_draw <= success_probability(job.requirements, state_);
  return run;
}

std::vector<ExecutionEvent> ExecutionQueue::advance(double t) {
  std::vector<ExecutionEvent> events;
  for (;;) {
    if (running_) {
      if (running_->finish > t) break;
      ExecutionEvent e;
      e.kind = ExecutionEvent::Kind::Finished;
      e.at = running_->finish;
      e.run = std::move(*running_);
      running_.reset();
      free_since_ = e.at;
      if (human_) {
        state_ =
            after_busy(e.run.at_start, e.at - e.run.started, e.run.iota, traits_, time_.capacity);
      }
      e.after = state_;
      events.push_back(std::move(e));
      continue;
    }
    if (queue_.empty()) break;
    const double s = std::max(free_since_, queue_.front().arrival);
    if (s > t) break;
    ExecutionEvent e;
    e.at = s;
    if (s - queue_.front().arrival > time_.max_wait) {  // missed: takes no time
      e.kind = ExecutionEvent::Kind::Missed;
      e.run.job = std::move(queue_.front());
      queue_.pop_front();
      events.push_back(std::move(e));
      continue;
    }
    e.kind = ExecutionEvent::Kind::Started;
    e.idle = s - free_since_;
    running_ = start(queue_.front(), s);
    queue_.pop_front();
    e.run = *running_;
    events.push_back(std::move(e));
  }
  return events;
}

}  // namespace trustalloc
