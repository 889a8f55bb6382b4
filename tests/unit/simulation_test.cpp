#include "builders.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/convergence.hpp"
#include "trustalloc/core/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace trustalloc;

namespace {

const MethodResult& method(const SimulationResult& r, const std::string& name) {
  for (const auto& m : r.methods) {
    if (m.name == name) return m;
  }
  throw std::out_of_range(name);
}

}  // namespace

TEST(Simulate, IsDeterministicPerSeed) {
  const Scenario s = test::make_dyad_scenario();
  const SimulationResult a = simulate(s, 3, 42);
  const SimulationResult b = simulate(s, 3, 42);
  const SimulationResult c = simulate(s, 3, 43);
  for (std::size_t m = 0; m < a.methods.size(); ++m) {
    for (int run = 0; run < 3; ++run) {
      EXPECT_EQ(a.methods[m].runs[run].total_reward, b.methods[m].runs[run].total_reward);
      EXPECT_EQ(a.methods[m].runs[run].tasks, b.methods[m].runs[run].tasks);
    }
    for (std::size_t t = 0; t < a.methods[m].first_run.size(); ++t) {
      EXPECT_EQ(a.methods[m].first_run[t].agent, b.methods[m].first_run[t].agent);
    }
  }
  EXPECT_NE(a.methods[0].runs[0].total_reward, c.methods[0].runs[0].total_reward);
}

TEST(Simulate, EveryMethodSeesTheSameTasks) {
  const SimulationResult r = simulate(test::make_dyad_scenario(), 1, 7);
  for (const auto& m : r.methods) {
    ASSERT_EQ(m.first_run.size(), r.methods[0].first_run.size());
    for (std::size_t t = 0; t < m.first_run.size(); ++t) {
      EXPECT_EQ(m.first_run[t].requirements, r.methods[0].first_run[t].requirements);
    }
  }
}

TEST(Simulate, TheOracleHasNoRegretAndNobodyHasNegativeRegret) {
  const SimulationResult r = simulate(test::make_dyad_scenario(), 5, 1);
  for (const auto& run : method(r, "oracle").runs) EXPECT_NEAR(run.regret, 0.0, 1e-9);
  for (const auto& m : r.methods) {
    for (const auto& run : m.runs) EXPECT_GE(run.regret, -1e-9) << m.name;
  }
}

TEST(Simulate, TrustWithAConvergedBeliefBeatsRandomAllocation) {
  const SimulationResult r = simulate(test::make_dyad_scenario(500), 5, 1);
  EXPECT_GT(summarize(method(r, "trust"), Metric::TeamPerformance).mean,
            summarize(method(r, "random"), Metric::TeamPerformance).mean + 10.0);
  EXPECT_LT(summarize(method(r, "trust"), Metric::Regret).mean,
            summarize(method(r, "random"), Metric::Regret).mean);
}

TEST(Simulate, ThresholdDiscardsTasksNobodyIsCapableOfAndChargesTheirCost) {
  Scenario s = test::make_dyad_scenario(300);
  const SimulationResult r = simulate(s, 1, 3);
  const MethodResult& threshold = method(r, "threshold");
  int discarded = 0;
  for (const auto& t : threshold.first_run) {
    const bool human_capable = (t.requirements.array() <= s.agents[0].capabilities.array()).all();
    const bool robot_capable = (t.requirements.array() <= s.agents[1].capabilities.array()).all();
    EXPECT_EQ(t.discarded, !human_capable && !robot_capable);
    if (t.discarded) {
      ++discarded;
      EXPECT_FALSE(t.success);
    } else if (robot_capable) {
      EXPECT_EQ(t.agent, 1u) << "both capable: the cheaper robot";
    }
  }
  EXPECT_GT(discarded, 0);
  // Discarded tasks count as tasks of the agent charged, so per-agent tasks add up.
  const auto& run = threshold.runs[0];
  EXPECT_EQ(run.tasks[0] + run.tasks[1], 300);
}

TEST(Simulate, PercentMetricsAreConsistentWithTheCounts) {
  const SimulationResult r = simulate(test::make_dyad_scenario(250), 1, 5);
  for (const auto& m : r.methods) {
    const auto& run = m.runs[0];
    const int successes = run.successes[0] + run.successes[1];
    EXPECT_NEAR(run.team_performance, 100.0 * successes / 250, 1e-9) << m.name;
    if (run.tasks[0] > 0) {
      EXPECT_NEAR(run.human_performance, 100.0 * run.successes[0] / run.tasks[0], 1e-9);
    }
  }
}

TEST(Simulate, AnUndefinedMetricIsNaNAndSkippedInSummaries) {
  Scenario s = test::make_dyad_scenario(50);
  s.agents[0].cost = LinearForm::sum(2, 10.0);  // humans are never worth it
  s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  const SimulationResult r = simulate(s, 2, 1);
  EXPECT_TRUE(std::isnan(r.methods[0].runs[0].human_performance));
  EXPECT_EQ(summarize(r.methods[0], Metric::HumanPerformance).count, 0);
  EXPECT_EQ(summarize(r.methods[0], Metric::RobotPerformance).count, 2);
}

TEST(Simulate, LearnsTheHumanBeliefOnlineWhenAsked) {
  Scenario s = test::make_dyad_scenario(500);
  s.agents[0].belief = Bounds::uninformed(2);
  s.agents[0].model = TrustModelSpec::artificial_learned(25);
  s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  const SimulationResult r = simulate(s, 1, 2);
  const Bounds& learned = r.methods[0].final_beliefs[0];
  EXPECT_LT(learned.upper[0] - learned.lower[0], 0.9);
  EXPECT_LT(learned.upper[1] - learned.lower[1], 0.9);
}

TEST(Simulate, DrawnCapabilitiesVaryPerRunInsideEachBeliefAndDecideTheOutcomes) {
  Scenario s = test::make_dyad_scenario(200);
  s.agents[0].belief = Bounds::uninformed(2);  // the human could be anywhere in [0,1]^2
  s.agents[0].capabilities = test::make_vec({1.0, 1.0});
  s.methods = {MethodSpec::of("random", MethodKind::Random),
               MethodSpec::of("oracle", MethodKind::Oracle)};
  SimulationOptions drawn;
  drawn.draw_capabilities = true;
  const SimulationResult given = simulate(s, 6, 3);
  const SimulationResult r = simulate(s, 6, 3, {}, drawn);
  EXPECT_FALSE(given.drawn_capabilities);
  EXPECT_TRUE(r.drawn_capabilities);
  EXPECT_EQ(given.first_run_capabilities[0], s.agents[0].capabilities);
  EXPECT_EQ(r.first_run_capabilities, run_capabilities(s, 3, 0, drawn));

  std::vector<Vector> humans;
  for (int run = 0; run < 6; ++run) {
    const std::vector<Vector> c = run_capabilities(s, 3, run, drawn);
    EXPECT_EQ(c, run_capabilities(s, 3, run, drawn));  // reproducible per (seed, run)
    for (std::size_t a = 0; a < c.size(); ++a) {
      const Bounds& b = s.agents[a].belief;
      for (int i = 0; i < 2; ++i) {
        EXPECT_GE(c[a][i], b.lower[i]);
        EXPECT_LE(c[a][i], b.upper[i]);
      }
    }
    for (const Vector& h : humans) EXPECT_NE(h, c[0]);
    humans.push_back(c[0]);
  }

  // At the given truth the human succeeds at nearly every task random gives her; at drawn
  // ones, not.
  double worst_given = 100, worst_drawn = 100;
  for (int run = 0; run < 6; ++run) {
    worst_given = std::min(worst_given, method(given, "random").runs[run].human_performance);
    worst_drawn = std::min(worst_drawn, method(r, "random").runs[run].human_performance);
  }
  EXPECT_GT(worst_given, 95.0);
  EXPECT_LT(worst_drawn, 80.0);
  // The same tasks either way, and the oracle knows each run's truth.
  for (std::size_t t = 0; t < 200; ++t) {
    EXPECT_EQ(method(given, "random").first_run[t].requirements,
              method(r, "random").first_run[t].requirements);
  }
  for (const auto& run : method(r, "oracle").runs) EXPECT_NEAR(run.regret, 0.0, 1e-9);
}

TEST(Simulate, WorksForLargerTeamsAndMoreDimensions) {
  Scenario s;
  s.name = "wide";
  s.dimensions = 5;
  s.tasks_per_run = 100;
  s.tasks = TaskGenerator::uniform(5);
  s.reward.success = LinearForm::sum(5, 0.2);
  s.reward.failure = LinearForm::zero(5);
  for (int a = 0; a < 12; ++a) {
    s.agents.push_back(test::make_agent(
        "a" + std::to_string(a), a % 3 ? AgentKind::Robot : AgentKind::Human,
        Vector::Constant(5, 0.3 + 0.05 * a), Bounds::uninformed(5), 0.01 * (a + 1)));
    s.agents.back().model = TrustModelSpec::artificial_learned(4);
  }
  s.methods = {MethodSpec::of("trust", MethodKind::Trust),
               MethodSpec::of("oracle", MethodKind::Oracle)};
  const SimulationResult r = simulate(s, 2, 1);
  int total = 0;
  for (int n : r.methods[0].runs[0].tasks) total += n;
  EXPECT_EQ(total, 100);
}

TEST(Converge, BoundsCloseInOnTheTruth) {
  Scenario s;
  s.dimensions = 2;
  s.tasks = TaskGenerator::uniform(2);
  s.outcome.kind = OutcomeModel::Kind::UniformBelief;
  s.outcome.beta = 1000;
  s.outcome.halfwidth = 0.01;
  s.agents.push_back(test::make_agent("t", AgentKind::Robot, test::make_vec({0.55, 0.75}),
                                      Bounds::uninformed(2), 0.1));
  s.agents[0].model = TrustModelSpec::artificial_learned(25);
  s.convergence = ConvergenceSpec{0, 800, {1, 800}};
  const ConvergenceResult r = converge(s, 800, 1);
  ASSERT_EQ(r.trajectory.size(), 800u);
  ASSERT_EQ(r.checkpoints.size(), 2u);
  EXPECT_EQ(r.checkpoints[1].bounds.lower, r.bounds.lower);
  const Vector first = bound_offset(r.checkpoints[0].bounds, r.truth);
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(first[i], 0.3) << "one outcome cannot pin dimension " << i;
    EXPECT_LT(r.offset[i], 0.12) << "dimension " << i;
  }
}

// Found by fuzzing: a wide σ in many dimensions made the whole-vector redraw almost never accept.
TEST(TaskGenerator, AWideHalfNormalInManyDimensionsStillDrawsValidTasks) {
  TaskGenerator g = TaskGenerator::half_normal(Vector::Constant(8, 100.0));
  Rng rng(1);
  double mean = 0;
  for (int t = 0; t < 2000; ++t) {
    const Vector task = g.next(rng);
    ASSERT_EQ(task.size(), 8);
    EXPECT_TRUE((task.array() >= 0).all() && (task.array() <= 1).all());
    mean += task.mean() / 2000;
  }
  EXPECT_NEAR(mean, 0.5, 0.02);  // σ ≫ 1: nearly uniform on [0, 1]
  // Narrow σ keeps its shape dimension by dimension: mean of |N(0, σ²)| truncated at 1 ≈ σ √(2/π).
  TaskGenerator narrow = TaskGenerator::half_normal(Vector::Constant(1, 0.2));
  double m = 0;
  for (int t = 0; t < 4000; ++t) m += narrow.next(rng)[0] / 4000;
  EXPECT_NEAR(m, 0.2 * std::sqrt(2.0 / M_PI), 0.01);
}

namespace trustalloc {
namespace {

// A method's mean of metric `m` over the runs of `r`.
double mean_of(const SimulationResult& r, const std::string& name, Metric m) {
  for (const auto& method : r.methods) {
    if (method.name == name) return summarize(method, m).mean;
  }
  ADD_FAILURE() << name;
  return 0.0;
}

// team-3d.yaml without trust-ucb-rollout, whose rollout takes seconds a run (Rollout.* test it).
Scenario team_3d() {
  Scenario s =
      config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/team-3d.yaml");
  s.methods.erase(std::remove_if(s.methods.begin(), s.methods.end(),
                                 [](const MethodSpec& m) { return m.name == "trust-ucb-rollout"; }),
                  s.methods.end());
  return s;
}

// The peers (docs/model.md) on the three-dimensional team: every method decides on the same
// draws, the known robot keeps its belief under every method, and greedy trust, which never
// tries a person (the issue that exploration addresses), loses less than every peer.
TEST(Peers, OnTheThreeDimensionalTeamEachDecidesAndTrustLosesLeast) {
  const Scenario s = team_3d();
  const SimulationResult r = simulate(s, 5, 1);
  auto mean = [&](const char* name, Metric m) { return mean_of(r, name, m); };
  for (const char* peer : {"beta", "logistic", "logistic-ts"}) {
    EXPECT_LT(mean("trust", Metric::Regret), mean(peer, Metric::Regret)) << peer;
    EXPECT_LT(mean(peer, Metric::Regret), mean("random", Metric::Regret)) << peer;
  }
  // Thompson sampling tries the people; the greedy rules barely do.
  EXPECT_GT(mean("logistic-ts", Metric::HumanShare), 3.0);
  EXPECT_LT(mean("logistic", Metric::HumanShare), 2.0);
  const std::size_t ts = 7;  // logistic-ts
  ASSERT_EQ(r.methods[ts].name, "logistic-ts");
  EXPECT_EQ(simulate(s, 5, 1).methods[ts].runs[4].regret, r.methods[ts].runs[4].regret)
      << "Thompson sampling is seeded";
}

// The exploring rules (docs/model.md, "Exploration"): with nothing to learn they are greedy trust
// exactly; on the three-dimensional team they try the people and lose less than greedy trust.
TEST(Exploration, CostsNothingWithNothingToLearnAndTriesThePeopleWhenThereIs) {
  Scenario known = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                         "/config/scenarios/scirep-case1.yaml");
  known.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  for (auto rule : {ExplorationRule::Thompson, ExplorationRule::Voi, ExplorationRule::BayesUcb,
                    ExplorationRule::Ids, ExplorationRule::Opportunistic}) {
    known.methods.push_back(MethodSpec::of("exploring", MethodKind::Trust));
    known.methods.back().exploration = rule;
  }
  known.methods.back().exploration_spec = known.exploration;  // with EP, read at the tasks
  known.methods.back().exploration_spec->rule = ExplorationRule::Opportunistic;
  known.methods.back().exploration_spec->binned = false;
  known.methods.back().exploration_spec->sweeps = 2;
  const SimulationResult same = simulate(known, 3, 1);
  for (int run = 0; run < 3; ++run) {
    for (int m = 1; m <= 5; ++m)
      EXPECT_EQ(same.methods[m].runs[run].total_reward, same.methods[0].runs[run].total_reward);
  }
  const Scenario team = team_3d();
  const SimulationResult r = simulate(team, 5, 1);
  auto mean = [&](const char* name, Metric m) { return mean_of(r, name, m); };
  for (const char* rule : {"trust-ts", "trust-voi", "trust-opp", "trust-ucb", "trust-ucb-known"}) {
    EXPECT_LT(mean(rule, Metric::Regret), mean("trust", Metric::Regret)) << rule;
    EXPECT_GT(mean(rule, Metric::HumanShare), 5.0) << rule << " tries the people";
  }
  // Trials where they are cheapest, on a posterior that revisits its failures: the least regret.
  EXPECT_LT(mean("trust-opp", Metric::Regret), mean("trust-voi", Metric::Regret));
  EXPECT_LT(mean("trust-opp", Metric::Regret), mean("trust-ts", Metric::Regret));
  EXPECT_LT(mean("trust-ucb", Metric::Regret), mean("trust-voi", Metric::Regret));
  // The same posterior fed every learned agent's outcome on every task: what it costs alone.
  EXPECT_LT(mean("full-information", Metric::Regret), 0.5 * mean("trust-ucb", Metric::Regret));
  const SimulationResult again = simulate(team, 2, 1);
  for (std::size_t m : {3, 4}) {
    ASSERT_EQ(r.methods[m].name, m == 3 ? "trust-opp" : "trust-ucb");
    EXPECT_EQ(again.methods[m].runs[1].regret, r.methods[m].runs[1].regret) << "deterministic";
  }
}

}  // namespace
}  // namespace trustalloc
