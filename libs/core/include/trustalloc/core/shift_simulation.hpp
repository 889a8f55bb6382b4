#pragma once
/// Offline experiments with time (Scenario::time, docs/capacity.md): tasks arrive over a shift,
/// take time, wait in each agent's FIFO queue (and are missed past max_wait), and people tire.
/// Every method sees the same arrivals, tasks, outcome draws, durations and people in a run.
///
/// Usage:
///   ShiftResult r = simulate_shift(scenario, /*runs=*/10, /*seed=*/1);
///   Summary reward = summarize(r.methods[0], ShiftMetric::TotalReward);

#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/core/statistics.hpp"

#include <array>
#include <string>
#include <vector>

namespace trustalloc {

/// One method's metrics in one run; percentages in [0, 100], NaN when undefined.
struct ShiftMetrics {
  double total_reward = 0;      ///< earned, absolute (a missed task earns r_f − c)
  double regret = 0;            ///< the (first) oracle's total reward minus this (NaN: no oracle)
  int tasks = 0;                ///< tasks that arrived
  int missed = 0;               ///< of which waited past max_wait
  double team_performance = 0;  ///< successes / tasks
  double human_share = 0;       ///< tasks executed by humans / tasks
  /// Human successes / human tasks started in each quarter of the shift.
  std::array<double, 4> human_success_by_quarter{};
  double utilisation_at_start = 0;     ///< humans' mean workload U when a task starts
  double fatigue_rmse = 0;             ///< of F̂ at the start of humans' tasks (capacity methods)
  double detection_minutes = 0;        ///< from a person's F reaching tired_at to F̂ doing so
  double belief_offset = 0;            ///< humans' mean λ − belief centre at belief_offset_at
  double belief_offset_raw = 0;        ///< the same for a learner fed the raw outcomes
  std::vector<int> tasks_per_agent;    ///< assigned to each agent (executed or missed)
  std::vector<std::size_t> assignees;  ///< who each task went to, in arrival order
};

/// The metrics reported for every method, in this order.
enum class ShiftMetric {
  TotalReward,
  Regret,
  Missed,
  TeamPerformance,
  HumanShare,
  UtilisationAtStart,
  FatigueRmse,
  DetectionMinutes,
  BeliefOffset,
  BeliefOffsetRaw,
};
inline constexpr ShiftMetric kShiftMetrics[] = {
    ShiftMetric::TotalReward,     ShiftMetric::Regret,           ShiftMetric::Missed,
    ShiftMetric::TeamPerformance, ShiftMetric::HumanShare,       ShiftMetric::UtilisationAtStart,
    ShiftMetric::FatigueRmse,     ShiftMetric::DetectionMinutes, ShiftMetric::BeliefOffset,
    ShiftMetric::BeliefOffsetRaw};
/// The metric's JSON key, e.g. "total_reward".
const char* metric_key(ShiftMetric metric);
/// The metric's value in one run.
double metric_value(const ShiftMetrics& run, ShiftMetric metric);

/// A person's capacity when a task starts or ends, for plots.
struct CapacityPoint {
  double minute = 0;
  double u = 0, f = 0;  ///< the truth
  double f_hat = 0;     ///< the method's estimate (NaN: it has none)
};

/// A method over all runs.
struct ShiftMethodResult {
  std::string name;
  MethodKind kind = MethodKind::Trust;
  std::vector<ShiftMetrics> runs;
  /// Run 0: per agent (empty for robots), its capacity at each task start and end.
  std::vector<std::vector<CapacityPoint>> first_run_trace;
};

/// Summary of one metric over the runs of a method.
Summary summarize(const ShiftMethodResult& method, ShiftMetric metric);
/// Human success per quarter of the shift, over the runs (NaN runs left out).
Summary summarize_quarter(const ShiftMethodResult& method, int quarter);

/// What every method of a run shares: the tasks with their arrival times, and the people.
struct ShiftInputs {
  std::vector<Vector> tasks;
  std::vector<double> arrivals;      ///< minutes, increasing
  std::vector<PersonTraits> people;  ///< per agent (robots: unused)
};
/// The inputs of run `run` (from 0) of `scenario` (which has a time block) for `seed`; run 0 is
/// what a team runs.
ShiftInputs draw_shift_inputs(const Scenario& scenario, int run, std::uint64_t seed);
/// The duration draw z ~ N(0, 1) of task `task` of that run (QueuedTask::duration_draw).
double shift_duration_draw(std::uint64_t seed, int run, std::uint64_t task);
/// The seed of agent `agent`'s capacity filter in that run (the `capacity` method's).
std::uint64_t shift_filter_seed(std::uint64_t seed, int run, std::size_t agent);
/// The seed of agent `agent`'s self-reports in that run.
std::uint64_t shift_report_seed(std::uint64_t seed, int run, std::size_t agent);

/// All methods of a scenario with time.
struct ShiftResult {
  int runs = 0;
  std::uint64_t seed = 0;
  std::vector<ShiftMethodResult> methods;  ///< in the scenario's order
};

/// Runs every method of `scenario` (which has a time block) `runs` times.
ShiftResult simulate_shift(const Scenario& scenario, int runs, std::uint64_t seed,
                           const ProgressFn& progress = {});

}  // namespace trustalloc
