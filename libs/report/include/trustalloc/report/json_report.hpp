#pragma once
/// Results as JSON, with the keys other tooling relies on: keep them stable.

#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"

#include <nlohmann/json.hpp>

namespace trustalloc::report {

/// {"scenario", "runs", "seed", "methods": {NAME: {METRIC: {"mean","median","sd"}}}}.
/// An undefined metric (e.g. human_performance when humans got no task) is null.
nlohmann::ordered_json simulation_json(const Scenario& scenario, const SimulationResult& result);

/// A scenario with time: {"scenario", "runs", "seed", "shift_minutes", "methods": {NAME: {METRIC:
/// {"mean","median","sd"}, "human_success_by_quarter": [4 summaries], "tasks_per_agent":
/// {AGENT: summary}}}} (docs/capacity.md lists the metrics).
nlohmann::ordered_json shift_json(const Scenario& scenario, const ShiftResult& result);

/// {"trustee", "true", "bounds": [[ℓ,u] per dimension], "loss", "offset",
///  "checkpoints": [...], "trajectory": [{"tasks", "bounds", "loss"}]}.
nlohmann::ordered_json convergence_json(const ConvergenceResult& result);

/// [[ℓ_0, u_0], [ℓ_1, u_1], ...].
nlohmann::ordered_json bounds_json(const Bounds& bounds);

}  // namespace trustalloc::report
