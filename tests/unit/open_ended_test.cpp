// An open-ended team (a scenario without tasks.count): what the coordinator and the agents hold
// stays bounded however many tasks pass, and what left their memory is still known by id and
// still counted.
#include "in_memory_team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/id_ranges.hpp"
#include "trustalloc/core/limits.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace trustalloc;

namespace {

TEST(IdRanges, MergesNeighboursInAnyOrderAndKnowsWhatItHolds) {
  IdRanges ids;
  for (std::uint64_t id : {5, 7, 6, 1, 3, 2, 9}) ids.insert(id);
  EXPECT_EQ(ids.size(), 7u);
  EXPECT_EQ(ids.ranges(), 3u) << "[1, 4), [5, 8), [9, 10)";
  for (std::uint64_t id : {1, 2, 3, 5, 6, 7, 9}) EXPECT_TRUE(ids.contains(id)) << id;
  for (std::uint64_t id : {0, 4, 8, 10}) EXPECT_FALSE(ids.contains(id)) << id;
  ids.insert(4);
  ids.insert(8);
  ids.insert(8);  // again: nothing
  EXPECT_EQ(ids.ranges(), 1u);
  EXPECT_EQ(ids.size(), 9u);
  // Two sources numbering from their own bases cost a range each.
  for (std::uint64_t k = 0; k < 1000; ++k) {
    ids.insert(1'000'000 + (k ^ 1));  // pairs out of order
    ids.insert(20 + k);
  }
  EXPECT_EQ(ids.ranges(), 3u) << "[1, 10), then one per source";
  EXPECT_EQ(ids.size(), 2009u);
  EXPECT_TRUE(ids.contains(1'000'999));
  EXPECT_FALSE(ids.contains(1'001'000));
}

struct OpenEndedTeam : ::testing::Test {
  Scenario scenario = [] {
    Scenario s = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                       "/config/scenarios/open-ended.yaml");
    s.team.negotiation.enabled = false;  // the fallback rule settles disagreements: faster
    return s;
  }();

  // Feeds tasks [first, first + count) in bursts of 50 and delivers everything, forgetting what
  // the coordinator's node would forget after each burst; the most the coordinator and any agent
  // held after `settle` tasks.
  struct Held {
    std::size_t coordinator = 0, agent = 0;
  };
  Held feed(TeamSimulation& team, std::uint64_t first, std::uint64_t count, std::uint64_t settle) {
    Held most;
    TaskGenerator generator = scenario.tasks;
    Rng rng(7);
    for (std::uint64_t t = 0; t < count; ++t) {
      team.wire.push_back(TaskRequest{first + t, generator.next(rng)});
      if ((t + 1) % 50 != 0 && t + 1 != count) continue;
      team.pump();
      team.coordinator.take_changed();  // (saved)
      team.coordinator.forget_finished(kOpenEndedKeptTasks);
      if (t < settle) continue;
      most.coordinator = std::max(most.coordinator, team.coordinator.held());
      for (const auto& a : team.agents) most.agent = std::max(most.agent, a.held());
    }
    return most;
  }
};

// The bound does not depend on the tasks run: twice as many tasks, the same most held, and far
// less than the tasks themselves.
TEST_F(OpenEndedTeam, HoldsBoundedStateHoweverManyTasksPass) {
  ASSERT_TRUE(scenario.open_ended());
  TeamSimulation team(scenario, 1);
  const Held first = feed(team, 0, 4000, 2000);
  const Held second = feed(team, 4000, 4000, 0);
  const auto& c = team.coordinator.counters();
  ASSERT_EQ(c.tasks_published, 8000u);
  ASSERT_EQ(c.tasks_completed, 8000u) << "in memory every task finishes in its burst";
  ASSERT_EQ(team.results.size(), 8000u);
  EXPECT_LE(second.coordinator, first.coordinator);
  EXPECT_LE(second.agent, first.agent);
  // The ledger entries, their order and the finished ones' queue: the kept tasks three times.
  EXPECT_LE(second.coordinator, 3 * kOpenEndedKeptTasks + 200);
  EXPECT_LE(second.agent, 2 * kOpenEndedKeptTasks + 200);
  EXPECT_EQ(team.coordinator.order().size(), kOpenEndedKeptTasks);
  EXPECT_EQ(team.coordinator.forgotten().ids.ranges(), 1u) << "ids 0..6975 in one range";
}

// What left memory still counts: the summary's tasks per agent and the team's reward cover every
// task, and a request, outcome or result for a forgotten task changes nothing.
TEST_F(OpenEndedTeam, WhatLeftMemoryIsStillCountedAndStillKnown) {
  TeamSimulation team(scenario, 1);
  feed(team, 0, 3000, 0);
  Coordination& c = team.coordinator;
  const ForgottenTasks& gone = c.forgotten();
  std::uint64_t forgotten = 0;
  for (auto n : gone.tasks) forgotten += n;
  EXPECT_EQ(forgotten, 3000u - kOpenEndedKeptTasks);
  double reward = 0;  // every result as published, against the ledger's sum
  for (const TaskResult& r : team.results) {
    const Vector& x = r.decision.requirements;
    reward += (r.success ? scenario.reward.success(x) : scenario.reward.failure(x)) -
              scenario.agents[r.decision.assignee].cost(x);
  }
  EXPECT_NEAR(team_total_reward(scenario, c), reward, 1e-6);

  const TaskResult old = team.results.front();
  ASSERT_EQ(c.entry(old.decision.task_id), nullptr) << "left memory";
  Coordination::Output out;
  const auto published = c.counters().tasks_published;
  EXPECT_EQ(c.on_task(TaskRequest{old.decision.task_id, old.decision.requirements}, 1e6, out),
            Rejection::Duplicate);
  EXPECT_EQ(c.on_outcome({old.decision.task_id, old.decision.assignee, true}, 1e6, out),
            Rejection::Duplicate);
  EXPECT_EQ(c.counters().tasks_published, published);
  EXPECT_TRUE(out.assignments.empty());
  EXPECT_TRUE(out.results.empty());
  // An agent hearing that result again (a coordinator that took over republishes) learns nothing.
  AgentLogic& agent = team.agents[0];
  const auto version = agent.outcomes_processed();
  AgentLogic::Output said;
  EXPECT_FALSE(agent.on_result(old, said).has_value());
  EXPECT_EQ(agent.outcomes_processed(), version);
  EXPECT_TRUE(said.learned.empty());
}

// A finite run keeps its whole ledger (the summary lists every task), forget or not.
TEST_F(OpenEndedTeam, AFiniteRunForgetsNothing) {
  scenario.tasks_per_run = 1500;
  TeamSimulation team(scenario, 1);
  feed(team, 0, 1500, 0);
  EXPECT_EQ(team.coordinator.order().size(), 1500u);
  EXPECT_EQ(team.coordinator.forgotten().ids.size(), 0u);
}

}  // namespace
