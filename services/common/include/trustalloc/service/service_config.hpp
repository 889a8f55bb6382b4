#pragma once
/// What every service process is told: which team, which domain, which QoS, and who it is.
/// Read from `--config FILE` (YAML) and overridden by command-line flags.

#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <spdlog/logger.h>
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace trustalloc::service {

/// A service's settings.
struct ServiceConfig {
  std::string scenario;  ///< the team file
  int domain = 0;        ///< DDS domain id
  std::string qos;       ///< QoS profiles file; empty: the default
  std::string agent;     ///< trust-agent: which agent this process is
  std::string summary;   ///< coordinator: where the summary goes
  std::string state;     ///< trust-agent: its SQLite state database; empty: nothing persists
  dds::Transport transport = dds::Transport::Default;  ///< see dds::Transport
  /// "IPv4:PORT" of a Fast DDS discovery server (`fast-discovery-server`): the participant is its
  /// client instead of discovering by multicast. Empty: multicast discovery.
  std::string discovery_server;
  /// DDS Security credentials (`trustalloc security init`); empty: the scenario's, if any.
  std::string security;
  /// Where to write, at exit, what this process accepted from whom (write_provenance); empty:
  /// nowhere.
  std::string provenance;
  /// A scenario with time: shift seconds per real second (every process of a team the same);
  /// 0 without time.
  double time_scale = 0.0;

  /// The bus options these settings describe.
  dds::BusOptions bus(const std::string& participant_name, std::uint64_t incarnation = 0) const;
  /// Agent `agent`'s: as bus(), not listening to multicast discovery
  /// (BusOptions::hears_multicast).
  dds::BusOptions agent_bus(std::uint64_t incarnation) const;
};

/// Registers --config, --scenario, --domain, --qos, --transport, --discovery-server, --security,
/// --provenance, --time-scale (and the extra flags the service adds itself) on `app`; the returned
/// object is filled by finish().
class ConfigFlags {
 public:
  explicit ConfigFlags(CLI::App& app);
  /// Reads the config file (if any), applies the flags, checks that a scenario is named.
  /// Throws config::ConfigError with file, line and key.
  ServiceConfig finish() const;
  /// The `--agent` flag (registered by the trust-agent only).
  void add_agent_flag(CLI::App& app);
  /// The `--summary` flag (registered by the coordinator only).
  void add_summary_flag(CLI::App& app);
  /// The `--state` flag (registered by the trust-agent only).
  void add_state_flag(CLI::App& app);

 private:
  std::string config_file_;
  std::optional<std::string> scenario_, qos_, agent_, summary_, transport_, state_,
      discovery_server_, security_, provenance_;
  std::optional<int> domain_;
  std::optional<double> time_scale_;
};

/// A service's start: parses the command line, reads its config and its scenario.
struct Startup {
  ServiceConfig config;          ///< the settings
  Scenario scenario;             ///< the team
  std::optional<int> exit_code;  ///< set when the process must exit now (--help: 0, bad input: 2)
};

/// Parses `argv` with `app` (on which `flags` registered), then loads config and scenario. A
/// usage error or a ConfigError is printed (the latter to `log`) and gives exit code 2.
Startup start(CLI::App& app, int argc, char** argv, const ConfigFlags& flags, spdlog::logger& log);

/// Writes `config.provenance` (when set): this process's name and participant, and for every
/// participant it accepted samples from, how many of each topic (dds::Bus::accepted_by_sender),
/// as JSON: {"process", "participant", "accepted_from": [{"participant", "accepted": {topic: n}}]}.
/// `trustalloc team run` adds these up to tell what adversaries got through (`rogue_accepted`).
/// A failure to write is logged, not thrown: the process is stopping.
void write_provenance(const ServiceConfig& config, const std::string& process, const dds::Bus& bus,
                      spdlog::logger& log);

}  // namespace trustalloc::service
