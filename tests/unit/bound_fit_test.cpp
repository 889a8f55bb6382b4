#include "builders.hpp"

#include "trustalloc/core/bound_fit.hpp"
#include "trustalloc/core/outcome_model.hpp"
#include "trustalloc/core/task_generator.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;
using test::make_task;
using test::make_vec;

namespace {

// Outcomes of a trustee with capabilities `truth` on uniformly drawn tasks.
OutcomeBins draw(const Vector& truth, int outcomes, int bins, std::uint64_t seed,
                 double eta = 0.01) {
  OutcomeModel model;
  model.eta = eta;
  TaskGenerator tasks = TaskGenerator::uniform(static_cast<int>(truth.size()));
  Rng rng(seed);
  OutcomeBins data(static_cast<int>(truth.size()), bins);
  for (int t = 0; t < outcomes; ++t) {
    const Vector task = tasks.next(rng);
    data.add(task, model.succeeds(truth, task, rng.uniform()));
  }
  return data;
}

}  // namespace

TEST(OutcomeBins, CountsPerCellAndPutsOneInTheLastBin) {
  OutcomeBins bins(2, 10);
  bins.add(make_task({0.05, 1.0}), true);
  bins.add(make_task({0.09, 0.95}), false);
  bins.add(make_task({0.5, 0.5}), true);
  ASSERT_EQ(bins.cells().size(), 2u);
  EXPECT_EQ(bins.cells()[0].index, (std::vector<int>{0, 9}));
  EXPECT_EQ(bins.cells()[0].executions, 2);
  EXPECT_DOUBLE_EQ(bins.cells()[0].rate(), 0.5);
  EXPECT_EQ(bins.total(), 3);
  EXPECT_DOUBLE_EQ(bins.centre(0), 0.05);
}

TEST(BoundFit, WithoutOutcomesKeepsTheStart) {
  OutcomeBins bins(2, 10);
  const Bounds start = test::make_bounds({0.1, 0.2}, {0.3, 0.4});
  const FitResult r = fit_bounds(bins, start);
  EXPECT_EQ(r.bounds.lower, start.lower);
  EXPECT_EQ(r.bounds.upper, start.upper);
}

TEST(BoundFit, OneDimensionIsTheGlobalOptimum) {
  // In one dimension the block solver is the whole problem: no grid point may beat it.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const OutcomeBins data = draw(make_vec({0.63}), 300, 25, seed, 0.05);
    const FitResult fit = fit_bounds(data, Bounds::uninformed(1));
    double grid_best = 1e9;
    for (int i = 0; i <= 400; ++i) {
      for (int j = i; j <= 400; ++j) {
        const Bounds b{make_vec({i / 400.0}), make_vec({j / 400.0})};
        grid_best = std::min(grid_best, binned_loss(data, b));
      }
    }
    EXPECT_LE(fit.loss, grid_best + 1e-12) << "seed " << seed;
    EXPECT_NEAR(fit.loss, binned_loss(data, fit.bounds), 1e-12);
  }
}

TEST(BoundFit, NoRandomBoundsBeatTheFitInTwoDimensions) {
  const OutcomeBins data = draw(make_vec({0.55, 0.75}), 800, 25, 11);
  const FitResult fit = fit_bounds(data, Bounds::uninformed(2));
  Rng rng(5);
  for (int k = 0; k < 20000; ++k) {
    Bounds b = Bounds::uninformed(2);
    for (int i = 0; i < 2; ++i) {
      const double x = rng.uniform(), y = rng.uniform();
      b.lower[i] = std::min(x, y);
      b.upper[i] = std::max(x, y);
    }
    ASSERT_LE(fit.loss, binned_loss(data, b) + 1e-12) << "sample " << k;
  }
}

TEST(BoundFit, LearnedBoundsContainTheTrueCapabilities) {
  const Vector truth = make_vec({0.55, 0.75});
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const OutcomeBins data = draw(truth, 3000, 25, seed);
    const FitResult fit = fit_bounds(data, Bounds::uninformed(2));
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(fit.bounds.lower[i], truth[i]) << "seed " << seed << " dim " << i;
      EXPECT_GE(fit.bounds.upper[i], truth[i]) << "seed " << seed << " dim " << i;
      EXPECT_LT(fit.bounds.upper[i] - fit.bounds.lower[i], 0.15) << "seed " << seed << " dim " << i;
    }
  }
}

TEST(BoundFit, LossIsNeverAboveTheAdamBaseline) {
  for (const AdamOptions& options : {AdamOptions::btm(), AdamOptions::atta()}) {
    for (int outcomes : {15, 100, 400, 800}) {
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        for (int bins : {10, 25}) {
          const OutcomeBins data = draw(make_vec({0.55, 0.75}), outcomes, bins, seed);
          const FitResult fit = fit_bounds(data, Bounds::uninformed(2));
          const FitResult adam = adam_fit(data, options);
          EXPECT_LE(fit.loss, adam.loss + 1e-12)
              << outcomes << " outcomes, seed " << seed << ", " << bins << " bins";
        }
      }
    }
  }
}

TEST(BoundFit, IncrementalUpdatesMatchAFitFromScratch) {
  const Vector truth = make_vec({0.4, 0.8});
  TrusteeModel model(Bounds::uninformed(2), TrustModelSpec::artificial_learned(25));
  OutcomeModel outcome;
  outcome.eta = 0.02;
  TaskGenerator tasks = TaskGenerator::uniform(2);
  Rng rng(9);
  for (int t = 0; t < 400; ++t) {
    const Vector task = tasks.next(rng);
    model.observe(task, outcome.succeeds(truth, task, rng.uniform()));
    if (t % 50 == 49) {
      const FitResult scratch = fit_bounds(*model.bins(), Bounds::uninformed(2));
      EXPECT_LE(model.loss(), scratch.loss + 1e-9) << "after " << t + 1 << " outcomes";
    }
  }
  EXPECT_EQ(model.observations(), 400);
}

// The Fit rule fits when the belief is read, from the initial belief: the belief is a function of
// the evidence alone. Read after every outcome or once after a burst, it is the same to the bit
// (what lets an agent fit once per burst, and one restarted from its journal hold exactly the
// beliefs it had).
TEST(BoundFit, TheBeliefIsTheSameWhetherReadAfterEveryOutcomeOrOnceAfterABurst) {
  const Vector truth = make_vec({0.6, 0.3});
  const Bounds initial{make_vec({0.55, 0.25}), make_vec({0.65, 0.35})};  // a configured belief
  for (const Bounds& start : {Bounds::uninformed(2), initial}) {
    TrusteeModel every(start, TrustModelSpec::artificial_learned(25));
    TrusteeModel burst(start, TrustModelSpec::artificial_learned(25));
    OutcomeModel outcome;
    outcome.eta = 0.02;
    TaskGenerator tasks = TaskGenerator::uniform(2);
    Rng rng(21);
    for (int t = 0; t < 300; ++t) {
      const Vector task = tasks.next(rng);
      const bool success = outcome.succeeds(truth, task, rng.uniform());
      every.observe(task, success);
      (void)every.bounds();  // read: fitted now
      burst.observe(task, success);
      if (t % 37 == 36) (void)burst.bounds();  // read now and then
    }
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(burst.bounds().lower[i], every.bounds().lower[i]);
      EXPECT_EQ(burst.bounds().upper[i], every.bounds().upper[i]);
    }
    EXPECT_EQ(burst.loss(), every.loss());
  }
}

TEST(TrustForUnseenTasks, FollowsFromLearnedCapabilities) {
  // Learn from tasks in the lower-left half of the square only, then ask about tasks that were
  // never drawn: trust transfers through the capability bounds.
  const Vector truth = make_vec({0.55, 0.75});
  OutcomeModel outcome;
  outcome.eta = 0.01;
  TrusteeModel model(Bounds::uninformed(2), TrustModelSpec::artificial_learned(25));
  Rng rng(3);
  for (int t = 0; t < 3000; ++t) {
    const Vector task = make_task({rng.uniform(), rng.uniform()});
    if (task.sum() > 1.4) continue;  // never observed
    model.observe(task, outcome.succeeds(truth, task, rng.uniform()));
  }
  EXPECT_NEAR(model.trust(make_task({0.3, 0.5})), 1.0, 1e-9);   // easy in both: certain
  EXPECT_NEAR(model.trust(make_task({0.9, 0.95})), 0.0, 1e-9);  // unseen, above both
  EXPECT_NEAR(model.trust(make_task({0.5, 0.95})), 0.0, 1e-9);  // unseen, above in dimension 2
  EXPECT_NEAR(model.trust(make_task({0.8, 0.2})), 0.0, 1e-9);   // above in dimension 1
  // Averaged over fresh tasks, trust tracks the true success probability.
  double error = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vector task = make_task({rng.uniform(), rng.uniform()});
    error += std::abs(model.trust(task) - outcome.success_probability(truth, task));
  }
  EXPECT_LT(error / 1000.0, 0.03);
}

TEST(AdamBaseline, ReducesTheLossFromItsStart) {
  const OutcomeBins data = draw(make_vec({0.55, 0.75}), 800, 10, 1);
  const AdamOptions options = AdamOptions::btm();
  const Bounds start = {Vector::Constant(2, options.initial_lower),
                        Vector::Constant(2, options.initial_upper)};
  const FitResult adam = adam_fit(data, options);
  EXPECT_LT(adam.loss, 0.5 * binned_loss(data, start));
  EXPECT_GT(adam.sweeps, 0);
}
