// task-source — feeds the scenario's tasks to the coordinator: the same stream, task for task,
// as run 1 of `trustalloc simulate` with the same seed (with time: each at its arrival, scaled).
// The process's work is service::run_task_source (services/common).
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/service/task_source_service.hpp"

using namespace trustalloc;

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
  const int code = service::run_task_source(bus, scenario, {rate, config.time_scale}, *log);
  if (code != 0) return code;
  service::exit_if_teardown_hangs(10.0, 0, "task-source");
  service::write_provenance(config, "task-source", bus, *log);
  return 0;
}
