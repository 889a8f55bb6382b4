#include "trustalloc/service/service_config.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/config/yaml_node.hpp"
#include "trustalloc/core/shift_simulation.hpp"

#include <arpa/inet.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace trustalloc::service {
namespace {

namespace fs = std::filesystem;

dds::Transport parse_transport(const std::string& value, const config::YamlNode* at) {
  if (value == "default") return dds::Transport::Default;
  if (value == "udp") return dds::Transport::Udp;
  if (at) at->fail("default | udp");
  throw config::ConfigError("--transport", 0, 0, "transport", "default | udp", "'" + value + "'");
}

// "a.b.c.d:port", as fast-discovery-server listens (-l ADDRESS -p PORT).
std::string parse_discovery_server(const std::string& value, const config::YamlNode* at) {
  const char* expected = "IPv4:PORT of a Fast DDS discovery server, e.g. 10.77.0.1:11811";
  const auto colon = value.rfind(':');
  bool ok = colon != std::string::npos && colon > 0 && colon + 1 < value.size() &&
            colon + 6 >= value.size();
  if (ok) {
    in_addr address{};
    ok = inet_pton(AF_INET, value.substr(0, colon).c_str(), &address) == 1;
    const std::string port = value.substr(colon + 1);
    ok = ok && port.find_first_not_of("0123456789") == std::string::npos && std::stoi(port) >= 1 &&
         std::stoi(port) <= 65535;
  }
  if (ok) return value;
  if (at) at->fail(expected);
  throw config::ConfigError("--discovery-server", 0, 0, "discovery_server", expected,
                            "'" + value + "'");
}

// A path in a config file is relative to that file.
std::string resolve(const std::string& path, const std::string& file) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(file).parent_path() / p;
  return p.lexically_normal().string();
}

}  // namespace

dds::BusOptions ServiceConfig::bus(const std::string& participant_name,
                                   std::uint64_t incarnation) const {
  dds::BusOptions o;
  o.incarnation = incarnation;
  o.domain = domain;
  o.qos_file = qos;
  o.participant_name = participant_name;
  o.transport = transport;
  o.discovery_server = discovery_server;
  o.security.credentials = security;
  return o;
}

dds::BusOptions ServiceConfig::agent_bus(std::uint64_t incarnation) const {
  dds::BusOptions o = bus(agent, incarnation);
  o.hears_multicast = false;  // an agent needs its coordinators, never its fellow agents
  return o;
}

ConfigFlags::ConfigFlags(CLI::App& app) {
  app.add_option("--config", config_file_, "Service config (YAML): scenario, domain, qos, ...")
      ->check(CLI::ExistingFile);
  app.add_option("--scenario", scenario_, "Team scenario file (overrides the config)");
  app.add_option("--domain", domain_, "DDS domain id (overrides the config)")
      ->check(CLI::Range(0, 232));
  app.add_option("--qos", qos_, "Fast DDS QoS profiles XML (overrides the config)");
  app.add_option("--transport", transport_, "default | udp (overrides the config)");
  app.add_option(
      "--discovery-server", discovery_server_,
      "IPv4:PORT of a Fast DDS discovery server to discover through, instead of multicast "
      "(overrides the config)");
  app.add_option(
      "--security", security_,
      "DDS Security: the credentials directory of `trustalloc security init` (overrides the "
      "config and the scenario's security.credentials)");
  app.add_option(
      "--provenance", provenance_,
      "At exit, write here (JSON) how many samples of each topic this process accepted from "
      "each other participant (overrides the config)");
  app.add_option(
         "--time-scale", time_scale_,
         "A scenario with time: shift seconds per real second, the same for every process "
         "of the team (480: an 8-hour shift in a minute; overrides the config). Without it a "
         "shift runs in virtual time, as fast as the team goes")
      ->check(CLI::PositiveNumber);
}

void ConfigFlags::add_agent_flag(CLI::App& app) {
  app.add_option("--agent", agent_, "Which agent of the scenario this process is");
}

void ConfigFlags::add_state_flag(CLI::App& app) {
  app.add_option("--state", state_,
                 "SQLite state (an agent: its evidence and beliefs; the coordinator: its ledger): "
                 "created, or resumed from");
}

void ConfigFlags::add_summary_flag(CLI::App& app) {
  app.add_option("--summary", summary_, "Write the run summary (JSON) here when the run ends");
}

ServiceConfig ConfigFlags::finish() const {
  ServiceConfig c;
  if (!config_file_.empty()) {
    std::ifstream in(config_file_);
    std::stringstream text;
    text << in.rdbuf();
    const auto root = config::YamlNode::parse(text.str(), config_file_);
    root.allow_only({"scenario", "domain", "qos", "agent", "summary", "transport", "state",
                     "discovery_server", "security", "provenance", "time_scale"});
    if (auto s = root.optional("scenario")) c.scenario = resolve(s->text(), config_file_);
    if (auto d = root.optional("domain")) c.domain = static_cast<int>(d->integer(0, 232));
    if (auto q = root.optional("qos")) c.qos = resolve(q->text(), config_file_);
    if (auto a = root.optional("agent")) c.agent = a->text();
    if (auto s = root.optional("summary")) c.summary = resolve(s->text(), config_file_);
    if (auto t = root.optional("transport")) c.transport = parse_transport(t->text(), &*t);
    if (auto s = root.optional("state")) c.state = resolve(s->text(), config_file_);
    if (auto d = root.optional("discovery_server"))
      c.discovery_server = parse_discovery_server(d->text(), &*d);
    if (auto d = root.optional("security")) c.security = resolve(d->text(), config_file_);
    if (auto p = root.optional("provenance")) c.provenance = resolve(p->text(), config_file_);
    if (auto t = root.optional("time_scale")) c.time_scale = t->number(1e-6, 1e9);
  }
  if (scenario_) c.scenario = *scenario_;
  if (domain_) c.domain = *domain_;
  if (qos_) c.qos = *qos_;
  if (agent_) c.agent = *agent_;
  if (summary_) c.summary = *summary_;
  if (transport_) c.transport = parse_transport(*transport_, nullptr);
  if (state_) c.state = *state_;
  if (discovery_server_) c.discovery_server = parse_discovery_server(*discovery_server_, nullptr);
  if (security_) c.security = *security_;
  if (provenance_) c.provenance = *provenance_;
  if (time_scale_) c.time_scale = *time_scale_;
  if (c.scenario.empty()) {
    throw config::ConfigError(config_file_.empty() ? "(command line)" : config_file_, 0, 0,
                              "scenario", "a scenario file (--scenario or scenario: in --config)",
                              "nothing");
  }
  return c;
}

Startup start(CLI::App& app, int argc, char** argv, const ConfigFlags& flags, spdlog::logger& log) {
  Startup s;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    s.exit_code = code == 0 ? 0 : 2;
    return s;
  }
  try {
    s.config = flags.finish();
    auto file = config::load_scenario_file(s.config.scenario);
    s.scenario = std::move(file.scenario);
    if (s.scenario.time) {  // docs/capacity.md, "The team over a shift"
      if (s.config.time_scale <= 0)
        log.info(
            "the shift runs in virtual time (the coordinator's clock); --time-scale for real time");
      // The shift's tasks are run 1 of `simulate`'s draws: every process counts the same.
      s.scenario.tasks_per_run =
          static_cast<int>(draw_shift_inputs(s.scenario, 0, s.scenario.seed).tasks.size());
    }
    // Without --security or security: in the service config, the scenario's credentials.
    if (s.config.security.empty()) s.config.security = file.deployment.credentials();
  } catch (const config::ConfigError& e) {
    log.error("{}", e.what());
    s.exit_code = 2;
  }
  return s;
}

}  // namespace trustalloc::service

namespace trustalloc::service {

void write_provenance(const ServiceConfig& config, const std::string& process, const dds::Bus& bus,
                      spdlog::logger& log) {
  if (config.provenance.empty()) return;
  nlohmann::ordered_json senders = nlohmann::ordered_json::array();
  for (const auto& s : bus.accepted_by_sender()) {
    nlohmann::ordered_json accepted = nlohmann::ordered_json::object();
    for (int t = 0; t < dds::kTopicCount; ++t) {
      if (s.accepted[t] == 0) continue;
      accepted[std::string(dds::topic_name(static_cast<dds::Topic>(t))).substr(11)] = s.accepted[t];
    }
    senders.push_back({{"participant", s.participant}, {"accepted", accepted}});
  }
  const nlohmann::ordered_json j = {
      {"process", process}, {"participant", bus.guid()}, {"accepted_from", senders}};
  std::ofstream out(config.provenance);
  out << j.dump(2) << "\n";
  if (!out) log.error("cannot write the provenance file {}", config.provenance);
}

}  // namespace trustalloc::service
