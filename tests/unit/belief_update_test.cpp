// Beliefs travel as updates: every belief when an agent introduces itself (or a reader joins),
// then only what changed. A reader that applies them holds exactly the agent's beliefs.
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/team_beliefs.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;

namespace {

Scenario default_team() {
  return config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                               "/config/scenarios/default.yaml");
}

Vector task(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

void expect_same(const BeliefSnapshot& expected, const BeliefSnapshot& held) {
  EXPECT_EQ(expected.version, held.version);
  ASSERT_EQ(expected.beliefs.size(), held.beliefs.size());
  for (std::size_t p = 0; p < expected.beliefs.size(); ++p) {
    EXPECT_EQ(expected.beliefs[p].lower, held.beliefs[p].lower) << p;
    EXPECT_EQ(expected.beliefs[p].upper, held.beliefs[p].upper) << p;
  }
  EXPECT_EQ(expected.observations, held.observations);
}

}  // namespace

TEST(BeliefUpdate, ADeltaCarriesOnlyTheMembersThatChanged) {
  const Scenario s = default_team();
  TeamBeliefs arm(s, 2);
  const BeliefUpdate intro = arm.take_update(true);
  EXPECT_TRUE(intro.full);
  EXPECT_EQ(intro.beliefs.size(), s.agents.size());
  arm.observe(0, task(0.3, 0.4), true);  // alice
  arm.skip();                            // an outcome it does not learn from
  arm.observe(0, task(0.6, 0.2), false);
  const BeliefUpdate delta = arm.take_update(false);
  EXPECT_FALSE(delta.full);
  EXPECT_EQ(delta.base_version, 0u);
  EXPECT_EQ(delta.version, 3u);
  ASSERT_EQ(delta.beliefs.size(), 1u);  // alice only, once
  EXPECT_EQ(delta.beliefs[0].peer, 0u);
  EXPECT_EQ(delta.beliefs[0].observations, 2u);
  arm.skip();
  const BeliefUpdate version_only = arm.take_update(false);
  EXPECT_TRUE(version_only.beliefs.empty());  // still says which version it is at
  EXPECT_EQ(version_only.base_version, 3u);
  EXPECT_EQ(version_only.version, 4u);
}

TEST(BeliefUpdate, AReaderApplyingTheUpdatesHoldsTheAgentsBeliefs) {
  const Scenario s = default_team();
  TeamBeliefs bob(s, 1);
  BeliefSnapshot held;
  ASSERT_EQ(apply_update(bob.take_update(true), held), BeliefApply::Applied);
  const double tasks[][2] = {{0.1, 0.9}, {0.7, 0.3}, {0.5, 0.5}, {0.2, 0.2}, {0.9, 0.8}};
  AgentIndex who = 0;
  for (const auto& t : tasks) {
    bob.observe(who, task(t[0], t[1]), t[0] < 0.6);
    who = (who + 1) % s.agents.size();
    EXPECT_EQ(apply_update(bob.take_update(false), held), BeliefApply::Applied);
    expect_same(bob.snapshot(), held);
  }
}

TEST(BeliefUpdate, ADeltaAfterOneNeverHeldWaitsForAFullUpdate) {
  const Scenario s = default_team();
  TeamBeliefs arm(s, 2);
  BeliefSnapshot held;
  apply_update(arm.take_update(true), held);
  arm.observe(0, task(0.3, 0.4), true);
  const BeliefUpdate lost = arm.take_update(false);  // never reaches the reader
  arm.observe(3, task(0.2, 0.5), false);
  const BeliefUpdate after = arm.take_update(false);
  EXPECT_EQ(apply_update(after, held), BeliefApply::Gap);
  EXPECT_EQ(held.version, 0u);  // nothing changed
  EXPECT_EQ(apply_update(arm.take_update(true), held), BeliefApply::Applied);
  expect_same(arm.snapshot(), held);
  EXPECT_EQ(apply_update(lost, held), BeliefApply::Stale);  // late: older than what is held
}

TEST(BeliefUpdate, ADeltaAppliesOnTopOfAnyStateBetweenItsBaseAndItsVersion) {
  // A reader that joined between two deltas: the full update it was sent is newer than the
  // delta's base; the delta still carries everything that changed since.
  const Scenario s = default_team();
  TeamBeliefs arm(s, 2);
  arm.take_update(true);
  arm.observe(0, task(0.3, 0.4), true);
  BeliefSnapshot late;
  apply_update(full_update(arm.snapshot()), late);  // at version 1
  arm.observe(3, task(0.2, 0.5), false);
  const BeliefUpdate delta = arm.take_update(false);  // base 0, version 2: alice and rover
  EXPECT_EQ(delta.base_version, 0u);
  EXPECT_EQ(apply_update(delta, late), BeliefApply::Applied);
  expect_same(arm.snapshot(), late);
}

TEST(BeliefUpdate, TheCoordinatorAsksForAllTheBeliefsOfAnAgentItHoldsWithAGap) {
  Scenario s = default_team();
  s.team.replicate_beliefs = false;  // held as published (replicated: belief_replica_test.cpp)
  Coordination c(s);
  Coordination::Output out;
  TeamBeliefs arm(s, 2);
  c.on_beliefs(arm.take_update(true), 0.0, out);
  arm.observe(0, task(0.3, 0.4), true);
  arm.take_update(false);  // lost on the way
  arm.observe(0, task(0.5, 0.1), false);
  EXPECT_FALSE(c.on_beliefs(arm.take_update(false), 0.0, out).has_value());  // not a rejection
  EXPECT_EQ(c.beliefs_wanted(), std::vector<AgentIndex>{2});
  EXPECT_EQ(c.counters().belief_gaps, 1u);
  EXPECT_EQ(c.beliefs()[2].version, 0u);
  c.on_beliefs(arm.take_update(true), 0.0, out);  // what the agent sends when it hears its name
  EXPECT_TRUE(c.beliefs_wanted().empty());
  expect_same(arm.snapshot(), c.beliefs()[2]);
}
