// The pieces of the exploring rules (docs/model.md, "Exploration"): expectation propagation for
// the capability posterior, the value of several trials (KG(*)), the trial values of a whole
// sample at once, the posterior's quantiles (Bayes-UCB), and what Bayes-UCB and IDS do once there
// is nothing left to learn.
#include "builders.hpp"

#include "trustalloc/core/capability_ep.hpp"
#include "trustalloc/core/capability_posterior.hpp"
#include "trustalloc/core/exploration.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/rollout.hpp"
#include "trustalloc/core/trial_values.hpp"
#include "trustalloc/core/trust.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace trustalloc {
namespace {

const Bounds kUnit2{Vector::Zero(2), Vector::Ones(2)};

// The dyad with every agent learned and its belief already exact (nothing left to learn).
Scenario exact_dyad() {
  Scenario s = test::make_dyad_scenario();
  for (AgentSpec& a : s.agents) {
    a.belief = Bounds{a.capabilities, a.capabilities};
    a.model.update = UpdateRule::Fit;
  }
  return s;
}

// A failure at (0.6, 0.5), then successes at (0.75, 0.1) showing the first capability is above
// 0.6: the exact posterior blames the failure on the second dimension; the one-pass update keeps
// half of the blame on the first, where the successes then show it was not.
TEST(CapabilityEp, RevisitsTheBlameForAFailureAndMatchesTheExactPosterior) {
  const int cells = 30;
  CapabilityPosterior one_pass(kUnit2, 0, cells, 0.02), refined(kUnit2, 0, cells, 0.02);
  CapabilityPosterior unrefined(kUnit2, 0, cells, 0.02);
  CapabilityEp ep(refined), ep0(unrefined);
  std::vector<std::pair<Vector, bool>> data = {{test::make_vec({0.6, 0.5}), false}};
  for (int k = 0; k < 5; ++k) data.push_back({test::make_vec({0.75, 0.1}), true});
  std::vector<double> joint(cells * cells, 1.0);  // the exact posterior on the same grid
  for (const auto& [x, success] : data) {
    one_pass.observe(x, success);
    ep.observe(x, success, refined, 3);
    ep0.observe(x, success, unrefined, 0);
    for (int i = 0; i < cells; ++i) {
      for (int j = 0; j < cells; ++j) {
        const double p =
            one_pass.sigma(one_pass.grid(0)[i], x[0]) * one_pass.sigma(one_pass.grid(1)[j], x[1]);
        joint[i * cells + j] *= success ? p : 1 - p;
      }
    }
  }
  double total = 0, mean2 = 0;
  for (double w : joint) total += w;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) mean2 += joint[i * cells + j] / total * one_pass.grid(1)[j];
  }
  EXPECT_NEAR(refined.mean()[1], mean2, 0.005) << "EP: the failure is the second dimension's";
  EXPECT_GT(one_pass.mean()[1] - mean2, 0.1) << "one pass: half the blame stays on the first";
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((unrefined.marginal(i) - one_pass.marginal(i)).cwiseAbs().maxCoeff(), 1e-12)
        << "without sweeps it is the one-pass update";
  }
}

// A window bounds the failures EP revisits (and so what an outcome costs): past it the oldest
// failure's blame is kept as it last was. It moves the posterior by a fraction of its spread; a
// window no smaller than the failures seen is no window at all.
TEST(CapabilityEp, AWindowBoundsTheFailuresRevisitedAndBarelyMovesThePosterior) {
  const Vector truth = test::make_vec({0.3, 0.75});
  CapabilityPosterior all(kUnit2, 0, 50, 0.02), windowed(kUnit2, 0, 50, 0.02);
  CapabilityPosterior wide(kUnit2, 0, 50, 0.02);
  CapabilityEp ep_all(all), ep_windowed(windowed, 32), ep_wide(wide, 100000);
  Rng rng(21);
  int failures = 0;
  for (int k = 0; k < 600; ++k) {
    const Vector x = test::make_vec({rng.uniform(), rng.uniform()});
    const bool success = rng.uniform() < all.likelihood(truth, x);
    failures += success ? 0 : 1;
    ep_all.observe(x, success, all, 2);
    ep_windowed.observe(x, success, windowed, 2);
    ep_wide.observe(x, success, wide, 2);
  }
  ASSERT_GT(failures, 300) << "most tasks are beyond her first capability";
  EXPECT_EQ(ep_all.revisited(), static_cast<std::size_t>(failures));
  EXPECT_EQ(ep_windowed.revisited(), 32u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(windowed.mean()[i], all.mean()[i], 0.25 * all.sd()[i]) << "dimension " << i;
    EXPECT_NEAR(windowed.sd()[i], all.sd()[i], 0.25 * all.sd()[i]) << "dimension " << i;
    EXPECT_EQ(wide.marginal(i), all.marginal(i)) << "a window wider than the failures";
  }
  EXPECT_NEAR(all.mean()[0], 0.3, 3 * all.sd()[0] + 0.02);
}

// `p` after EP (2 sweeps) on 300 outcomes of an agent at `truth` on uniform tasks, read where
// they are.
void learn_from_outcomes(CapabilityPosterior& p, const Vector& truth, std::uint64_t seed) {
  CapabilityEp ep(p);
  Rng rng(seed);
  for (int k = 0; k < 300; ++k) {
    const Vector x = test::make_vec({rng.uniform(), rng.uniform()});
    ep.observe(x, rng.uniform() < p.likelihood(truth, x), p, 2);
  }
}

// Outcomes of an agent at (0.4, 0.7) read where the tasks are: EP closes in on it too.
TEST(CapabilityEp, ConcentratesOnTheCapabilityWithData) {
  CapabilityPosterior p(kUnit2, 0, 50, 0.02);
  const Vector truth = test::make_vec({0.4, 0.7});
  learn_from_outcomes(p, truth, 1);
  EXPECT_LT(p.sd().maxCoeff(), 0.03);
  EXPECT_LT((p.mean() - truth).lpNorm<Eigen::Infinity>(), 0.03);
}

// A task's sigma table gives its predictive to the last bit, on the posterior it was made on and
// on any later one (the grid does not move), so value of information may keep the tables of its
// sample of the future from task to task and value a trial as it would without them.
TEST(CapabilityPosterior, ATasksSigmaTableGivesItsPredictiveToTheLastBit) {
  CapabilityPosterior p(Bounds{Vector::Zero(2), Vector::Ones(2)}, 0, 50, 0.02);
  std::vector<Vector> future;
  std::vector<std::vector<Vector>> tables;
  Rng rng(4);
  for (int k = 0; k < 20; ++k) {
    future.push_back(test::make_vec({rng.uniform(), rng.uniform()}));
    tables.push_back(p.sigma_table(future.back()));
  }
  const Vector truth = test::make_vec({0.55, 0.75});
  for (int k = 0; k < 40; ++k) {
    const Vector x = test::make_vec({rng.uniform(), rng.uniform()});
    p.observe(x, rng.uniform() < p.likelihood(truth, x));
  }
  for (std::size_t k = 0; k < future.size(); ++k)
    EXPECT_EQ(p.predictive_from(tables[k]), p.predictive(future[k])) << "task " << k;
  const std::vector<double> others(future.size(), 0.1);
  auto reward = [](const Vector& x, double q) { return q * x.mean() - 0.3 * x.mean(); };
  const Vector trial = test::make_vec({0.5, 0.7});
  const double plain = value_of_trial(p, trial, future, others, reward);
  EXPECT_GT(plain, 0.0) << "an uncertain belief: the trial is worth something";
  EXPECT_EQ(value_of_trial(p, trial, future, others, reward, &tables), plain);
  EXPECT_EQ(value_of_trials(p, trial, 4, future, others, reward, &tables),
            value_of_trials(p, trial, 4, future, others, reward));
}

// KG(*): where one trial cannot change a later choice, several can; one trial is value_of_trial;
// an exact posterior is worth nothing however often it is tried.
TEST(CapabilityPosterior, SeveralTrialsCanBeWorthWhatOneIsNot) {
  const CapabilityPosterior p(Bounds{Vector::Zero(1), Vector::Ones(1)}, 0, 50, 0.1);
  const Vector x = test::make_vec({0.5});
  const std::vector<Vector> future = {x};
  const std::vector<double> others = {0.9};  // the agent is chosen only when q > 0.9
  auto reward = [](const Vector&, double q) { return q; };
  EXPECT_EQ(value_of_trial(p, x, future, others, reward), 0.0);
  EXPECT_EQ(value_of_trials(p, x, 1, future, others, reward),
            value_of_trial(p, x, future, others, reward));
  EXPECT_GT(value_of_trials(p, x, 4, future, others, reward) / 4, 1e-3);
  const CapabilityPosterior exact(Bounds{test::make_vec({0.6}), test::make_vec({0.6})}, 0, 1, 0.1);
  EXPECT_EQ(value_of_trials(exact, x, 4, future, others, reward), 0.0);
}

// The tabulated trial values are value_of_trial, task for task; nothing once the belief is exact.
TEST(TrialValues, AreTheValueOfATrialAtEveryTaskOfTheSample) {
  CapabilityPosterior p(kUnit2, 25, 40, 0.02);
  Rng rng(3);
  const Vector truth = test::make_vec({0.5, 0.6});
  for (int k = 0; k < 30; ++k) {
    const Vector x = test::make_vec({rng.uniform(), rng.uniform()});
    p.observe(x, rng.uniform() < p.likelihood(truth, x));
  }
  std::vector<Vector> sample;
  std::vector<double> slope, intercept, others;
  for (int k = 0; k < 12; ++k) {
    sample.push_back(test::make_vec({rng.uniform(), rng.uniform()}));
    slope.push_back(sample.back().mean());
    intercept.push_back(-0.5 * sample.back().mean());
    others.push_back(0.1 * rng.uniform());
  }
  std::vector<LikelihoodTable> tables;
  for (const Vector& x : sample) tables.push_back(likelihood_table(p, x));
  const TrialValues values(p, tables, slope, intercept, others);
  auto reward = [&](const Vector& x, double q) { return q * x.mean() - 0.5 * x.mean(); };
  double largest = 0;
  for (std::size_t j = 0; j < sample.size(); ++j) {
    EXPECT_NEAR(values.predictive(j), p.predictive(sample[j]), 1e-12);
    const double expected = value_of_trial(p, sample[j], sample, others, reward);
    EXPECT_NEAR(values.value(j), expected, 1e-12) << j;
    largest = std::max(largest, expected);
  }
  EXPECT_GT(largest, 0.0) << "some trial is worth something";
  const CapabilityPosterior exact(Bounds{test::make_vec({0.6, 0.6}), test::make_vec({0.6, 0.6})},
                                  25, 1, 0.02);
  std::vector<LikelihoodTable> exact_tables;
  for (const Vector& x : sample) exact_tables.push_back(likelihood_table(exact, x));
  const TrialValues none(exact, exact_tables, slope, intercept, others);
  for (std::size_t j = 0; j < sample.size(); ++j) EXPECT_EQ(none.value(j), 0.0);
}

// Bayes-UCB's quantiles: those of the uniform prior, rising with the level; with data they close
// in on the capability from both sides; a posterior on one point has it as every quantile.
TEST(CapabilityPosterior, QuantilesConcentrateOnTheCapabilityWithData) {
  CapabilityPosterior p(kUnit2, 0, 50, 0.02);
  for (double level : {0.1, 0.3, 0.7, 0.9}) {
    EXPECT_NEAR(p.quantile(level)[0], level, 0.011) << level;
    EXPECT_LT(p.quantile(level)[1], p.quantile(level + 0.05)[1]);
  }
  const Vector truth = test::make_vec({0.4, 0.7});
  learn_from_outcomes(p, truth, 2);
  const Vector low = p.quantile(0.3), high = p.quantile(0.7);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(low[i], high[i]);
    EXPECT_LT(high[i] - low[i], 0.03) << i;
    EXPECT_LT(std::abs(0.5 * (low[i] + high[i]) - truth[i]), 0.03) << i;
  }
  const CapabilityPosterior exact(Bounds{test::make_vec({0.6, 0.2}), test::make_vec({0.6, 0.2})}, 0,
                                  1, 0.02);
  for (double level : {0.0, 0.5, 0.99}) {
    EXPECT_EQ(exact.quantile(level)[0], 0.6);
    EXPECT_EQ(exact.quantile(level)[1], 0.2);
  }
}

// Where every learned agent's posterior is one point (nothing to learn), Bayes-UCB's optimism and
// IDS's information are nothing: Bayes-UCB judges an agent as value of information does (its
// predictive, no bonus), patient or not, and IDS takes the agent greedy choice would.
TEST(Exploration, BayesUcbAndIdsAreGreedyWhenTheBeliefIsExact) {
  Scenario s = exact_dyad();
  ExplorationSpec spec = s.exploration;
  spec.cells = 1;
  auto judged = [&](ExplorationRule rule, const Vector& task) {
    spec.rule = rule;
    Explorer x(s, spec, 7);
    std::vector<double> e(s.agents.size(), 0.0);
    x.adjust(task, e, [](std::size_t, const Vector&) { return 0.0; });
    return e;
  };
  Rng rng(5);
  for (int k = 0; k < 40; ++k) {
    const Vector task = test::make_vec({rng.uniform(), rng.uniform()});
    const std::vector<double> greedy = judged(ExplorationRule::Voi, task);
    for (int patience : {0, 10}) {
      spec.patience = patience;
      EXPECT_EQ(judged(ExplorationRule::BayesUcb, task), greedy);
    }
    const std::vector<double> ids = judged(ExplorationRule::Ids, task);
    const std::size_t best = greedy[0] >= greedy[1] ? 0 : 1;
    EXPECT_GT(ids[best], ids[1 - best]) << "task " << k;
  }
}

// Patient Bayes-UCB (`patience`): on each task a learned agent is judged as plain Bayes-UCB judges
// it, or, where a trial cheaper for its optimism is likely soon, by its predictive; both happen
// while the person is unknown. The robot, known, keeps its E.
TEST(Exploration, PatientBayesUcbIsOptimisticOrWaitsForACheaperTrial) {
  Scenario s = test::make_dyad_scenario();
  s.agents[0].belief = Bounds{Vector::Zero(2), Vector::Ones(2)};
  s.agents[0].model.update = UpdateRule::Fit;
  ExplorationSpec plain = s.exploration, patient = s.exploration;
  plain.rule = patient.rule = ExplorationRule::BayesUcb;
  plain.patience = 0;
  Explorer optimistic(s, plain, 3), waiting(s, patient, 3);
  auto robot = [&](std::size_t, const Vector& x) { return trust_step(s.agents[1].belief, x); };
  TaskGenerator tasks = s.tasks;
  Rng rng(4);
  int waits = 0, trials = 0;
  for (int k = 0; k < 100; ++k) {
    const Vector x = tasks.next(rng);
    const double rs = s.reward.success(x), rf = s.reward.failure(x);
    const double known = expected_total_reward(robot(1, x), rs, rf, s.agents[1].cost(x));
    std::vector<double> e_plain = {0.0, known}, e_patient = {0.0, known};
    optimistic.adjust(x, e_plain, robot);
    waiting.adjust(x, e_patient, robot);
    EXPECT_EQ(e_patient[1], known);
    const double predictive =
        expected_total_reward(waiting.posterior(0).predictive(x), rs, rf, s.agents[0].cost(x));
    if (e_patient[0] == e_plain[0]) {
      trials += e_plain[0] > known && predictive < known;
    } else {
      EXPECT_EQ(e_patient[0], predictive) << "task " << k;
      ++waits;
    }
    optimistic.decided();
    waiting.decided();
  }
  EXPECT_GT(waits, 0);
  EXPECT_GT(trials, 0);
}

// `known: predictive`: a known agent (here the robot, belief ±0.01 around its capabilities) is
// judged by its belief's predictive under the rules' likelihood, E[Π σ((λ_i − λ̄_i)/η)] with λ
// uniform on the grid inside its bounds, instead of the caller's trust; near its bounds the two
// differ by far more than rounding. Without the option the robot keeps the caller's E.
TEST(Exploration, KnownPredictiveJudgesAKnownAgentByItsBeliefUnderTheRulesLikelihood) {
  Scenario s = test::make_dyad_scenario();
  s.agents[0].belief = Bounds{Vector::Zero(2), Vector::Ones(2)};
  s.agents[0].model.update = UpdateRule::Fit;
  const Bounds robot_belief = s.agents[1].belief;
  ExplorationSpec spec = s.exploration;
  spec.rule = ExplorationRule::BayesUcb;
  ExplorationSpec known = spec;
  known.known_predictive = true;
  Explorer by_trust(s, spec, 3), by_belief(s, known, 3);
  EXPECT_FALSE(by_trust.judges(1));
  EXPECT_TRUE(by_belief.judges(1));
  EXPECT_TRUE(by_belief.judges(0));
  auto robot = [&](std::size_t, const Vector& x) { return trust_step(robot_belief, x); };
  // The predictive, computed here from its definition.
  auto predictive = [&](const Vector& x) {
    double q = 1;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      double sum = 0;
      for (int c = 0; c < spec.cells; ++c) {
        const double lambda =
            robot_belief.lower[i] +
            (robot_belief.upper[i] - robot_belief.lower[i]) * c / (spec.cells - 1.0);
        sum += 1.0 / (1.0 + std::exp(-(lambda - x[i]) / spec.eta));
      }
      q *= sum / spec.cells;
    }
    return q;
  };
  double largest = 0;
  for (double x0 : {0.2, 0.5, robot_belief.lower[0] - 0.02, robot_belief.upper[0] + 0.01}) {
    for (double x1 : {0.1, robot_belief.lower[1] - 0.01, robot_belief.upper[1] + 0.02}) {
      const Vector x = test::make_vec({x0, x1});
      const double rs = s.reward.success(x), rf = s.reward.failure(x);
      const double given = expected_total_reward(robot(1, x), rs, rf, s.agents[1].cost(x));
      std::vector<double> e_trust = {0.0, given}, e_belief = {0.0, given};
      by_trust.adjust(x, e_trust, robot);
      by_belief.adjust(x, e_belief, robot);
      EXPECT_EQ(e_trust[1], given);
      EXPECT_NEAR(e_belief[1], expected_total_reward(predictive(x), rs, rf, s.agents[1].cost(x)),
                  1e-12);
      largest = std::max(largest, std::abs(e_belief[1] - given));
      by_trust.decided();
      by_belief.decided();
    }
  }
  EXPECT_GT(largest, 0.01) << "the step trust and the likelihood's predictive differ near a bound";
}

// Rollout (rollout.hpp) on a hand-made case: one task type x = 0.5 (reward 1 on success), a
// person whose capability is 0.1 or 0.9 with even odds (E 0.2 by her predictive, less her cost
// 0.3: below the robot's fixed 0.35), and a known robot. Greedy never tries her; trying her now
// is worth 0.5 · 0.7 · 21 + 0.5 · (−0.3 + 0.35 · 20) ≈ 10.7 over this task and 20 more, against
// the robot's 0.35 · 21 = 7.35. Over this task alone the robot is better. The same draws give the
// same values.
TEST(Rollout, PicksTheTrialThatPaysOverTheTasksToCome) {
  const Bounds unit{Vector::Zero(1), Vector::Ones(1)};
  CapabilityPosterior person(unit, 0, 11, 0.02);
  Vector w = Vector::Zero(11);
  w[1] = w[9] = 0.5;  // λ = 0.1 or 0.9
  person.set_marginal(0, w);
  RolloutTeam team;
  team.posterior = {&person, nullptr};
  team.slope = {{1.0}, {0.0}};
  team.intercept = {{-0.3}, {0.0}};
  team.fixed = {{0.0}, {0.35}};
  const std::vector<Vector> tasks = {test::make_vec({0.5})};
  Rng rng(11), again(11), once(11);
  const std::vector<double> v = rollout_values(team, tasks, 0, {0, 1}, 20, 400, rng);
  EXPECT_NEAR(v[1], 0.35 * 21, 1e-9) << "the robot, and greedy after it: the robot throughout";
  EXPECT_NEAR(v[0], 10.7, 0.6);
  EXPECT_GT(v[0], v[1] + 2);
  EXPECT_EQ(rollout_values(team, tasks, 0, {0, 1}, 20, 400, again), v) << "seeded";
  const std::vector<double> now = rollout_values(team, tasks, 0, {0, 1}, 0, 400, once);
  EXPECT_GT(now[1], now[0]) << "over this task alone the robot";
  // Following patient Bayes-UCB instead (its 0.8 quantile sees her at 0.9, and no trial is
  // cheaper), the robot's branch tries her on the next task: the robot now costs only a little.
  Rng rule(11);
  const std::vector<double> r =
      rollout_values(team, tasks, 0, {0, 1}, 20, 400, rule, RolloutBase{0.8, 10});
  EXPECT_GT(r[0], r[1]);
  EXPECT_LT(r[0] - r[1], 1.0);
}

// Where every posterior is exact (nothing to learn), the future is the same whoever takes the
// task, draw by draw: the values differ by the task's E alone, and the Explorer with a rollout
// judges as without one.
TEST(Rollout, IsGreedyWhenTheBeliefIsExact) {
  Scenario s = exact_dyad();
  ExplorationSpec spec = s.exploration;
  spec.cells = 1;
  spec.rule = ExplorationRule::BayesUcb;
  ExplorationSpec rolled = spec;
  rolled.rollout.horizon = 30;
  rolled.rollout.samples = 8;
  Explorer plain(s, spec, 7), ahead(s, rolled, 7);
  Rng rng(5);
  for (int k = 0; k < 40; ++k) {
    const Vector task = test::make_vec({rng.uniform(), rng.uniform()});
    std::vector<double> e(2, 0.0), f(2, 0.0);
    plain.adjust(task, e, [](std::size_t, const Vector&) { return 0.0; });
    ahead.adjust(task, f, [](std::size_t, const Vector&) { return 0.0; });
    EXPECT_EQ(f, e) << "task " << k;
    plain.decided();
    ahead.decided();
  }
  CapabilityPosterior p0(s.agents[0].belief, 0, 1, 0.02), p1(s.agents[1].belief, 0, 1, 0.02);
  RolloutTeam team;
  team.posterior = {&p0, &p1};
  std::vector<Vector> tasks;
  for (int k = 0; k < 10; ++k) tasks.push_back(test::make_vec({rng.uniform(), rng.uniform()}));
  team.slope.assign(2, std::vector<double>(tasks.size()));
  team.intercept.assign(2, std::vector<double>(tasks.size()));
  team.fixed.assign(2, std::vector<double>(tasks.size(), 0.0));
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      team.slope[a][k] = s.reward.success(tasks[k]) - s.reward.failure(tasks[k]);
      team.intercept[a][k] = s.reward.failure(tasks[k]) - s.agents[a].cost(tasks[k]);
    }
  }
  for (RolloutBase base : {RolloutBase{}, RolloutBase{0.8, 10}}) {
    Rng draws(3);
    const std::vector<double> v = rollout_values(team, tasks, 4, {0, 1}, 25, 16, draws, base);
    const double e0 = team.slope[0][4] * p0.predictive(tasks[4]) + team.intercept[0][4];
    const double e1 = team.slope[1][4] * p1.predictive(tasks[4]) + team.intercept[1][4];
    EXPECT_NEAR(v[0] - v[1], e0 - e1, 1e-9);
  }
}

// With `veto` the rollout only weighs the rule's choice against the greedy one: where the two
// explorers (fed the same outcomes) choose differently, the rolled-out one took the greedy agent;
// of plain Bayes-UCB's trials at its 0.95 quantile it vetoes some, not all.
TEST(Rollout, AVetoOnlyEverTakesTheGreedyChoice) {
  Scenario s = test::make_dyad_scenario();
  s.agents[0].belief = Bounds{Vector::Zero(2), Vector::Ones(2)};
  s.agents[0].model.update = UpdateRule::Fit;
  ExplorationSpec spec = s.exploration;
  spec.rule = ExplorationRule::BayesUcb;
  spec.known_predictive = true;
  spec.patience = 0;  // plain Bayes-UCB at a high quantile: many trials to weigh
  spec.quantile = 0.95;
  ExplorationSpec veto = spec;
  veto.rollout.horizon = 100;
  veto.rollout.samples = 32;
  veto.rollout.veto = true;
  Explorer rule(s, spec, 3), vetoing(s, veto, 3);
  TaskGenerator tasks = s.tasks;
  Rng rng(4);
  auto trust = [&](std::size_t, const Vector& x) { return trust_step(s.agents[1].belief, x); };
  int vetoes = 0, explores = 0;
  for (int k = 0; k < 150; ++k) {
    const Vector x = tasks.next(rng);
    std::vector<double> e = {0.0, 0.0}, f = {0.0, 0.0};
    rule.adjust(x, e, trust);
    vetoing.adjust(x, f, trust);
    const std::size_t by_rule = e[0] > e[1] ? 0 : 1, by_veto = f[0] > f[1] ? 0 : 1;
    const double rs = s.reward.success(x), rf = s.reward.failure(x);
    const double person =
        expected_total_reward(rule.posterior(0).predictive(x), rs, rf, s.agents[0].cost(x));
    const std::size_t greedy = person > e[1] ? 0 : 1;
    explores += by_rule != greedy;
    if (by_veto != by_rule) {
      EXPECT_EQ(by_veto, greedy) << "task " << k;
      ++vetoes;
    }
    const bool success = rng.uniform() < s.outcome.success_probability(s.agents[0].capabilities, x);
    rule.observe(0, x, success);
    vetoing.observe(0, x, success);
    rule.decided();
    vetoing.decided();
  }
  EXPECT_GT(vetoes, 0);
  EXPECT_GT(explores, vetoes) << "some trials stand";
}

}  // namespace
}  // namespace trustalloc
