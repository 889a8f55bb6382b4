#pragma once
/// YAML scenario files into validated core scenarios. The format is documented in
/// docs/scenarios.md; every key is checked, unknown keys are errors.
///
/// Usage:
///   trustalloc::Scenario s =
///   trustalloc::config::load_scenario("config/scenarios/scirep-case1.yaml");

#include "trustalloc/config/config_error.hpp"
#include "trustalloc/config/deployment.hpp"
#include "trustalloc/core/scenario.hpp"

#include <string>

namespace trustalloc::config {

/// A scenario file: the team and its tasks, and how `team run` deploys it.
struct ScenarioFile {
  Scenario scenario;
  Deployment deployment;
};

/// Reads and validates a scenario file (its deployment keys too). Throws ConfigError naming
/// file, line, column and key.
Scenario load_scenario(const std::string& path);
/// The same, with the deployment.
ScenarioFile load_scenario_file(const std::string& path);

/// load_scenario_file for a command that runs a finite number of tasks (`simulate`, `team run`,
/// the benches): an open-ended scenario (no `tasks.count`) throws ConfigError at its `tasks`
/// map, naming `command`.
ScenarioFile load_finite_scenario_file(const std::string& path, const std::string& command);
/// The same, without the deployment.
Scenario load_finite_scenario(const std::string& path, const std::string& command);

/// Parses scenario text; `name` stands for the file in messages and `base_dir` resolves
/// relative task-list and credential paths.
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir = ".");
/// The same, with the deployment.
ScenarioFile parse_scenario_file(const std::string& text, const std::string& name,
                                 const std::string& base_dir = ".");

}  // namespace trustalloc::config
