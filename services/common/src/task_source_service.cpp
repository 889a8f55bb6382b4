#include "trustalloc/service/task_source_service.hpp"

#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"

#include <atomic>
#include <thread>

namespace trustalloc::service {

std::vector<TaskRequest> task_stream(const Scenario& scenario) {
  std::vector<TaskRequest> tasks;
  if (scenario.time) {  // the shift's draws: the same tasks, with their arrivals
    const ShiftInputs in = draw_shift_inputs(scenario, 0, scenario.seed);
    for (std::size_t k = 0; k < in.tasks.size(); ++k)
      tasks.push_back({k, in.tasks[k], in.arrivals[k]});
    return tasks;
  }
  TaskGenerator generator = scenario.tasks;
  Rng rng(task_stream_seed(scenario.seed, 0));
  for (int t = 0; t < scenario.tasks_per_run; ++t)
    tasks.push_back({static_cast<std::uint64_t>(t), generator.next(rng)});
  return tasks;
}

int run_task_source(dds::Bus& bus, const Scenario& scenario, TaskSourcePace pace,
                    spdlog::logger& log) {
  bus.on_incompatible_qos([&log](dds::Topic, const std::string& what) { log.warn("{}", what); });
  bus.advertise(dds::Topic::TaskRequests);
  std::atomic<bool> done{false};
  bus.on_coordinator_status([&](const CoordinatorStatus& s) { done = done || s.finished; });

  const double start = monotonic_seconds();
  dds::HandshakeWatch handshakes;  // DDS Security: a stalled handshake with the coordinator
  while (!launch::stop_requested() && bus.matched_readers(dds::Topic::TaskRequests) < 1) {
    handshakes.check(bus, monotonic_seconds(), log);
    if (monotonic_seconds() - start > 60.0) {
      log.error("no coordinator after 60 s");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::vector<TaskRequest> tasks = task_stream(scenario);
  std::size_t published = 0;  // tasks[0, published): the durable history, again after a rejoin
  // No coordinator hears us any more and a handshake is stalled (a coordinator that rejoined the
  // domain, whose handshake with us never completed): join again. With no reader matched nothing
  // is lost; the new writer gets the history again, for the coordinator's new participant.
  double last_heal = 0;
  auto heal = [&] {
    const double now = monotonic_seconds();
    if (now - last_heal < 0.1) return;
    last_heal = now;
    if (bus.matched_readers(dds::Topic::TaskRequests) > 0 || !handshakes.check(bus, now, log))
      return;
    for (std::size_t k = 0; k < published; ++k) bus.publish(tasks[k]);
    log.info("the {} tasks published so far, published again", published);
  };
  const double begin = monotonic_seconds();
  for (; published < tasks.size() && !launch::stop_requested(); ++published) {
    const TaskRequest& task = tasks[published];
    // With time, each task at its arrival on the shift's clock, scaled (--time-scale); in
    // virtual time at once (the coordinator's clock decides each at its arrival).
    const double due = scenario.time && pace.time_scale > 0
                           ? begin + task.arrival * 60.0 / pace.time_scale
                       : pace.rate > 0 ? begin + static_cast<double>(published) / pace.rate
                                       : begin;
    while (monotonic_seconds() < due) std::this_thread::sleep_for(std::chrono::microseconds(200));
    heal();
    if (!bus.publish(task)) log.error("task {} was refused by the middleware", task.task_id);
  }
  log.info("{} tasks published in {:.3f} s", published, monotonic_seconds() - begin);
  while (!launch::stop_requested() && !done) {
    heal();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  log.info("stopping{}", done ? " (the coordinator finished)" : "");
  return 0;
}

}  // namespace trustalloc::service
