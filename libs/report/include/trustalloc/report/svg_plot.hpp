#pragma once
/// Figures as standalone SVG documents (no plotting library needed to view them).

#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"

#include <string>
#include <utility>
#include <vector>

namespace trustalloc::report {

/// Allocation map (Figure 2 of [AIHRI]): every task of run 0 of `method` at its requirements
/// (first two dimensions), coloured by assignee, filled circle for success, cross for failure,
/// hollow square for a discarded task; the agents' true capabilities are marked. One panel.
std::string allocation_map_svg(const Scenario& scenario, const MethodResult& method);

/// Several allocation maps side by side, one panel per method.
std::string allocation_maps_svg(const Scenario& scenario, const SimulationResult& result);

/// Each method's cumulative regret over the tasks of a run: the mean over the runs as a line, one
/// standard deviation either side as a band, in the method's colour. The axis reaches the largest
/// mean + sd of the methods other than `random`; a method past it is cut at the frame and marked
/// "(off scale)" in the legend.
std::string regret_svg(const SimulationResult& result);

/// `simulate --plot`: the allocation maps above the regret over time.
std::string simulation_svg(const Scenario& scenario, const SimulationResult& result);

/// Bound convergence (Figure 1 of [AIHRI]): per dimension, ℓ and u against the number of
/// observed tasks (log-scaled axis), with the true capability as a dashed line.
std::string convergence_svg(const ConvergenceResult& result);

/// Capacity over a shift (docs/capacity.md), for run 0 of two methods side by side (`blind`, then
/// `aware`, by name): per person, workload U and fatigue F (true, solid) and the method's F̂
/// (dashed) against the minute of the shift; below, the people's success rate per quarter.
/// Throws std::invalid_argument when a name is not one of `result`'s methods.
std::string capacity_svg(const Scenario& scenario, const ShiftResult& result,
                         const std::string& blind, const std::string& aware);

/// One line of a log–log plot.
struct PlotSeries {
  std::string name;  ///< its legend label
  std::vector<std::pair<double, double>>
      points;           ///< (x, y); a point with x or y ≤ 0 (or not finite) is left out
  bool dashed = false;  ///< a reference line rather than measurements: dashed, no markers
};

/// A line plot whose axes are both log10-scaled.
struct LogLogPlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;  ///< drawn in order, coloured by position
};

/// The plot as a standalone SVG document: each axis runs from the step of 1, 2 or 5 × 10^k at or
/// below the data to the one at or above it, ticked at every such step when it spans at most two
/// decades, at powers of ten otherwise.
std::string log_log_svg(const LogLogPlot& plot);

}  // namespace trustalloc::report
