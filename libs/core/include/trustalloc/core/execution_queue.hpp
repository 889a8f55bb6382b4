#pragma once
/// One agent's work over a shift (docs/capacity.md, "Time"): the tasks assigned to it wait in a
/// FIFO queue and are executed one at a time; a task that would start more than `max_wait` after
/// it arrived is missed; a person's workload U and fatigue F evolve over the busy and idle
/// intervals (closed form) and set how long a task takes and how likely it succeeds. This is the
/// truth of a simulated agent: what `simulate` runs for every agent of a shift, and what a
/// trust-agent process runs for the agent it simulates. No clock and no random source of its own:
/// the caller says when, and each task comes with its draws.
///
/// Usage:
///   ExecutionQueue q(scenario, agent, traits);              // the scenario has a time block
///   q.push({task_id, requirements, arrival, z, u});         // z ~ N(0, 1), u ~ U(0, 1)
///   for (const ExecutionEvent& e : q.advance(now)) ...       // missed, started, finished

#include "trustalloc/core/capacity.hpp"
#include "trustalloc/core/capacity_filter.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/types.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace trustalloc {

class TrusteeModel;

/// A task assigned to an agent, with the draws that decide how it goes.
struct QueuedTask {
  std::uint64_t task = 0;  ///< the caller's id for it
  Vector requirements;
  double arrival = 0;         ///< minute it arrived (it can start no earlier)
  double duration_draw = 0;   ///< z ~ N(0, 1): a person's duration is d₀(1 + κ_d F)e^{σ_d z}
  double outcome_draw = 0.5;  ///< u ~ U(0, 1): it succeeds when u ≤ P(success)
};

/// A task being executed or just finished.
struct TaskRun {
  QueuedTask job;
  double started = 0, finish = 0;
  double nominal = 0;  ///< d₀ of the agent's kind (or its own duration form)
  double iota = 0;     ///< how hard it works the agent (intensity)
  bool success = false;
  CapacityState at_start;  ///< a person's U and F when it started (robots: zero)
};

/// What happened while time advanced, in order.
struct ExecutionEvent {
  enum class Kind {
    Missed,    ///< `run.job` would have started at `at`, past max_wait: never executed
    Started,   ///< `run` started at `at` after `idle` minutes without work
    Finished,  ///< `run` finished at `at`; a person is then in state `after`
  };
  Kind kind = Kind::Started;
  double at = 0;
  TaskRun run;
  double idle = 0;
  CapacityState after;
};

/// What a person's capacity filter learns when `run` finished at minute `finish` (the `capacity`
/// method's update, and a person's trust-agent's): the busy time, the duration against its
/// nominal, and the outcome under `belief` about their capability, lapses included.
void observe_finished(CapacityFilter& filter, const CapacityParams& c, const TaskRun& run,
                      double finish, const TrusteeModel& belief);

class ExecutionQueue {
 public:
  /// Agent `agent` of `scenario` (which has a time block); a person starts the shift with
  /// fatigue traits.f0.
  ExecutionQueue(const Scenario& scenario, std::size_t agent, const PersonTraits& traits);

  void push(QueuedTask task);
  /// Takes a task that waits in the queue out of it (the agent no longer holds it: it was given
  /// to another); true when it was there. The running task runs on.
  bool remove(std::uint64_t task);
  /// Everything that happens up to minute `t`: finishes, starts, misses, in order.
  std::vector<ExecutionEvent> advance(double t);

  bool human() const { return human_; }
  /// The nominal duration d₀ of `requirements` for this agent.
  double nominal(const Vector& requirements) const;
  /// P(success) of `requirements` for this agent in state `s` (the truth).
  double success_probability(const Vector& requirements, CapacityState s) const;

  // What the agent is doing and holds.
  const std::optional<TaskRun>& running() const { return running_; }
  const std::deque<QueuedTask>& queue() const { return queue_; }
  double free_since() const { return free_since_; }  ///< when the last task finished
  /// A person's state: at the running task's start, else at free_since.
  CapacityState state() const { return state_; }
  const PersonTraits& traits() const { return traits_; }

 private:
  TaskRun start(const QueuedTask& job, double s);

  const Scenario& scenario_;
  const TimeSpec& time_;
  std::size_t agent_;
  bool human_;
  PersonTraits traits_;
  std::deque<QueuedTask> queue_;
  std::optional<TaskRun> running_;
  double free_since_ = 0;
  CapacityState state_;
};

}  // namespace trustalloc
