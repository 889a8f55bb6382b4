#include "builders.hpp"

#include "trustalloc/core/natural_update.hpp"
#include "trustalloc/core/trust.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;
using test::make_bounds;
using test::make_task;

namespace {

void expect_bounds(const Bounds& b, double lower, double upper, const char* step) {
  EXPECT_NEAR(b.lower[0], lower, 1e-15) << step;
  EXPECT_NEAR(b.upper[0], upper, 1e-15) << step;
}

}  // namespace

// Worked by hand from Algorithm 1, one dimension, starting from [0, 1].
TEST(NaturalUpdate, FollowsAlgorithmOneStepByStep) {
  Bounds b = Bounds::uninformed(1);
  natural_update(b, make_task({0.3}), true);  // 0.3 ≤ u, > ℓ: ℓ ← 0.3
  expect_bounds(b, 0.3, 1.0, "success at 0.3");
  natural_update(b, make_task({0.8}), false);  // 0.8 ≥ ℓ, < u: u ← 0.8
  expect_bounds(b, 0.3, 0.8, "failure at 0.8");
  natural_update(b, make_task({0.9}), true);  // 0.9 > u: u ← 0.9
  expect_bounds(b, 0.3, 0.9, "success at 0.9");
  natural_update(b, make_task({0.2}), false);  // 0.2 < ℓ: ℓ ← 0.2
  expect_bounds(b, 0.2, 0.9, "failure at 0.2");
  natural_update(b, make_task({0.1}), true);  // 0.1 ≤ ℓ: nothing learned
  expect_bounds(b, 0.2, 0.9, "success at 0.1");
  natural_update(b, make_task({0.95}), false);  // 0.95 ≥ u: nothing learned
  expect_bounds(b, 0.2, 0.9, "failure at 0.95");
  natural_update(b, make_task({0.5}), true);
  expect_bounds(b, 0.5, 0.9, "success at 0.5");
}

TEST(NaturalUpdate, DimensionsUpdateIndependently) {
  Bounds b = Bounds::uninformed(2);
  natural_update(b, make_task({0.4, 0.7}), false);  // u ← λ̄ in both
  natural_update(b, make_task({0.2, 0.9}), true);  // dim 0: ℓ ← 0.2; dim 1: 0.9 > u → u ← 0.9
  EXPECT_DOUBLE_EQ(b.lower[0], 0.2);
  EXPECT_DOUBLE_EQ(b.upper[0], 0.4);
  EXPECT_DOUBLE_EQ(b.lower[1], 0.0);
  EXPECT_DOUBLE_EQ(b.upper[1], 0.9);
}

TEST(NaturalUpdate, ACollapsedIntervalIsWidenedAroundItsPoint) {
  Bounds b = make_bounds({0.5}, {0.9});
  natural_update(b, make_task({0.5}), false);  // u ← 0.5 = ℓ
  EXPECT_NEAR(b.upper[0] - b.lower[0], kMinNaturalWidth, 1e-12);
  EXPECT_NEAR(0.5 * (b.lower[0] + b.upper[0]), 0.5, 1e-12);
}

TEST(NaturalUpdate, AWidenedIntervalStaysInsideTheUnitInterval) {
  Bounds b = make_bounds({0.9}, {1.0});
  natural_update(b, make_task({1.0}), true);  // ℓ ← 1 = u
  EXPECT_GE(b.lower[0], 0.0);
  EXPECT_LE(b.upper[0], 1.0);
  EXPECT_NEAR(b.upper[0] - b.lower[0], kMinNaturalWidth, 1e-12);
}

TEST(NaturalTrust, ZetaOneEqualsTheLogisticClosedForm) {
  const Bounds b = make_bounds({0.3, 0.5}, {0.6, 0.9});
  NaturalTrustParams p{test::make_vec({20.0, 35.0}), test::make_vec({1.0, 1.0}), 64};
  const Vector task = make_task({0.45, 0.8});
  EXPECT_NEAR(trust_natural(b, task, p),
              psi_logistic(0.45, 0.3, 0.6, 20.0) * psi_logistic(0.8, 0.5, 0.9, 35.0), 1e-9);
}

TEST(NaturalTrust, SkepticismLowersTrust) {
  const Bounds b = make_bounds({0.3}, {0.6});
  NaturalTrustParams trusting{test::make_vec({20.0}), test::make_vec({1.0}), 10};
  NaturalTrustParams skeptic{test::make_vec({20.0}), test::make_vec({3.0}), 10};
  const Vector task = make_task({0.45});
  EXPECT_LT(trust_natural(b, task, skeptic), trust_natural(b, task, trusting));
}

TEST(NaturalTrust, FallsAsTheTaskGetsHarder) {
  const Bounds b = make_bounds({0.3}, {0.6});
  NaturalTrustParams p{test::make_vec({15.0}), test::make_vec({2.0}), 10};
  double previous = 2.0;
  for (double r = 0.0; r <= 1.0; r += 0.05) {
    const double t = trust_natural(b, make_task({r}), p);
    EXPECT_LT(t, previous) << "λ̄=" << r;
    previous = t;
  }
}
