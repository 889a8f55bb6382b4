// `trustalloc bench`: `bench fit` (the options of bench::run_fit, libs/bench, and the printing)
// and the other benches' subcommands, each registered by its own *_command.cpp.
#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/fit.hpp"

#include <memory>

namespace trustalloc::cli {

Action add_bench(CLI::App& app) {
  auto c = std::make_shared<BenchCommand<bench::FitOptions>>();
  bench::FitOptions* o = &c->bench;
  o->scenario = default_scenario("btm-convergence.yaml");
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks measured in one run");
  bench->require_subcommand(1);
  CLI::App* fit = bench->add_subcommand(
      "fit", "One full bound fit against the published Adam procedure on the same bins");
  fit->add_option("--scenario", o->scenario, "Scenario the outcomes are drawn from")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  fit->add_option("--outcomes", o->outcomes, "Outcomes in the data set")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  fit->add_option("--bins", o->bins, "Bins per dimension")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  fit->add_option("--seed", o->seed, "Seed of the data set")->capture_default_str();
  fit->add_option("--min-seconds", o->min_seconds, "Least time spent timing each method")
      ->capture_default_str();
  fit->add_flag("--json", c->json, "Print one JSON object");
  const Action others = add_bench_e2e(*bench);
  const Action scale = add_bench_scale(*bench);
  CLI::App* scale_cmd = bench->get_subcommand("scale");
  const Action negotiation = add_bench_negotiation(*bench);
  CLI::App* negotiation_cmd = bench->get_subcommand("negotiation");
  const Action soak = add_bench_soak(*bench);
  CLI::App* soak_cmd = bench->get_subcommand("soak");
  return [c, fit, others, scale, scale_cmd, negotiation, negotiation_cmd, soak, soak_cmd] {
    if (fit->parsed()) {
      const nlohmann::json out = bench::run_fit(c->bench);
      print_result(out, c->json, [&] { return bench::fit_text(out); });
      return static_cast<int>(kOk);
    }
    if (scale_cmd->parsed()) return scale();
    if (negotiation_cmd->parsed()) return negotiation();
    if (soak_cmd->parsed()) return soak();
    return others();
  };
}

}  // namespace trustalloc::cli
