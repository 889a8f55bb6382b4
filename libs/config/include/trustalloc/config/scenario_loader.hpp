#pragma once
/// YAML scenario files into validated core scenarios. The format is documented in
/// docs/scenarios.md; every key is checked, unknown keys are errors.
///
/// Usage:
///   trustalloc::Scenario s =
///   trustalloc::config::load_scenario("config/scenarios/scirep-case1.yaml");

#include "trustalloc/config/config_error.hpp"
#include "trustalloc/core/scenario.hpp"

#include <string>

namespace trustalloc::config {

/// Reads and validates a scenario file. Throws ConfigError naming file, line, column and key.
Scenario load_scenario(const std::string& path);

/// Parses scenario text; `name` stands for the file in messages and `base_dir` resolves
/// relative task-list paths.
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir = ".");

}  // namespace trustalloc::config
