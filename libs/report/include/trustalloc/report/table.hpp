#pragma once
/// Results as fixed-width text tables for people.

#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"

#include <string>

namespace trustalloc::report {

/// One row per method, one column per metric: "median / mean ± sd".
std::string simulation_table(const Scenario& scenario, const SimulationResult& result);

/// The same for a scenario with time: one block per metric, then human success per quarter.
std::string shift_table(const Scenario& scenario, const ShiftResult& result);

/// True capabilities, bounds and offsets at each checkpoint and at the end.
std::string convergence_table(const ConvergenceResult& result);

}  // namespace trustalloc::report
