// task-source — feeds the scenario's tasks to the coordinator: the same stream, task for task,
// as run 1 of `trustalloc simulate` with the same seed (with time: each at its arrival, scaled).
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"

#include <thread>

using namespace trustalloc;
using service::monotonic_seconds;

int main(int argc, char** argv) {
  CLI::App app{"task-source: publishes a scenario's tasks to the coordinator"};
  service::ConfigFlags flags(app);
  double rate = 0.0;
  app.add_option("--rate", rate, "Tasks per second (0: as fast as the coordinator takes them)");
  auto log = launch::make_logger("task-source");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  launch::install_stop_handlers();

  dds::Bus bus(scenario, config.bus("task-source"),
               [&](Rejection r, dds::Topic t, const std::string& sender) {
                 log->warn("dropped a sample on {} from {}: {}", dds::topic_name(t), sender,
                           rejection_key(r));
               });
  bus.advertise(dds::Topic::TaskRequests);
  std::atomic<bool> done{false};
  bus.on_coordinator_status([&](const CoordinatorStatus& s) { done = done || s.finished; });

  const double start = monotonic_seconds();
  dds::HandshakeWatch handshakes;  // DDS Security: a stalled handshake with the coordinator
  while (!launch::stop_requested() && bus.matched_readers(dds::Topic::TaskRequests) < 1) {
    handshakes.check(bus, monotonic_seconds(), *log);
    if (monotonic_seconds() - start > 60.0) {
      log->error("no coordinator after 60 s");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  TaskGenerator generator = scenario.tasks;
  Rng rng(task_stream_seed(scenario.seed, 0));
  std::vector<TaskRequest> published;  // the durable history, to write again after a rejoin
  // No coordinator hears us any more and a handshake is stalled (a coordinator that rejoined the
  // domain, whose handshake with us never completed): join again. With no reader matched nothing
  // is lost; the new writer gets the history again, for the coordinator's new participant.
  double last_heal = 0;
  auto heal = [&] {
    const double now = monotonic_seconds();
    if (now - last_heal < 0.1) return;
    last_heal = now;
    if (bus.matched_readers(dds::Topic::TaskRequests) > 0 || !handshakes.check(bus, now, *log))
      return;
    for (const auto& t : published) bus.publish(t);
    log->info("the {} tasks published so far, published again", published.size());
  };
  // With time, each task at its arrival on the shift's clock, scaled (--time-scale).
  std::vector<double> arrivals;
  if (scenario.time) arrivals = draw_shift_inputs(scenario, 0, scenario.seed).arrivals;
  const double begin = monotonic_seconds();
  for (int t = 0; t < scenario.tasks_per_run && !launch::stop_requested(); ++t) {
    const double arrival = arrivals.empty() ? 0.0 : arrivals[static_cast<std::size_t>(t)];
    if (rate > 0 || !arrivals.empty()) {
      const double due =
          arrivals.empty() ? begin + t / rate : begin + arrival * 60.0 / config.time_scale;
      while (monotonic_seconds() < due) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    heal();
    published.push_back(TaskRequest{static_cast<std::uint64_t>(t), generator.next(rng), arrival});
    if (!bus.publish(published.back())) log->error("task {} was refused by the middleware", t);
  }
  log->info("{} tasks published in {:.3f} s", scenario.tasks_per_run, monotonic_seconds() - begin);
  while (!launch::stop_requested() && !done) {
    heal();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  service::exit_if_teardown_hangs(10.0, 0, "task-source");
  log->info("stopping{}", done ? " (the coordinator finished)" : "");
  service::write_provenance(config, "task-source", bus, *log);
  return 0;
}
