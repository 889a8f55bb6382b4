#include "builders.hpp"

#include "trustalloc/core/types.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace trustalloc;
using test::make_vec;

TEST(CheckPoint, AcceptsPointsOfTheHypercubeIncludingItsFaces) {
  EXPECT_FALSE(check_point(make_vec({0.0, 1.0, 0.5}), 3));
}

TEST(CheckPoint, NamesWrongDimensionNaNAndOutOfRange) {
  EXPECT_EQ(*check_point(make_vec({0.1}), 2), "has 1 components, expected 2");
  EXPECT_EQ(*check_point(make_vec({0.1, std::nan("")}), 2), "component 1 is not a finite number");
  EXPECT_NE(check_point(make_vec({1.5, 0.1}), 2)->find("component 0 = 1.5"), std::string::npos);
  EXPECT_TRUE(check_point(make_vec({-0.01, 0.1}), 2));
  EXPECT_TRUE(check_point(make_vec({INFINITY, 0.1}), 2));
}

TEST(CheckBounds, RejectsLowerAboveUpper) {
  EXPECT_FALSE(check_bounds(Bounds::uninformed(2), 2));
  EXPECT_EQ(*check_bounds(test::make_bounds({0.2, 0.6}, {0.3, 0.5}), 2),
            "lower bound exceeds upper bound in component 1");
}

TEST(Bounds, AroundIsClippedToTheUnitInterval) {
  const Bounds b = Bounds::around(make_vec({0.005, 0.5}), 0.01);
  EXPECT_DOUBLE_EQ(b.lower[0], 0.0);
  EXPECT_DOUBLE_EQ(b.upper[0], 0.015);
  EXPECT_DOUBLE_EQ(b.lower[1], 0.49);
}
