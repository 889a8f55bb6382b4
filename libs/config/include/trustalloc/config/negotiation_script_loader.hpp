#pragma once
/// YAML negotiation scripts (`trustalloc negotiate --script FILE`) into validated core scripts.
/// The format is documented in docs/negotiation.md; every key is checked, unknown keys are errors.

#include "trustalloc/config/config_error.hpp"
#include "trustalloc/core/negotiation_script.hpp"

#include <string>

namespace trustalloc::config {

/// Reads and validates a script file. Throws ConfigError naming file, line, column and key.
negotiation::Script load_negotiation_script(const std::string& path);
/// Parses script text; `name` stands for the file in messages.
negotiation::Script parse_negotiation_script(const std::string& text, const std::string& name);

}  // namespace trustalloc::config
