#include "trustalloc/bench/fit.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/bound_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace trustalloc::bench {
namespace {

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

}  // namespace

nlohmann::json run_fit(const FitOptions& o) {
  const Scenario scenario = config::load_scenario(o.scenario);
  const OutcomeBins data = draw_outcomes(scenario, o.outcomes, o.bins, o.seed);
  const Bounds prior = Bounds::uninformed(scenario.dimensions);

  FitResult fit;
  const double fit_us = median_us([&] { fit = fit_bounds(data, prior); }, o.min_seconds);
  FitResult adam;
  const AdamOptions adam_options = AdamOptions::btm();
  const double adam_us = median_us([&] { adam = adam_fit(data, adam_options); }, o.min_seconds);

  return {
      {"fit_us", fit_us},       {"adam_us", adam_us},           {"fit_loss", fit.loss},
      {"adam_loss", adam.loss}, {"speedup", adam_us / fit_us},  {"adam_iterations", adam.sweeps},
      {"outcomes", o.outcomes}, {"cells", data.cells().size()}, {"bins_per_dimension", o.bins}};
}

std::string fit_text(const nlohmann::json& out) {
  const int bins = out["bins_per_dimension"].get<int>();
  std::string text =
      fmt::format("full fit of {} outcomes in {}×{} bins ({} non-empty)\n",
                  out["outcomes"].get<int>(), bins, bins, out["cells"].get<std::size_t>());
  text += fmt::format("  exact fit  {:10.1f} µs   loss {:.6f}\n", out["fit_us"].get<double>(),
                      out["fit_loss"].get<double>());
  text += fmt::format("  Adam       {:10.1f} µs   loss {:.6f}   ({} iterations)\n",
                      out["adam_us"].get<double>(), out["adam_loss"].get<double>(),
                      out["adam_iterations"].get<int>());
  text += fmt::format("  speed-up   {:10.1f}×\n", out["speedup"].get<double>());
  return text;
}

}  // namespace trustalloc::bench
