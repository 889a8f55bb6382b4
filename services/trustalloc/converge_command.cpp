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

struct ConvergeOptions {
  std::string scenario;
  std::optional<int> tasks;
  std::optional<std::uint64_t> seed;
  bool json = false;
  std::string plot;
};

int run_converge(const ConvergeOptions& o) {
  const Scenario scenario = config::load_scenario(o.scenario);
  const int tasks = o.tasks.value_or(scenario.convergence ? scenario.convergence->tasks : 800);
  const ConvergenceResult result = converge(scenario, tasks, o.seed.value_or(scenario.seed));
  if (!o.plot.empty()) report::write_file(o.plot, report::convergence_svg(result));
  if (o.json) {
    std::cout << report::convergence_json(result).dump(2) << "\n";
  } else {
    std::cout << report::convergence_table(result);
    if (!o.plot.empty()) std::cout << "\nconvergence plot written to " << o.plot << "\n";
  }
  return kOk;
}

}  // namespace

Action add_converge(CLI::App& app) {
  auto o = std::make_shared<ConvergeOptions>();
  CLI::App* cmd =
      app.add_subcommand("converge", "Learn one trustee's capability bounds from observed tasks");
  cmd->add_option("--scenario", o->scenario, "Scenario YAML file with a convergence section")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--tasks", o->tasks, "Observed tasks (default: the scenario's)")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", o->seed, "Seed (default: the scenario's)");
  cmd->add_flag("--json", o->json, "Print one JSON object instead of a table");
  cmd->add_option("--plot", o->plot, "Write the bounds against tasks to this SVG file");
  return [o] { return run_converge(*o); };
}

}  // namespace trustalloc::cli
