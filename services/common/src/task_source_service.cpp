#include "trustalloc/service/task_source_service.hpp"

#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"

#include <fmt/format.h>

#include <atomic>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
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

namespace {

// Until a coordinator's reader matched ours: false after 60 s.
bool wait_for_coordinator(dds::Bus& bus, dds::HandshakeWatch& handshakes, spdlog::logger& log) {
  const double start = monotonic_seconds();
  while (!launch::stop_requested() && bus.matched_readers(dds::Topic::TaskRequests) < 1) {
    handshakes.check(bus, monotonic_seconds(), log);
    if (monotonic_seconds() - start > 60.0) {
      log.error("no coordinator after 60 s");
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// An open-ended scenario (run_task_source).
int run_open_ended(dds::Bus& bus, const Scenario& scenario, const TaskSourcePace& pace,
                   const std::string& source, dds::HandshakeWatch& handshakes,
                   spdlog::logger& log) {
  std::mutex mutex;
  std::vector<std::uint64_t> heard;  // results heard (any source's), guarded by `mutex`
  bus.on_result([&](const TaskResult& r) {
    std::lock_guard<std::mutex> lock(mutex);
    heard.push_back(r.decision.task_id);
  });
  // The results already in the team's durable history: none may be for an id of ours (an id
  // used before would be refused as a duplicate, and its old result taken for the new task's).
  const double joined = monotonic_seconds();
  while (bus.matched_writers(dds::Topic::Results) < 1 && monotonic_seconds() - joined < 5.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::uint64_t last_id =
      pace.count > 0 ? pace.first_id + pace.count : std::numeric_limits<std::uint64_t>::max();
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (std::uint64_t id : heard) {
      if (id < pace.first_id || id >= last_id) continue;
      log.error(
          "task {} has a result on this team already: ids from {} were used before (pick "
          "another --first-id)",
          id, pace.first_id);
      return 2;
    }
    heard.clear();
  }
  TaskGenerator generator = scenario.tasks;
  Rng rng(task_stream_seed(scenario.seed + pace.first_id, 0));
  std::map<std::uint64_t, TaskRequest> open;  // published, no result yet
  std::optional<TaskRequest> next;            // drawn, not yet taken by the middleware
  bool refused = false;                       // `next` was refused (logged once)
  std::uint64_t published = 0, finished = 0;
  double last_heal = 0;
  const double begin = monotonic_seconds();
  log.info("publishing {} from task {} as {}{}",
           pace.count ? std::to_string(pace.count) + " tasks" : std::string("tasks until stopped"),
           pace.first_id, source, pace.rate > 0 ? fmt::format(", {} per second", pace.rate) : "");
  while (!launch::stop_requested()) {
    std::vector<std::uint64_t> results;
    {
      std::lock_guard<std::mutex> lock(mutex);
      results.swap(heard);
    }
    for (std::uint64_t id : results) {
      if (open.erase(id) == 0) continue;  // another source's, or heard before
      ++finished;
      if (!bus.unregister_task(id)) log.warn("task {} could not be unregistered", id);
    }
    if (pace.count > 0 && published >= pace.count && open.empty()) break;
    const double now = monotonic_seconds();
    // A coordinator that rejoined (a stalled handshake): the tasks without a result again.
    if (now - last_heal >= 0.1) {
      last_heal = now;
      if (bus.matched_readers(dds::Topic::TaskRequests) == 0 && handshakes.check(bus, now, log)) {
        for (const auto& [id, task] : open) bus.publish(task);
        log.info("the {} tasks without a result, published again", open.size());
      }
    }
    const bool more = pace.count == 0 || published < pace.count;
    const double due = pace.rate > 0 ? begin + static_cast<double>(published) / pace.rate : now;
    if (more && now >= due) {
      if (!next) {
        next = TaskRequest{pace.first_id + published, generator.next(rng)};
        next->source = source;
      }
      // Refused: the writer holds as many tasks without a result as its QoS allows
      // (max_instances). Tried again once results have freed some: the team is behind.
      if (!bus.publish(*next)) {
        if (!refused)
          log.warn(
              "task {} refused by the middleware: {} tasks without a result; "
              "trying again as results come",
              next->task_id, open.size());
        refused = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      refused = false;
      open.emplace(next->task_id, std::move(*next));
      next.reset();
      ++published;
      continue;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(more ? 200 : 2000));
  }
  log.info("{} tasks published in {:.3f} s, {} with their results", published,
           monotonic_seconds() - begin, finished);
  return 0;
}

}  // namespace

int run_task_source(dds::Bus& bus, const Scenario& scenario, TaskSourcePace pace,
                    spdlog::logger& log, const std::string& source) {
  bus.on_incompatible_qos([&log](dds::Topic, const std::string& what) { log.warn("{}", what); });
  bus.advertise(dds::Topic::TaskRequests);
  std::atomic<bool> done{false};
  bus.on_coordinator_status([&](const CoordinatorStatus& s) { done = done || s.finished; });

  dds::HandshakeWatch handshakes;  // DDS Security: a stalled handshake with the coordinator
  if (!wait_for_coordinator(bus, handshakes, log)) return 1;
  if (scenario.open_ended()) return run_open_ended(bus, scenario, pace, source, handshakes, log);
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
