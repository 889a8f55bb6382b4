// Google Benchmark of the core's hot paths. Run: build/bin/core_bench (see docs/benchmarks.md).
#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/bound_fit.hpp"
#include "trustalloc/core/outcome_model.hpp"
#include "trustalloc/core/task_generator.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <benchmark/benchmark.h>

#include <vector>

using namespace trustalloc;

namespace {

Vector point(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

// The [BTM] data: a trustee at ≈ (0.55, 0.75), uniform tasks, β = 1000 on ±0.01.
struct BtmStream {
  OutcomeModel model{OutcomeModel::Kind::UniformBelief, 0.02, 1000.0, 0.01};
  Vector truth = point(0.55, 0.75);
  TaskGenerator tasks = TaskGenerator::uniform(2);
  Rng rng{1};
  std::pair<Vector, bool> next() {
    Vector task = tasks.next(rng);
    const bool success = model.succeeds(truth, task, rng.uniform());
    return {std::move(task), success};
  }
};

OutcomeBins btm_bins(int outcomes, int bins) {
  BtmStream stream;
  OutcomeBins data(2, bins);
  for (int t = 0; t < outcomes; ++t) {
    auto [task, success] = stream.next();
    data.add(task, success);
  }
  return data;
}

void BM_TrustStep(benchmark::State& state) {
  const Bounds b{point(0.3, 0.5), point(0.6, 0.9)};
  Vector task = point(0.45, 0.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(task);
    benchmark::DoNotOptimize(trust_step(b, task));
  }
}
BENCHMARK(BM_TrustStep);

void BM_TrustLogistic(benchmark::State& state) {
  const Bounds b{point(0.3, 0.5), point(0.6, 0.9)};
  Vector task = point(0.45, 0.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(task);
    benchmark::DoNotOptimize(trust_logistic(b, task, 50.0));
  }
}
BENCHMARK(BM_TrustLogistic);

void BM_TrustNatural(benchmark::State& state) {
  const Bounds b{point(0.3, 0.5), point(0.6, 0.9)};
  const NaturalTrustParams p{point(20, 20), point(1.5, 2.0), 10};
  Vector task = point(0.45, 0.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(task);
    benchmark::DoNotOptimize(trust_natural(b, task, p));
  }
}
BENCHMARK(BM_TrustNatural);

// One decision: step trust and E for every agent, then the allocation rule.
void BM_AllocationDecision(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Rng rng(3);
  std::vector<Bounds> beliefs;
  std::vector<double> cost_scale;
  std::vector<Candidate> candidates(n);
  for (std::size_t a = 0; a < n; ++a) {
    const double l0 = 0.5 * rng.uniform(), l1 = 0.5 * rng.uniform();
    beliefs.push_back({point(l0, l1), point(l0 + 0.3, l1 + 0.3)});
    cost_scale.push_back(0.1 + 0.2 * rng.uniform());
    candidates[a].kind = a % 2 ? AgentKind::Robot : AgentKind::Human;
  }
  TaskGenerator tasks = TaskGenerator::uniform(2);
  std::vector<Vector> stream;
  for (int t = 0; t < 1024; ++t) stream.push_back(tasks.next(rng));
  std::size_t t = 0;
  for (auto _ : state) {
    const Vector& task = stream[t++ & 1023];
    const double rs = 0.5 * task.sum();
    for (std::size_t a = 0; a < n; ++a) {
      candidates[a].expected_reward =
          expected_total_reward(trust_step(beliefs[a], task), rs, 0.0, cost_scale[a] * task.sum());
    }
    benchmark::DoNotOptimize(allocate(candidates, 0.0));
  }
}
BENCHMARK(BM_AllocationDecision)->Arg(2)->Arg(10)->Arg(100);

// One new outcome on top of a history of N, learned with `spec`. The history grows by one per
// iteration, so N is a floor.
void measure_incremental(benchmark::State& state, const TrustModelSpec& spec) {
  BtmStream stream;
  TrusteeModel model(Bounds::uninformed(2), spec);
  for (int t = 0; t < state.range(0); ++t) {
    auto [task, success] = stream.next();
    model.observe(task, success);
  }
  for (auto _ : state) {
    state.PauseTiming();
    auto [task, success] = stream.next();
    state.ResumeTiming();
    model.observe(task, success);
    benchmark::DoNotOptimize(model.bounds());  // the Fit rule refits when the belief is read
  }
  state.counters["cells"] = static_cast<double>(model.bins()->cells().size());
}

// The exact fit: bin the outcome and refit (from the initial belief, when it is read). Its cost
// depends on the non-empty cells, not on N.
void BM_IncrementalUpdate(benchmark::State& state) {
  measure_incremental(state, TrustModelSpec::artificial_learned(25));
}
BENCHMARK(BM_IncrementalUpdate)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The published procedure after one new outcome ([ATTA]: Adam, warm, up to 2200 iterations).
void BM_IncrementalUpdateAdam(benchmark::State& state) {
  TrustModelSpec spec = TrustModelSpec::artificial_learned(25);
  spec.update = UpdateRule::Adam;
  measure_incremental(state, spec);
}
BENCHMARK(BM_IncrementalUpdateAdam)->Arg(1000)->Unit(benchmark::kMicrosecond)->Iterations(20);

// A full fit of 800 outcomes in 25 × 25 bins from the prior: exact fit vs the Adam baseline.
void BM_FullFitExact(benchmark::State& state) {
  const OutcomeBins data = btm_bins(800, 25);
  FitResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = fit_bounds(data, Bounds::uninformed(2)));
  state.counters["loss"] = r.loss;
}
BENCHMARK(BM_FullFitExact)->Unit(benchmark::kMicrosecond);

void BM_FullFitAdam(benchmark::State& state) {
  const OutcomeBins data = btm_bins(800, 25);
  FitResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = adam_fit(data, AdamOptions::btm()));
  state.counters["loss"] = r.loss;
}
BENCHMARK(BM_FullFitAdam)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
