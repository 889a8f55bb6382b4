#pragma once
/// Offline experiments: every method sees the same tasks and the same outcome draws in a run.
///
/// Usage:
///   SimulationResult r = simulate(scenario, /*runs=*/10, /*seed=*/1);
///   for (auto& m : r.methods) summarize(metric_values(m, Metric::TeamPerformance));

#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/statistics.hpp"

#include <functional>

namespace trustalloc {

/// One task of a run, as a method allocated it.
struct TaskRecord {
  Vector requirements;     ///< λ̄
  std::size_t agent = 0;   ///< who executed it, or who was charged for it when discarded
  bool success = false;    ///< the outcome
  bool discarded = false;  ///< the threshold baseline found nobody capable
};

/// Metrics of one method in one run; percentages in [0, 100], NaN when undefined.
struct RunMetrics {
  double team_performance = 0;   ///< successes / tasks
  double team_total_reward = 0;  ///< earned / maximum earnable for the allocation
  double human_performance = 0;  ///< human successes / tasks given or discarded onto humans
  double robot_performance = 0;  ///< same for robots
  double human_share = 0;        ///< tasks executed by humans / tasks
  double total_reward = 0;       ///< earned, absolute
  double regret = 0;             ///< Σ (best true E − true E of the choice), absolute
  std::vector<int> tasks;        ///< per agent: tasks given or discarded onto it
  std::vector<int> successes;    ///< per agent: successes
  std::vector<double> cumulative_regret;  ///< regret after each task (the last is `regret`)
};

/// The metrics reported for every method, in this order.
enum class Metric {
  TeamPerformance,
  TeamTotalReward,
  HumanPerformance,
  RobotPerformance,
  HumanShare,
  TotalReward,
  Regret
};
/// All metrics, for iteration.
inline constexpr Metric kMetrics[] = {Metric::TeamPerformance,
                                      Metric::TeamTotalReward,
                                      Metric::HumanPerformance,
                                      Metric::RobotPerformance,
                                      Metric::HumanShare,
                                      Metric::TotalReward,
                                      Metric::Regret};
/// The metric's JSON key, e.g. "team_performance".
const char* metric_key(Metric metric);
/// The metric's value in one run.
double metric_value(const RunMetrics& run, Metric metric);

/// A method over all runs.
struct MethodResult {
  std::string name;                     ///< the method's name
  MethodKind kind = MethodKind::Trust;  ///< its rule
  std::vector<RunMetrics> runs;         ///< one per run
  std::vector<TaskRecord> first_run;    ///< the allocation of run 0, for plots
  std::vector<Bounds> final_beliefs;    ///< per agent, the belief at the end of run 0 (Trust)
};

/// Summary of one metric over the runs of a method.
Summary summarize(const MethodResult& method, Metric metric);

/// All methods of a scenario.
struct SimulationResult {
  int runs = 0;                       ///< runs made
  std::uint64_t seed = 0;             ///< the seed used
  std::vector<MethodResult> methods;  ///< in the scenario's order
  bool drawn_capabilities = false;    ///< SimulationOptions::draw_capabilities
  /// Per agent, its true capabilities in run 0 (the scenario's, or run 0's draw).
  std::vector<Vector> first_run_capabilities;
};

/// How `simulate` sets the agents' hidden capabilities.
struct SimulationOptions {
  /// Each run draws every agent's true capabilities uniformly inside its belief's initial
  /// bounds, from its own stream of (seed, run), so that the methods are compared over the
  /// teammates their beliefs allow (the average a Bayesian allocator is built to minimise)
  /// instead of at the one truth the file gives. The threshold baseline's guess is the drawn
  /// truth (plus its offsets) unless the file gave the agent threshold_capabilities of its own.
  /// Tasks and outcome draws are the same as without it.
  bool draw_capabilities = false;
};

/// Run r's true capabilities of every agent under `options` (the scenario's when nothing is
/// drawn).
std::vector<Vector> run_capabilities(const Scenario& scenario, std::uint64_t seed, int run,
                                     const SimulationOptions& options);

/// The seed of run `run`'s task stream: TaskGenerator::next with Rng(task_stream_seed(...)).
std::uint64_t task_stream_seed(std::uint64_t seed, int run);
/// The seed of an exploring rule's draws in run `run` (Explorer): the team's coordinator
/// explores on the simulator's draws of run 0.
std::uint64_t exploration_seed(std::uint64_t seed, int run);
/// The uniform draw in [0,1) that decides the outcome of the `index`-th task of run `run`,
/// whoever executes it: a simulated trust-agent draws the same outcome as `simulate`.
double outcome_draw(std::uint64_t seed, int run, std::uint64_t index);

/// Called after each finished run with (runs done, runs in all).
using ProgressFn = std::function<void(int, int)>;

/// Runs every method of `scenario` `runs` times. Run r draws its tasks and outcomes from
/// sub-seeds of (seed, r), shared by all methods.
SimulationResult simulate(const Scenario& scenario, int runs, std::uint64_t seed,
                          const ProgressFn& progress = {}, const SimulationOptions& options = {});

/// Expected total reward of every agent on a task under the allocator's beliefs (`models`) —
/// the quantity the Trust method and every trust-agent's preference are built from.
void expected_rewards(const Scenario& scenario, const std::vector<TrusteeModel>& models,
                      const Vector& requirements, std::vector<double>& out);

}  // namespace trustalloc
