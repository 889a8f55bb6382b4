#pragma once
/// What every service process is told: which team, which domain, which QoS, and who it is.
/// Read from `--config FILE` (YAML) and overridden by command-line flags.

#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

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
  dds::Transport transport = dds::Transport::Default;  ///< see dds::Transport

  /// The bus options these settings describe.
  dds::BusOptions bus(const std::string& participant_name) const;
};

/// Registers --config, --scenario, --domain, --qos, --transport (and the extra flags the
/// service adds itself) on `app`; the returned object is filled by finish().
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

 private:
  std::string config_file_;
  std::optional<std::string> scenario_, qos_, agent_, summary_, transport_;
  std::optional<int> domain_;
};

}  // namespace trustalloc::service
