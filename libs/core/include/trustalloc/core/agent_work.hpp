#pragma once
/// One agent's work over a shift and what a person knows of their own capacity: the truth of
/// its FIFO queue (ExecutionQueue) and, for a person whose method estimates capacity, their
/// capacity filter, kept in step with the schedule — the idle gap before each start; at each
/// finish the busy time, the duration against its nominal and the outcome (under a belief about
/// their capability), then a self-report when one is due (time.report_period). What `simulate`
/// runs for each agent of a shift, what the in-memory team runs, and what a trust-agent process
/// runs for the agent it simulates: one piece, so that the three stay alike.
///
/// Usage:
///   AgentWork w(scenario, agent, traits, CapacityFilter::Mode::Person, filter_seed, reports);
///   w.push({task_id, requirements, arrival, z, u});
///   w.advance(now, belief, [&](const ExecutionEvent& e) { ... w.report_after(e) ... });

#include "trustalloc/core/capacity_filter.hpp"
#include "trustalloc/core/execution_queue.hpp"
#include "trustalloc/core/work_forecast.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>

namespace trustalloc {

class AgentWork {
 public:
  using EventFn = std::function<void(const ExecutionEvent&)>;

  /// Agent `agent` of `scenario` (which has time); a person has a capacity filter in `mode`
  /// seeded with `filter_seed` unless `mode` is unset; `reports` seeds their self-reports.
  AgentWork(const Scenario& scenario, std::size_t agent, const PersonTraits& traits,
            std::optional<CapacityFilter::Mode> mode, std::uint64_t filter_seed,
            std::uint64_t reports);

  void push(QueuedTask task) { queue_.push(std::move(task)); }
  /// ExecutionQueue::remove.
  bool remove(std::uint64_t task) { return queue_.remove(task); }
  /// Everything up to minute `t`, in order: for each event the filter's update first (`belief`:
  /// what is believed of the person's capability, for the outcome's likelihood), then `on_event`.
  void advance(double t, const TrusteeModel& belief, const EventFn& on_event);

  const ExecutionQueue& queue() const { return queue_; }
  bool human() const { return queue_.human(); }
  /// The person's capacity filter (none for a robot or a capacity-blind method).
  const CapacityFilter* filter() const { return filter_ ? &*filter_ : nullptr; }
  /// F̂ when the running (or last) task started.
  double f_hat_at_start() const { return f_hat_at_start_; }
  /// What the person says of their capacity after the finish `e` (in on_event): U then, the
  /// filter's F̂ and spread. None without a filter.
  std::optional<CapacityReport> report_after(const ExecutionEvent& e) const;
  /// The same now: U at the last event.
  std::optional<CapacityReport> report() const;

 private:
  ExecutionQueue queue_;
  const TimeSpec& time_;
  std::optional<CapacityFilter> filter_;
  std::uint64_t reports_;
  double f_hat_at_start_ = 0;
  double last_report_ = 0;
  std::uint64_t report_count_ = 0;
};

/// A real person's work as their own trust-agent sees it (a person in the loop): each task from
/// when it was put to them — when it reached them, or when they answered the one before (one at
/// a time, in order) — to their answer; their workload from that schedule, and their capacity
/// filter over it (person mode) with the outcomes they give and the load they report.
///
/// Usage:
///   ObservedWork w(scenario, agent, filter_seed);
///   w.received(id, requirements, minute);
///   auto report = w.answered(id, success, minute, belief);   // what the outcome carries
///   w.self_report(7, minute);                                // 1 (rested) … 9 (exhausted)
class ObservedWork {
 public:
  ObservedWork(const Scenario& scenario, std::size_t agent, std::uint64_t filter_seed);

  /// A task reached the person at `minute`.
  void received(std::uint64_t task, const Vector& requirements, double minute);
  /// Their answer at `minute`: the task took from its start to then (or `minutes`, when they
  /// say). The filter learns the idle gap before it, the busy time, the duration against its
  /// nominal and the outcome under `belief`. The report then; none for a task never received.
  std::optional<CapacityReport> answered(std::uint64_t task, bool success, double minute,
                                         const TrusteeModel& belief,
                                         std::optional<double> minutes = {});
  /// They refused the task at `minute`: it took none of their time.
  void refused(std::uint64_t task);
  /// Their own reading of their load at `minute`, 1 (rested) to 9 (exhausted): F ≈ (level − 1)/8,
  /// read with the scenario's report noise (time.report_sd).
  void self_report(int level, double minute);
  /// Whether a self-report is due at `minute` (time.report_period after the last; never when 0).
  bool report_due(double minute) const;
  /// U at their last answer, the filter's F̂ and spread.
  CapacityReport report() const;
  /// When their last task finished.
  double free_since() const { return free_since_; }

 private:
  struct Pending {
    std::uint64_t task = 0;
    Vector requirements;
    double received = 0;
  };
  const Scenario& scenario_;
  const TimeSpec& time_;
  std::size_t agent_;
  CapacityFilter filter_;
  std::deque<Pending> pending_;
  CapacityState state_;  // at free_since_
  double free_since_ = 0;
  double last_report_ = 0;
};

}  // namespace trustalloc
