// task-source — feeds the scenario's tasks to the coordinator: the same stream, task for task,
// as run 1 of `trustalloc simulate` with the same seed (with time: each at its arrival, scaled).
// An open-ended scenario has no stream of its own: --count N tasks, or tasks at --rate R until
// stopped. The process's work is service::run_task_source (services/common).
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/service/task_source_service.hpp"

#include <chrono>

using namespace trustalloc;

int main(int argc, char** argv) {
  CLI::App app{"task-source: publishes a scenario's tasks to the coordinator"};
  service::ConfigFlags flags(app);
  service::TaskSourcePace pace;
  std::string source = "task-source";
  app.add_option("--rate", pace.rate,
                 "Tasks per second (0: as fast as the coordinator takes them)");
  auto* count = app.add_option("--count", pace.count, "Open-ended scenario: tasks to publish");
  auto* first = app.add_option("--first-id", pace.first_id,
                               "Open-ended scenario: the first task id (default: the time in µs)");
  auto* source_flag = app.add_option("--source", source, "Open-ended scenario: the source id");
  auto log = launch::make_logger("task-source");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  if (!scenario.open_ended() && (*count || *first || *source_flag)) {
    log->error("--count, --first-id and --source are for an open-ended scenario (no tasks.count)");
    return 2;
  }
  if (scenario.open_ended() && pace.count == 0 && pace.rate <= 0) {
    log->error(
        "an open-ended scenario needs --rate R (tasks per second until stopped) or --count N");
    return 2;
  }
  if (scenario.open_ended() && !*first) {  // ids no earlier invocation used
    pace.first_id =
        static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                       std::chrono::system_clock::now().time_since_epoch())
                                       .count());
  }
  pace.time_scale = config.time_scale;
  launch::install_stop_handlers();

  dds::Bus bus(scenario, config.bus("task-source"),
               [&](Rejection r, dds::Topic t, const std::string& sender) {
                 log->warn("dropped a sample on {} from {}: {}", dds::topic_name(t), sender,
                           rejection_key(r));
               });
  const int code = service::run_task_source(bus, scenario, pace, *log, source);
  if (code != 0) return code;
  service::exit_if_teardown_hangs(10.0, 0, "task-source");
  service::write_provenance(config, "task-source", bus, *log);
  return 0;
}
