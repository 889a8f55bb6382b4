#pragma once
/// The task-source process: the scenario's tasks, task for task as run 1 of `trustalloc
/// simulate` with the same seed, published to the coordinator — at a rate, as fast as taken, or
/// (a scenario with time) each at its arrival on the shift's clock, scaled.
///
/// Usage (services/task_source/main.cpp):
///   dds::Bus bus(scenario, config.bus("task-source"), on_reject);
///   return service::run_task_source(bus, scenario, {rate, config.time_scale}, *log);

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <spdlog/logger.h>

#include <string>
#include <vector>

namespace trustalloc::service {

/// The tasks of a run, in order; with time each carries its arrival (minutes).
std::vector<TaskRequest> task_stream(const Scenario& scenario);

struct TaskSourcePace {
  double rate = 0;        ///< tasks per second (0: as fast as the coordinator takes them)
  double time_scale = 0;  ///< a scenario with time: shift seconds per real second
  /// An open-ended scenario: tasks to publish (0: until stopped, at `rate`), and the first id
  /// (ids follow one another; task_stream_seed(seed + first_id) draws their requirements).
  std::uint64_t count = 0;
  std::uint64_t first_id = 0;
};

/// Waits for the coordinator (60 s at most), publishes the stream at `pace`, keeps its history
/// for a coordinator that rejoins, and returns once the coordinator says it finished (or a stop
/// is asked). An open-ended scenario has no stream of its own: tasks are drawn one by one, at
/// `pace.rate` until stopped or `pace.count` of them; each one's instance is unregistered once
/// its result is out (Bus::unregister_task), the others kept for a coordinator that rejoins; with
/// a count it returns once every task has its result. The process's exit code: 1 when no
/// coordinator came; 2 when an id of its range has a result on the team already (used before).
int run_task_source(dds::Bus& bus, const Scenario& scenario, TaskSourcePace pace,
                    spdlog::logger& log, const std::string& source = "task-source");

}  // namespace trustalloc::service
