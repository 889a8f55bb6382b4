#include "builders.hpp"

#include "trustalloc/core/trust.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;
using test::make_bounds;
using test::make_task;

TEST(PsiStep, RequirementOnTheLowerBoundIsCertainSuccess) {
  EXPECT_DOUBLE_EQ(psi_step(0.3, 0.3, 0.7), 1.0);
}

TEST(PsiStep, RequirementOnTheUpperBoundIsCertainFailure) {
  EXPECT_DOUBLE_EQ(psi_step(0.7, 0.3, 0.7), 0.0);
}

TEST(PsiStep, IsLinearBetweenTheBounds) {
  EXPECT_DOUBLE_EQ(psi_step(0.5, 0.3, 0.7), 0.5);
  EXPECT_NEAR(psi_step(0.4, 0.3, 0.7), 0.75, 1e-15);
}

TEST(PsiStep, CollapsedBoundsAreAStepAtTheBound) {
  EXPECT_DOUBLE_EQ(psi_step(0.5, 0.5, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(psi_step(0.5000001, 0.5, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(psi_step(0.4999999, 0.5, 0.5), 1.0);
}

TEST(TrustStep, OneDimensionIsPsi) {
  EXPECT_DOUBLE_EQ(trust_step(make_bounds({0.2}, {0.6}), make_task({0.5})), 0.25);
}

TEST(TrustStep, FiveDimensionsMultiply) {
  const Bounds b = make_bounds({0.0, 0.1, 0.2, 0.3, 0.4}, {1.0, 0.5, 0.6, 0.7, 0.8});
  // ψ = 0.5, 1 (on ℓ), 0.5, 0.75, 1 (below ℓ)
  const Vector task = make_task({0.5, 0.1, 0.4, 0.4, 0.1});
  EXPECT_NEAR(trust_step(b, task), 0.5 * 1.0 * 0.5 * 0.75 * 1.0, 1e-15);
  Vector above = task;
  above[4] = 0.8;  // exactly on u in one dimension: trust vanishes
  EXPECT_DOUBLE_EQ(trust_step(b, above), 0.0);
}

TEST(PsiLogistic, MatchesNumericalIntegrationForZetaOne) {
  for (double beta : {2.0, 10.0, 50.0}) {
    for (double r : {0.0, 0.2, 0.45, 0.5, 0.8, 1.0}) {
      EXPECT_NEAR(psi_logistic(r, 0.3, 0.6, beta), psi_integrated(r, 0.3, 0.6, beta, 1.0, 200),
                  1e-9)
          << "β=" << beta << " λ̄=" << r;
    }
  }
}

TEST(PsiLogistic, ApproachesTheStepFormForLargeBeta) {
  for (double r : {0.1, 0.35, 0.5, 0.65, 0.9}) {
    EXPECT_NEAR(psi_logistic(r, 0.3, 0.7, 1e6), psi_step(r, 0.3, 0.7), 1e-5);
  }
}

TEST(PsiLogistic, CollapsedBoundsGiveTheLogisticAtTheBound) {
  EXPECT_NEAR(psi_logistic(0.5, 0.5, 0.5, 10.0), 0.5, 1e-15);
  EXPECT_NEAR(psi_logistic(0.6, 0.5, 0.5, 10.0), 1.0 / (1.0 + std::exp(1.0)), 1e-15);
}

TEST(PsiLogistic, StaysFiniteForHugeBeta) {
  const double psi = psi_logistic(0.2, 0.3, 0.7, 1e12);
  EXPECT_TRUE(std::isfinite(psi));
  EXPECT_NEAR(psi, 1.0, 1e-9);
}

TEST(ExpectedTotalReward, IsTrustTimesRewardMinusCost) {
  EXPECT_DOUBLE_EQ(expected_total_reward(0.8, 1.0, 0.0, 0.25), 0.8 - 0.25);
  EXPECT_DOUBLE_EQ(expected_total_reward(0.5, 1.0, -0.5, 0.0), 0.25);
}
