#pragma once
// What the two YAML targets share: a loader may refuse an input only with a ConfigError (the
// file:line:key error users see); anything else that escapes it is a crash.

#include "trustalloc/config/config_error.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace trustalloc::fuzz {

/// Runs `load` (the loader and the checks of what it accepted). TRUSTALLOC_FUZZ_VERBOSE=1 says
/// whether an input was accepted, and why not (triage).
template <typename Load>
void expect_only_config_errors(Load&& load) {
  static const bool verbose = std::getenv("TRUSTALLOC_FUZZ_VERBOSE") != nullptr;
  try {
    load();
    if (verbose) std::fprintf(stderr, "accepted\n");
  } catch (const config::ConfigError& e) {
    if (verbose) std::fprintf(stderr, "ConfigError: %s\n", e.what());  // expected: bad input, named
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a ConfigError: %s\n", e.what());
    __builtin_trap();
  }
}

}  // namespace trustalloc::fuzz
