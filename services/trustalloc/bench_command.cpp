#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/bound_fit.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

namespace trustalloc::cli {
namespace {

struct BenchFitOptions {
  std::string scenario = default_scenario("btm-convergence.yaml");
  int outcomes = 800;
  int bins = 25;
  std::uint64_t seed = 1;
  double min_seconds = 0.5;
  bool json = false;
};

// Median wall time of `fn` in microseconds over repetitions lasting at least `min_seconds`
// (and at least 3 repetitions).
template <typename Fn>
double median_us(Fn&& fn, double min_seconds) {
  using clock = std::chrono::steady_clock;
  std::vector<double> samples;
  const auto start = clock::now();
  while (samples.size() < 3 ||
         std::chrono::duration<double>(clock::now() - start).count() < min_seconds) {
    const auto t0 = clock::now();
    fn();
    samples.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

// The data set of `bench fit`: outcomes of the scenario's convergence trustee, binned.
OutcomeBins draw_outcomes(const Scenario& scenario, int outcomes, int bins, std::uint64_t seed) {
  const std::size_t index = scenario.convergence ? scenario.convergence->trustee : 0;
  const AgentSpec& agent = scenario.agents.at(index);
  TaskGenerator generator = scenario.tasks;
  Rng task_rng(Rng::derive(seed, 0));
  Rng outcome_rng(Rng::derive(seed, 1));
  OutcomeBins data(scenario.dimensions, bins);
  for (int t = 0; t < outcomes; ++t) {
    const Vector task = generator.next(task_rng);
    data.add(task, scenario.outcome.succeeds(agent.capabilities, task, outcome_rng.uniform()));
  }
  return data;
}

int run_bench_fit(const BenchFitOptions& o) {
  const Scenario scenario = config::load_scenario(o.scenario);
  const OutcomeBins data = draw_outcomes(scenario, o.outcomes, o.bins, o.seed);
  const Bounds prior = Bounds::uninformed(scenario.dimensions);

  FitResult fit;
  const double fit_us = median_us([&] { fit = fit_bounds(data, prior); }, o.min_seconds);
  FitResult adam;
  const AdamOptions adam_options = AdamOptions::btm();
  const double adam_us = median_us([&] { adam = adam_fit(data, adam_options); }, o.min_seconds);

  const nlohmann::json out = {
      {"fit_us", fit_us},       {"adam_us", adam_us},           {"fit_loss", fit.loss},
      {"adam_loss", adam.loss}, {"speedup", adam_us / fit_us},  {"adam_iterations", adam.sweeps},
      {"outcomes", o.outcomes}, {"cells", data.cells().size()}, {"bins_per_dimension", o.bins}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("full fit of %d outcomes in %d×%d bins (%zu non-empty)\n", o.outcomes, o.bins,
                o.bins, data.cells().size());
    std::printf("  exact fit  %10.1f µs   loss %.6f\n", fit_us, fit.loss);
    std::printf("  Adam       %10.1f µs   loss %.6f   (%d iterations)\n", adam_us, adam.loss,
                adam.sweeps);
    std::printf("  speed-up   %10.1f×\n", adam_us / fit_us);
  }
  return kOk;
}

}  // namespace

Action add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchFitOptions>();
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
  fit->add_flag("--json", o->json, "Print one JSON object");
  const Action others = add_bench_e2e(*bench);
  const Action scale = add_bench_scale(*bench);
  CLI::App* scale_cmd = bench->get_subcommand("scale");
  const Action negotiation = add_bench_negotiation(*bench);
  CLI::App* negotiation_cmd = bench->get_subcommand("negotiation");
  return [o, fit, others, scale, scale_cmd, negotiation, negotiation_cmd] {
    if (fit->parsed()) return run_bench_fit(*o);
    if (scale_cmd->parsed()) return scale();
    if (negotiation_cmd->parsed()) return negotiation();
    return others();
  };
}

}  // namespace trustalloc::cli
