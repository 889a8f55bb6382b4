// Google Benchmark of the core's hot paths. Run: build/bin/core_bench (see docs/benchmarks.md).
#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/bound_fit.hpp"
#include "trustalloc/core/capability_ep.hpp"
#include "trustalloc/core/exploration.hpp"
#include "trustalloc/core/outcome_model.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/core/task_generator.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <benchmark/benchmark.h>

#include <string>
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

// A team-3d-like team of n agents in 3 dimensions (docs/model.md, "Peers"): every other agent a
// person learned from [0,1]^3, every fourth a robot learned too, the other robots known within
// ±0.01; rewards and costs in team-3d's ratios; uniform tasks.
Scenario exploring_team(int n) {
  Scenario s;
  s.dimensions = 3;
  s.tasks_per_run = 1 << 30;  // the tasks left never run out while the benchmark runs
  s.tasks = TaskGenerator::uniform(3);
  s.reward.success = LinearForm::sum(3, 1.0 / 3.0);
  s.reward.failure = LinearForm::zero(3);
  Rng rng(11);
  for (int a = 0; a < n; ++a) {
    AgentSpec agent;
    agent.id = "agent" + std::to_string(a);
    agent.kind = a % 2 == 0 ? AgentKind::Human : AgentKind::Robot;
    agent.capabilities = Vector(3);
    for (int i = 0; i < 3; ++i) agent.capabilities[i] = 0.3 + 0.6 * rng.uniform();
    const bool learned = agent.kind == AgentKind::Human || a % 4 == 1;
    const Vector narrow = Vector::Constant(3, 0.01);
    agent.belief = learned ? Bounds::uninformed(3)
                           : Bounds{agent.capabilities - narrow, agent.capabilities + narrow};
    agent.model = learned ? TrustModelSpec::artificial_learned(25) : TrustModelSpec{};
    agent.cost = LinearForm::sum(3, agent.kind == AgentKind::Human ? 2.0 / 9.0 : 1.0 / 12.0);
    s.agents.push_back(std::move(agent));
  }
  return s;
}

// The rules as the shipped scenarios run them (config/scenarios/team-3d.yaml).
ExplorationSpec exploring_rule(int which) {
  ExplorationSpec x;
  x.binned = false;
  x.sweeps = 2;
  switch (which) {
    case 1:
      x.rule = ExplorationRule::Thompson;
      x.binned = true;
      x.sweeps = 0;
      break;
    case 2:  // trust-ucb-known
      x.rule = ExplorationRule::BayesUcb;
      x.known_predictive = true;
      break;
    case 3:  // trust-opp
      x.rule = ExplorationRule::Opportunistic;
      break;
    case 4:
      x.rule = ExplorationRule::Voi;
      break;
    case 5:
      x.rule = ExplorationRule::Ids;
      break;
    default:
      x.rule = ExplorationRule::None;
  }
  return x;
}

const char* const kRuleNames[] = {
    "greedy", "thompson", "bayes-ucb-known", "opportunistic", "value-of-information", "ids"};

// One task of a team exploring as simulate's trust methods and the coordinator do: every agent's
// E under today's beliefs, the rule's adjustment, the allocation, then the chosen agent's outcome
// learned by its belief and its posterior; after a warm-up of 200 tasks.
void BM_ExploringTask(benchmark::State& state) {
  const int n = static_cast<int>(state.range(1));
  const Scenario scenario = exploring_team(n);
  const ExplorationSpec spec = exploring_rule(static_cast<int>(state.range(0)));
  state.SetLabel(kRuleNames[state.range(0)]);
  std::vector<TrusteeModel> models;
  for (const AgentSpec& a : scenario.agents) models.emplace_back(a.belief, a.model);
  std::vector<Candidate> candidates(n);
  for (int a = 0; a < n; ++a) candidates[a].kind = scenario.agents[a].kind;
  Explorer explorer(scenario, spec, 5);
  const bool explores = spec.rule != ExplorationRule::None;
  std::vector<double> e(n);
  TaskGenerator tasks = scenario.tasks;
  Rng rng(7);
  auto trust = [&](std::size_t a, const Vector& x) { return models[a].trust(x); };
  auto task = [&](const Vector& x, double draw) {
    expected_rewards(scenario, models, x, e);
    if (explores) explorer.adjust(x, e, trust);
    for (int a = 0; a < n; ++a) candidates[a].expected_reward = e[a];
    const std::size_t chosen = allocate(candidates, scenario.tolerance).agent;
    explorer.decided();
    const bool success = scenario.outcome.succeeds(scenario.agents[chosen].capabilities, x, draw);
    models[chosen].observe(x, success);
    if (explores) explorer.observe(chosen, x, success);
    return chosen;
  };
  for (int t = 0; t < 200; ++t) {
    const Vector x = tasks.next(rng);
    task(x, rng.uniform());
  }
  std::vector<Vector> stream;
  std::vector<double> draws;
  for (int t = 0; t < 1024; ++t) {
    stream.push_back(tasks.next(rng));
    draws.push_back(rng.uniform());
  }
  std::size_t t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(task(stream[t & 1023], draws[t & 1023]));
    ++t;
  }
}
BENCHMARK(BM_ExploringTask)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {4, 20, 100}})
    ->Unit(benchmark::kMicrosecond);

// One outcome learned by a person's posterior (team-3d's ann, 3 dimensions × 50 cells, uniform
// tasks, about 4 in 5 of them failures) after a history of N: by the one-pass update
// (`sweeps` 0), or by EP with 2 sweeps over the latest `window` failures (0: all of them, so the
// cost grows with the history).
void BM_ExplorerObserve(benchmark::State& state) {
  const int sweeps = static_cast<int>(state.range(0));
  CapabilityPosterior p(Bounds::uninformed(3), 0, 50, 0.02);
  CapabilityEp ep(p, static_cast<int>(state.range(2)));
  Vector truth(3);
  truth << 0.55, 0.75, 0.50;
  TaskGenerator tasks = TaskGenerator::uniform(3);
  Rng rng(13);
  auto learn = [&](const Vector& x, bool success) {
    if (sweeps == 0) {
      p.observe(x, success);
    } else {
      ep.observe(x, success, p, sweeps);
    }
  };
  for (int k = 0; k < state.range(1); ++k) {
    const Vector x = tasks.next(rng);
    learn(x, rng.uniform() < p.likelihood(truth, x));
  }
  for (auto _ : state) {
    state.PauseTiming();
    const Vector x = tasks.next(rng);
    const bool success = rng.uniform() < p.likelihood(truth, x);
    state.ResumeTiming();
    learn(x, success);
  }
  state.counters["revisited"] = static_cast<double>(ep.revisited());
}
BENCHMARK(BM_ExplorerObserve)
    ->Args({0, 1000, 0})
    ->Args({2, 100, 0})
    ->Args({2, 1000, 0})
    ->Args({2, 1000, 256})
    ->Args({2, 10000, 256})
    ->Args({2, 10000, 64})
    ->Iterations(200)  // the history grows by one per iteration: N is a floor
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
