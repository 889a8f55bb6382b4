#include "trustalloc/core/allocation.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;

namespace {
Candidate human(double e, int assigned) {
  return {e, assigned, AgentKind::Human};
}
Candidate robot(double e, int assigned) {
  return {e, assigned, AgentKind::Robot};
}
}  // namespace

TEST(Allocate, PicksTheLargestExpectedReward) {
  const Decision d = allocate({robot(0.1, 0), human(0.3, 5), robot(0.2, 0)}, 0.0);
  EXPECT_EQ(d.agent, 1u);
  EXPECT_DOUBLE_EQ(d.expected_reward, 0.3);
}

TEST(Allocate, AnExactTieGoesToTheAgentWithFewerTasks) {
  EXPECT_EQ(allocate({human(0.3, 4), robot(0.3, 2)}, 0.0).agent, 1u);
}

TEST(Allocate, AnExactTieWithEqualTaskCountsGoesToTheHuman) {
  EXPECT_EQ(allocate({robot(0.3, 2), human(0.3, 2)}, 0.0).agent, 1u);
}

TEST(Allocate, AnExactTieBetweenEqualsGoesToTheLowestIndex) {
  EXPECT_EQ(allocate({robot(0.2, 1), robot(0.3, 1), robot(0.3, 1)}, 0.0).agent, 1u);
}

TEST(Allocate, WithinToleranceFewerTasksWinsOverAHigherReward) {
  EXPECT_EQ(allocate({robot(0.30, 3), robot(0.28, 1)}, 0.05).agent, 1u);
}

TEST(Allocate, OutsideToleranceTheHigherRewardWins) {
  EXPECT_EQ(allocate({robot(0.30, 3), robot(0.20, 1)}, 0.05).agent, 0u);
}

TEST(Allocate, RoundingNoiseIsStillATie) {
  EXPECT_EQ(allocate({robot(0.3, 1), human(0.1 + 0.2, 1)}, 0.0).agent, 1u);
}

TEST(Allocate, NegativeRewardsStillPickTheLeastBad) {
  EXPECT_EQ(allocate({robot(-0.5, 0), robot(-0.1, 9)}, 0.0).agent, 1u);
}
