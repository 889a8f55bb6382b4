// coordinator — runs allocation for a team over DDS: collects every agent's view of each task,
// assigns, keeps the ledger, and writes the run summary. The process's rules are
// node::CoordinatorNode (libs/node) over Coordination (libs/core); its transport is
// service::run_coordinator (services/common).
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/node/coordinator_node.hpp"
#include "trustalloc/service/coordinator_service.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <memory>

using namespace trustalloc;

int main(int argc, char** argv) {
  CLI::App app{"coordinator: allocates a team's tasks by trust over DDS and keeps the ledger"};
  service::ConfigFlags flags(app);
  flags.add_summary_flag(app);
  flags.add_state_flag(app);
  node::CoordinatorOptions options;
  app.add_option("--assemble-timeout", options.assemble_timeout,
                 "Seconds to wait for every agent before deciding anyway")
      ->capture_default_str();
  app.add_flag("--stay", options.stay, "Keep running after the scenario's tasks are done");
  app.add_flag("--standby", options.standby,
               "Hot standby: keep the ledger from the traffic and the primary's decisions, publish "
               "nothing, take over when the primary's liveliness is lost");
  auto log = launch::make_logger("coordinator");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  launch::install_stop_handlers();

  const double start = service::monotonic_seconds();
  options.id = options.standby ? "coordinator-standby" : "coordinator";
  options.incarnation = static_cast<std::uint64_t>(start * 1e6);
  options.state = config.state;
  options.summary = config.summary;
  options.stop = launch::request_stop;
  options.liveliness_scale = dds::liveliness_scale(scenario.agents.size());
  options.virtual_time = scenario.time && config.time_scale <= 0;
  service::EventLoop loop;
  node::CoordinatorNode* node = nullptr;  // set before the loop runs, which is when inputs arrive
  dds::BusOptions bus_options = config.bus(options.id, options.incarnation);
  // Readers of the coordinator's topics take the strongest live writer (EXCLUSIVE ownership).
  bus_options.ownership_strength = options.standby ? 10 : 20;
  dds::Bus bus(scenario, bus_options, service::coordinator_rejections(loop, node));
  service::DdsCoordinatorPort port(bus, scenario, *log);
  std::unique_ptr<node::CoordinatorNode> coordinator;
  try {
    coordinator = std::make_unique<node::CoordinatorNode>(scenario, port, *log, options, start);
  } catch (const store::StoreError& e) {
    log->error("{}", e.what());
    return 2;
  }
  node = coordinator.get();
  log->info("coordinating {} agents on domain {}, {}", scenario.agents.size(), config.domain,
            scenario.open_ended() ? std::string("open-ended (until stopped)")
                                  : std::to_string(scenario.tasks_per_run) + " tasks expected");
  service::run_coordinator(bus, loop, *coordinator, scenario, options.standby, *log);
  const int code = loop.failure().empty() ? 0 : 1;
  service::exit_if_teardown_hangs(10.0, code, options.id);
  log->info("stopping");
  service::write_provenance(config, options.id, bus, *log);
  return code;
}
