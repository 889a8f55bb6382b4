// Time and human capacity: the closed-form dynamics against numerical integration, the lapse
// model, fatigue-normalised evidence, the capacity filter, and the capacity-aware allocation on
// the shipped scenarios.
#include "trustalloc/core/capacity.hpp"
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/capacity_filter.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/trustee_model.hpp"
#include "trustalloc/report/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace trustalloc {
namespace {

const std::string kScenarios = std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/";

// Euler integration of dF/dt and dU/dt in small steps.
CapacityState integrate(CapacityState s, double minutes, bool busy, double iota,
                        const PersonTraits& person, const CapacityParams& p) {
  const int steps = 200000;
  const double h = minutes / steps;
  for (int i = 0; i < steps; ++i) {
    if (busy) {
      s.f += h * p.lambda_f * person.m_lambda * iota * (1.0 - s.f);
      s.u += h * (1.0 - s.u) / p.tau_u;
    } else {
      s.f -= h * p.mu_f * person.m_mu * s.f;
      s.u -= h * s.u / p.tau_u;
    }
  }
  return s;
}

TEST(Capacity, TheClosedFormIsTheIntegralOfTheDynamics) {
  const CapacityParams p;
  const PersonTraits person{1.7, 0.6, 0.0};
  const CapacityState start{0.3, 0.2};
  const CapacityState busy = after_busy(start, 37.0, 0.8, person, p);
  const CapacityState busy_numeric = integrate(start, 37.0, true, 0.8, person, p);
  EXPECT_NEAR(busy.f, busy_numeric.f, 1e-5);
  EXPECT_NEAR(busy.u, busy_numeric.u, 1e-5);
  const CapacityState idle = after_idle(busy, 15.0, person, p);
  const CapacityState idle_numeric = integrate(busy, 15.0, false, 0.0, person, p);
  EXPECT_NEAR(idle.f, idle_numeric.f, 1e-5);
  EXPECT_NEAR(idle.u, idle_numeric.u, 1e-5);
}

TEST(Capacity, TheClosedFormIsExactOverAnySplitOfAnInterval) {
  const CapacityParams p;
  const PersonTraits person{1.2, 0.9, 0.0};
  const CapacityState s{0.1, 0.4};
  const CapacityState whole = after_busy(s, 30.0, 0.7, person, p);
  const CapacityState split = after_busy(after_busy(s, 12.5, 0.7, person, p), 17.5, 0.7, person, p);
  EXPECT_NEAR(whole.f, split.f, 1e-14);
  EXPECT_NEAR(whole.u, split.u, 1e-14);
  // The published reference points: an hour of hard work, a 15-minute break.
  EXPECT_NEAR(after_busy({0, 0}, 60.0, 1.0, {}, p).f, 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(after_idle({0, 0.5}, 15.0, {}, p).f / 0.5, std::exp(-1.5), 1e-12);
}

TEST(Capacity, LapsesGrowWithOverloadUnderloadAndFatigue) {
  const CapacityParams p;
  EXPECT_DOUBLE_EQ(lapse(p, 0.55, 0.0), 0.02);          // a good workload, rested
  EXPECT_DOUBLE_EQ(lapse(p, 1.0, 0.0), 0.02 * 5.0);     // × 5 at full load
  EXPECT_DOUBLE_EQ(lapse(p, 0.0, 0.0), 0.02 * 2.0);     // × 2 when idle
  EXPECT_DOUBLE_EQ(lapse(p, 0.55, 1.0), 0.02 * 5.0);    // × 5 exhausted
  EXPECT_NEAR(lapse(p, 1.0, 1.0), 0.02 * 25.0, 1e-15);  // both
  CapacityParams high = p;
  high.epsilon0 = 0.5;
  EXPECT_DOUBLE_EQ(lapse(high, 1.0, 1.0), p.epsilon_max);
}

TEST(Capacity, FatigueSlidesTheCapabilityBoundaryAndAddsLapses) {
  const CapacityParams p;
  OutcomeModel outcome;
  const Vector caps = Vector::Constant(2, 0.6);
  const Vector task = Vector::Constant(2, 0.55);
  const double rested = capacity_success_probability(outcome, p, caps, task, {0.55, 0.0});
  const double tired = capacity_success_probability(outcome, p, caps, task, {0.55, 0.8});
  EXPECT_GT(rested, 0.8);
  EXPECT_LT(tired, 0.5);  // 0.6 − 0.08 < 0.55: past the boundary
  EXPECT_NEAR(rested, (1 - 0.02) * std::pow(1.0 / (1.0 + std::exp(-0.05 / 0.02)), 2), 1e-12);
}

TEST(Capacity, AFailureThatIsProbablyALapseWeighsLittle) {
  EXPECT_DOUBLE_EQ(failure_weight(0.0, 0.3), 1.0);  // no lapses: every failure is capability
  EXPECT_NEAR(failure_weight(0.2, 0.999), 0.0, 0.01);
  EXPECT_NEAR(failure_weight(0.2, 0.5), 0.8 * 0.5 / (1 - 0.4), 1e-12);
  const CapacityParams p;
  const Vector rested = rested_equivalent(p, Vector::Constant(2, 0.95), 0.8);
  EXPECT_DOUBLE_EQ(rested[0], 1.0);  // clipped
}

TEST(Capacity, FractionalEvidenceMovesABeliefLessThanAWholeOutcome) {
  // Successes on a harder task than a failure: the step form cannot fit both, and how far the
  // belief gives way depends on what the failure weighs.
  const Vector hard = Vector::Constant(2, 0.5), easy = Vector::Constant(2, 0.3);
  auto learned = [&](double weight) {
    TrusteeModel m(Bounds::uninformed(2), TrustModelSpec::artificial_learned(25));
    for (int i = 0; i < 3; ++i) m.observe(hard, true);
    m.observe(easy, false, weight);
    return m.trust(hard);
  };
  const double whole = learned(1.0), slight = learned(0.05), none = learned(0.0);
  EXPECT_LT(whole, slight);
  EXPECT_LE(slight, none);
  EXPECT_GT(slight, whole + 0.5 * (none - whole));
  // Whole counts weigh 1 each in the objective, as without weights.
  OutcomeBins bins(2, 25);
  bins.add(hard, true);
  bins.add(easy, false, 0.25);
  EXPECT_DOUBLE_EQ(bins.cells()[0].weight(), 1.0);
  EXPECT_DOUBLE_EQ(bins.cells()[1].weight(), 0.25);
  const Bounds b = Bounds::uninformed(2);
  const double t_easy = std::pow(psi_step(bins.centre(7), 0.0, 1.0), 2);
  const double t_hard = std::pow(psi_step(bins.centre(12), 0.0, 1.0), 2);
  EXPECT_NEAR(binned_loss(bins, b), (std::pow(t_hard - 1.0, 2) + 0.25 * std::pow(t_easy, 2)) / 2.0,
              1e-12);
}

TEST(CapacityFilter, TracksAPersonBetterThanThePopulationEstimate) {
  // A person who tires twice as fast as the population, over a shift of 1-minute tasks with
  // short pauses; only durations are observed.
  CapacityParams p;
  const PersonTraits person{2.2, 0.7, 0.3};
  CapacityFilter own(p, CapacityFilter::Mode::Person, 400, 7);
  CapacityFilter population(p, CapacityFilter::Mode::Population, 400, 7);
  Rng noise(11);
  CapacityState truth{0.0, person.f0};
  double own_error = 0, population_error = 0;
  int n = 0;
  for (int task = 0; task < 300; ++task) {
    const double nominal = 1.0, iota = 0.8, pause = 0.3;
    truth = after_idle(truth, pause, person, p);
    own.idle(pause);
    population.idle(pause);
    const double d = human_duration(p, nominal, truth.f, noise.normal());
    truth = after_busy(truth, d, iota, person, p);
    for (CapacityFilter* f : {&own, &population}) {
      f->busy(d, iota);
      f->observe_duration(d, nominal);
    }
    if (task >= 100) {  // after the filters had time to learn the rates
      own_error += std::pow(own.mean_f() - truth.f, 2);
      population_error += std::pow(population.mean_f() - truth.f, 2);
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(own_error / n), 0.8 * std::sqrt(population_error / n));
  EXPECT_LT(std::sqrt(own_error / n), 0.1);
}

TEST(CapacityFilter, IsDeterministicForItsSeed) {
  const CapacityParams p;
  CapacityFilter a(p, CapacityFilter::Mode::Person, 100, 3),
      b(p, CapacityFilter::Mode::Person, 100, 3);
  for (CapacityFilter* f : {&a, &b}) {
    f->busy(20.0, 0.9);
    f->observe_duration(1.4, 1.0);
    f->observe_report(0.5, 0.15);
    f->observe_outcome(false, [](double fatigue) { return 0.9 - 0.5 * fatigue; });
  }
  EXPECT_EQ(a.mean_f(), b.mean_f());
  EXPECT_EQ(a.sd_f(), b.sd_f());
}

ShiftResult shift(const std::string& file, int runs) {
  const Scenario s = config::load_scenario(kScenarios + file);
  return simulate_shift(s, runs, s.seed);
}

const ShiftMethodResult& method(const ShiftResult& r, const std::string& name) {
  for (const auto& m : r.methods) {
    if (m.name == name) return m;
  }
  throw std::out_of_range(name);
}

TEST(ShiftSimulation, UnderLoadKnowingCapacityEarnsMoreAndMissesLess) {
  const ShiftResult r = shift("shift.yaml", 4);
  const double trust = summarize(method(r, "trust"), ShiftMetric::TotalReward).mean;
  const double capacity = summarize(method(r, "capacity"), ShiftMetric::TotalReward).mean;
  const double oracle = summarize(method(r, "oracle"), ShiftMetric::TotalReward).mean;
  EXPECT_GT(capacity, 1.05 * trust);
  EXPECT_GT(capacity, 0.97 * oracle);
  EXPECT_LE(summarize(method(r, "capacity"), ShiftMetric::Missed).mean,
            summarize(method(r, "queue"), ShiftMetric::Missed).mean);
}

TEST(ShiftSimulation, TheTiredPersonGetsFewerTasksOnceTheFilterSeesIt) {
  const ShiftResult r = shift("tired.yaml", 2);
  for (const auto& m : r.methods) {
    for (const auto& run : m.runs) {
      const int tired = run.tasks_per_agent[0], rested = run.tasks_per_agent[1];
      if (m.name == "capacity" || m.name == "oracle") {
        EXPECT_LT(tired, 0.95 * rested) << m.name;
      }
      if (m.name == "trust") {
        EXPECT_NEAR(tired, rested, 0.1 * rested);  // blind: the two look the same
      }
    }
  }
  EXPECT_LT(summarize(method(r, "capacity"), ShiftMetric::FatigueRmse).mean,
            summarize(method(r, "capacity-population"), ShiftMetric::FatigueRmse).mean);
}

TEST(ShiftSimulation, IsDeterministicAndRunsThatDoNotTireDoNotNeedAFilter) {
  const ShiftResult a = shift("shift-light.yaml", 2), b = shift("shift-light.yaml", 2);
  for (std::size_t m = 0; m < a.methods.size(); ++m) {
    for (std::size_t run = 0; run < 2; ++run) {
      EXPECT_EQ(a.methods[m].runs[run].total_reward, b.methods[m].runs[run].total_reward);
    }
  }
  EXPECT_TRUE(std::isnan(method(a, "trust").runs[0].fatigue_rmse));
  EXPECT_FALSE(std::isnan(method(a, "capacity").runs[0].fatigue_rmse));
}

}  // namespace
}  // namespace trustalloc

namespace trustalloc {
namespace {

std::size_t occurrences(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size()))
    ++n;
  return n;
}

TEST(CapacityPlot, DrawsEachPersonForBothMethodsAndTheEstimateOnlyWhereThereIsOne) {
  const Scenario s = config::load_scenario(kScenarios + "tired.yaml");
  const ShiftResult r = simulate_shift(s, 1, s.seed);
  const std::string svg = report::capacity_svg(s, r, "trust", "capacity");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(occurrences(svg, "class=\"panel person\""), 4u);  // two people, two methods
  EXPECT_EQ(occurrences(svg, "class=\"fatigue\""), 4u);
  EXPECT_EQ(occurrences(svg, "class=\"estimate\""), 2u);  // only the capacity method has F̂
  EXPECT_EQ(occurrences(svg, "class=\"quarter\""), 8u);
  EXPECT_THROW(report::capacity_svg(s, r, "trust", "nonesuch"), std::invalid_argument);
}

TEST(ShiftSimulation, TheLookAheadOracleEarnsAtLeastWhatTheMyopicOneDoes) {
  const ShiftResult r = shift("shift.yaml", 2);
  for (std::size_t run = 0; run < 2; ++run) {
    EXPECT_GE(method(r, "oracle-lookahead").runs[run].total_reward,
              method(r, "oracle-myopic").runs[run].total_reward - 1.0);
  }
}

// The time price (docs/capacity.md): when the team cannot do all the work, charging each
// assignment the minutes it claims lets the rule shed what is not worth an agent's time — more
// tasks missed, more earned — where the myopic rule earns less than the capacity-blind one.
TEST(ShiftSimulation, TheTimePriceLetsAnOverloadedTeamShedWhatIsNotWorthItsTime) {
  const ShiftResult r = shift("tired.yaml", 2);
  for (std::size_t run = 0; run < 2; ++run) {
    const ShiftMetrics& priced = method(r, "capacity").runs[run];
    const ShiftMetrics& myopic = method(r, "capacity-myopic").runs[run];
    EXPECT_GT(priced.total_reward, myopic.total_reward + 5.0) << "run " << run;
    EXPECT_GT(priced.missed, myopic.missed) << "run " << run;
    EXPECT_GT(priced.total_reward, method(r, "trust").runs[run].total_reward) << "run " << run;
  }
  // A price of 0 is the myopic rule, bit for bit.
  Scenario s = config::load_scenario(kScenarios + "tired.yaml");
  MethodSpec zero = MethodSpec::of("capacity-zero", MethodKind::Capacity);
  zero.time_price = 0.0;
  s.methods = {MethodSpec::of("capacity-myopic", MethodKind::Capacity), zero};
  const ShiftResult z = simulate_shift(s, 1, s.seed);
  EXPECT_EQ(z.methods[0].runs[0].total_reward, z.methods[1].runs[0].total_reward);
  EXPECT_EQ(z.methods[0].runs[0].total_reward, method(r, "capacity-myopic").runs[0].total_reward);
}

}  // namespace
}  // namespace trustalloc

namespace trustalloc {
namespace {

// Two identical, rested people and nobody else, a task a minute: every choice between them is a
// tie, or (with caps) one of them may be above the cap.
Scenario two_people(const std::string& time_extra, double tolerance) {
  const std::string text = R"(name: two
dimensions: 2
seed: 1
tasks: {count: 1000, distribution: half_normal, sigma: [0.40, 0.495]}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: [0.5, 0.5]}}
allocation: {tolerance: )" +
                           std::to_string(tolerance) +
                           R"(}
kinds:
  human: {cost: {weights: [0.3333333333333333, 0.3333333333333333]}}
agents:
  - {id: ann, kind: human, capabilities: [0.55, 0.75], belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}, person: {f0: 0}}
  - {id: ben, kind: human, capabilities: [0.55, 0.75], belief: {lower: [0.54, 0.74], upper: [0.56, 0.76]}, person: {f0: 0}}
time: {shift_minutes: 240, mean_gap: 1.0)" +
                           time_extra +
                           R"(}
methods: {capacity: {}}
)";
  return config::parse_scenario(text, "two.yaml");
}

TEST(CapacityAllocation, TiesBetweenPeopleKeepBothNearTheTargetWorkload) {
  const Scenario s = two_people("", 100.0);  // every choice a tie
  const ShiftResult r = simulate_shift(s, 1, 1);
  const ShiftMetrics& m = r.methods[0].runs[0];
  const int ann = m.tasks_per_agent[0], ben = m.tasks_per_agent[1];
  EXPECT_GT(ann, 0.45 * (ann + ben));
  EXPECT_GT(ben, 0.45 * (ann + ben));
  EXPECT_NEAR(m.utilisation_at_start, 0.55, 0.1);
}

TEST(CapacityAllocation, APersonAboveTheWorkloadCapGetsNoTaskWhileTheRobotEarns) {
  // The person is better and cheaper than the robot, which still earns on every task.
  auto scenario = [](const std::string& caps) {
    const std::string text = R"(name: capped
dimensions: 2
seed: 1
tasks: {count: 1000, distribution: half_normal, sigma: [0.30, 0.30]}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: [0.5, 0.5]}}
agents:
  - {id: pat, kind: human, capabilities: [0.95, 0.95], belief: {lower: [0.94, 0.94], upper: [0.96, 0.96]}, cost: {weights: 0.05}, person: {f0: 0}}
  - {id: bot, kind: robot, capabilities: [0.9, 0.9], belief: {lower: [0.89, 0.89], upper: [0.91, 0.91]}, cost: {weights: 0.1}}
time: {shift_minutes: 240, mean_gap: 0.5)" +
                             caps + R"(}
methods: {capacity: {}}
)";
    return config::parse_scenario(text, "capped.yaml");
  };
  const ShiftMetrics free = simulate_shift(scenario(""), 1, 1).methods[0].runs[0];
  const ShiftMetrics capped =
      simulate_shift(scenario(", caps: {workload: 0.3}"), 1, 1).methods[0].runs[0];
  EXPECT_GT(free.utilisation_at_start, 0.5);
  EXPECT_LT(capped.utilisation_at_start, 0.35);
  EXPECT_LT(capped.tasks_per_agent[0], free.tasks_per_agent[0]);
}

}  // namespace
}  // namespace trustalloc
