// trust-agent — one team member: holds its trust in every teammate, learns from every outcome,
// executes the tasks assigned to it (simulated, asked at the terminal, or read from stdin) and
// publishes how they went. The process's rules are node::AgentNode (libs/node) over
// AgentLogic (libs/core); its transport is service::run_agent (services/common).
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/node/agent_node.hpp"
#include "trustalloc/service/agent_service.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <memory>
#include <optional>

using namespace trustalloc;

int main(int argc, char** argv) {
  CLI::App app{"trust-agent: one human or robot of a trustalloc team"};
  service::ConfigFlags flags(app);
  flags.add_agent_flag(app);
  flags.add_state_flag(app);
  bool interactive = false, from_stdin = false;
  app.add_flag("--interactive", interactive, "Ask a person at the terminal how each task went");
  app.add_flag("--outcomes-from-stdin", from_stdin,
               "Read one outcome per assigned task from stdin (s/f, success/failure, 1/0)");
  std::string receipts_file;
  app.add_option(
      "--receipts", receipts_file,
      "At exit, write here when each of this agent's assignments arrived: a line `TASK SECONDS` "
      "(monotonic clock, as the process's DDS listener had it; for `trustalloc bench e2e`)");
  auto log = launch::make_logger("trust-agent");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  const AgentIndex self = scenario.agent_index(config.agent);
  if (self == scenario.agents.size()) {
    log->error("agent '{}' is not in {} (--agent or agent: in --config)", config.agent,
               config.scenario);
    return 2;
  }
  log = launch::make_logger(config.agent);
  launch::install_stop_handlers();
  const AgentSpec& me = scenario.agents[self];

  service::EventLoop loop;
  node::AgentNode* node = nullptr;  // set before the loop runs, which is when inputs arrive
  const auto incarnation = static_cast<std::uint64_t>(service::monotonic_seconds() * 1e6);
  dds::Bus bus(scenario, config.agent_bus(incarnation), service::agent_rejections(loop, node));
  service::DdsAgentPort port(bus, *log);
  node::AgentOptions options = service::agent_options(config, scenario);
  std::optional<service::PersonAnswers> person;
  if (interactive || from_stdin) {
    person.emplace(loop, node, scenario, me.id, interactive);
    options.execute = [&](const Assignment& task) {
      person->ask(task, node && node->self_report_due(service::monotonic_seconds()));
    };
  }
  std::unique_ptr<node::AgentNode> agent;
  try {
    agent = std::make_unique<node::AgentNode>(scenario, self, incarnation, port, *log, options);
  } catch (const std::exception& e) {  // a database it cannot use, a person with no clock
    log->error("{}", e.what());
    return 2;
  }
  node = agent.get();
  log->info("{} ({}) on domain {}, {} teammates", me.id, to_string(me.kind), config.domain,
            scenario.agents.size() - 1);
  service::Receipts receipts(receipts_file, self);
  service::run_agent(bus, loop, *agent, scenario, self, *log,
                     receipts.enabled() ? [&](const Assignment& a) { receipts.note(a); }
                                        : std::function<void(const Assignment&)>{});
  const int code = loop.failure().empty() ? 0 : 1;
  service::exit_if_teardown_hangs(10.0, code, me.id);
  log->info("stopping: {} tasks executed, {} succeeded", agent->logic().executed(),
            agent->logic().successes());
  service::write_provenance(config, me.id, bus, *log);
  receipts.write(*log);
  return code;
}
