#pragma once
/// Figures as standalone SVG documents (no plotting library needed to view them).

#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/simulation.hpp"

#include <string>

namespace trustalloc::report {

/// Allocation map (Figure 2 of [AIHRI]): every task of run 0 of `method` at its requirements
/// (first two dimensions), coloured by assignee, filled circle for success, cross for failure,
/// hollow square for a discarded task; the agents' true capabilities are marked. One panel.
std::string allocation_map_svg(const Scenario& scenario, const MethodResult& method);

/// Several allocation maps side by side, one panel per method.
std::string allocation_maps_svg(const Scenario& scenario, const SimulationResult& result);

/// Bound convergence (Figure 1 of [AIHRI]): per dimension, ℓ and u against the number of
/// observed tasks (log-scaled axis), with the true capability as a dashed line.
std::string convergence_svg(const ConvergenceResult& result);

}  // namespace trustalloc::report
