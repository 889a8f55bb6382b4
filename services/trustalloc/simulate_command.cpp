#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/report/json_report.hpp"
#include "trustalloc/report/svg_plot.hpp"
#include "trustalloc/report/table.hpp"
#include "trustalloc/report/write_file.hpp"

#include <iostream>
#include <memory>
#include <optional>

namespace trustalloc::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::optional<int> runs;
  std::optional<std::uint64_t> seed;
  bool json = false;
  std::string plot;
  std::string plot_capacity;
  bool draw_capabilities = false;
};

// The methods the capacity plot compares: the first capacity-blind trust method and the first
// that estimates capacity (the per-person filter preferred).
std::optional<std::pair<std::string, std::string>> plotted_pair(const Scenario& scenario) {
  std::optional<std::string> blind, aware, any_aware;
  for (const auto& m : scenario.methods) {
    if (!blind && m.kind == MethodKind::Trust) blind = m.name;
    if (!aware && m.kind == MethodKind::Capacity) aware = m.name;
    if (!any_aware && estimates_capacity(m.kind)) any_aware = m.name;
  }
  if (!aware) aware = any_aware;
  if (!blind || !aware) return std::nullopt;
  return std::pair{*blind, *aware};
}

// A scenario with time: tasks take time, people tire (docs/capacity.md).
int run_shift(const Scenario& scenario, int runs, std::uint64_t seed, const SimulateOptions& o) {
  if (!o.plot.empty()) {
    std::cerr << "simulate: --plot draws allocation maps of scenarios without time\n";
    return kBadInput;
  }
  const auto pair = plotted_pair(scenario);
  if (!o.plot_capacity.empty() && !pair) {
    std::cerr << "simulate: --plot-capacity needs a trust method and a capacity method\n";
    return kBadInput;
  }
  ShiftResult result;
  {
    Progress progress("simulate: run");
    result = simulate_shift(scenario, runs, seed,
                            [&](int done, int total) { progress.update(done, total); });
  }
  if (!o.plot_capacity.empty()) {
    report::write_file(o.plot_capacity,
                       report::capacity_svg(scenario, result, pair->first, pair->second));
  }
  if (o.json) {
    std::cout << report::shift_json(scenario, result).dump(2) << "\n";
  } else {
    std::cout << report::shift_table(scenario, result);
  }
  return kOk;
}

int run_simulate(const SimulateOptions& o) {
  const Scenario scenario = config::load_finite_scenario(o.scenario, "simulate");
  const int runs = o.runs.value_or(scenario.runs);
  const std::uint64_t seed = o.seed.value_or(scenario.seed);
  if (scenario.time) {
    if (o.draw_capabilities) {
      std::cerr << "simulate: --draw-capabilities is for scenarios without time\n";
      return kBadInput;
    }
    return run_shift(scenario, runs, seed, o);
  }
  SimulationResult result;
  {
    Progress progress("simulate: run");
    SimulationOptions options;
    options.draw_capabilities = o.draw_capabilities;
    result = simulate(
        scenario, runs, seed, [&](int done, int total) { progress.update(done, total); }, options);
  }
  if (!o.plot.empty()) {
    Scenario shown = scenario;  // the map marks run 1's true capabilities
    for (std::size_t a = 0; a < shown.agents.size(); ++a)
      shown.agents[a].capabilities = result.first_run_capabilities[a];
    report::write_file(o.plot, report::simulation_svg(shown, result));
  }
  if (o.json) {
    std::cout << report::simulation_json(scenario, result).dump(2) << "\n";
  } else {
    std::cout << report::simulation_table(scenario, result);
    if (!o.plot.empty())
      std::cout << "\nallocation map and regret over time written to " << o.plot << "\n";
  }
  return kOk;
}

}  // namespace

Action add_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Run the scenario's allocation methods offline and compare their metrics");
  cmd->add_option("--scenario", o->scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--runs", o->runs, "Number of runs (default: the scenario's)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "Seed (default: the scenario's)");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of a table");
  cmd->add_option(
      "--plot", o->plot,
      "Write the allocation map of run 1 and each method's regret over time to this SVG file");
  cmd->add_flag("--draw-capabilities", o->draw_capabilities,
                "Draw every agent's true capabilities per run, uniformly inside its initial "
                "belief: compare the methods over the teammates the beliefs allow, not at the "
                "file's capabilities");
  cmd->add_option(
      "--plot-capacity", o->plot_capacity,
      "With time: write run 1's workload and fatigue of each person (true and "
      "estimated) and the success per quarter, capacity-blind beside capacity-aware, to "
      "this SVG file");
  return [o] { return run_simulate(*o); };
}

}  // namespace trustalloc::cli
