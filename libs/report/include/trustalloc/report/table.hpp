#pragma once
/// Results as fixed-width text tables for people.

#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/simulation.hpp"

#include <string>

namespace trustalloc::report {

/// One row per method, one column per metric: "median / mean ± sd".
std::string simulation_table(const Scenario& scenario, const SimulationResult& result);

/// True capabilities, bounds and offsets at each checkpoint and at the end.
std::string convergence_table(const ConvergenceResult& result);

}  // namespace trustalloc::report
