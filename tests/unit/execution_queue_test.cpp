// ExecutionQueue: one agent's FIFO queue in time — one task at a time, missed past max_wait, a
// person's state over busy and idle intervals setting durations and success.
#include "trustalloc/core/execution_queue.hpp"

#include "trustalloc/config/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace trustalloc {
namespace {

using Kind = ExecutionEvent::Kind;

// A person (ann) and a robot (rob), d₀ = 0.4 + 1.2·max λ̄ and 0.15 + 0.30·max λ̄, max_wait 5.
Scenario pair() {
  return config::parse_scenario(R"(name: pair
dimensions: 2
seed: 1
tasks: {count: 10, distribution: uniform}
outcome: {model: logistic, eta: 0.02}
reward: {success: {weights: [0.5, 0.5]}}
kinds:
  human: {cost: {weights: [0.1, 0.1]}}
  robot: {cost: {weights: [0.05, 0.05]}}
agents:
  - {id: ann, kind: human, capabilities: [0.9, 0.9], belief: {lower: [0, 0], upper: [1, 1]}}
  - {id: rob, kind: robot, capabilities: [0.9, 0.9], belief: {lower: [0, 0], upper: [1, 1]}}
time: {shift_minutes: 60, mean_gap: 1.0, max_wait: 5}
methods: {trust: {}}
)",
                                "pair.yaml");
}

QueuedTask task(std::uint64_t id, double arrival, double level = 0.5) {
  return {id, Vector::Constant(2, level), arrival, 0.0, 0.0};
}

TEST(ExecutionQueue, ARobotExecutesItsTasksOneAtATimeInTheOrderTheyCame) {
  const Scenario s = pair();
  ExecutionQueue q(s, 1, PersonTraits{});
  q.push(task(1, 0.0));
  q.push(task(2, 0.1));
  const double d = 0.15 + 0.30 * 0.5;
  auto e = q.advance(0.0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, Kind::Started);
  EXPECT_EQ(e[0].run.job.task, 1u);
  EXPECT_TRUE(q.advance(d * 0.99).empty()) << "busy until its first task is done";
  e = q.advance(d);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, Kind::Finished);
  EXPECT_DOUBLE_EQ(e[0].at, d);
  EXPECT_TRUE(e[0].run.success) << "a draw of 0 always succeeds";
  EXPECT_EQ(e[1].kind, Kind::Started);
  EXPECT_EQ(e[1].run.job.task, 2u);
  EXPECT_DOUBLE_EQ(e[1].at, d) << "the next task starts when the agent is free";
  EXPECT_DOUBLE_EQ(q.free_since(), d);
}

TEST(ExecutionQueue, ATaskThatWouldStartPastMaxWaitIsMissedAndTakesNoTime) {
  const Scenario s = pair();
  ExecutionQueue q(s, 1, PersonTraits{});
  QueuedTask long_one = task(1, 0.0);
  q.push(long_one);
  q.advance(0.0);
  // The robot is busy for 0.3 min: push tasks that arrived long before they could start.
  q.push(task(2, -5.0));  // would start at 0.3, 5.3 min after it came: missed
  q.push(task(3, 0.2));
  const auto e = q.advance(0.3);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].kind, Kind::Finished);
  EXPECT_EQ(e[1].kind, Kind::Missed);
  EXPECT_EQ(e[1].run.job.task, 2u);
  EXPECT_EQ(e[2].kind, Kind::Started);
  EXPECT_EQ(e[2].run.job.task, 3u);
  EXPECT_DOUBLE_EQ(e[2].at, 0.3) << "the miss took no time";
}

TEST(ExecutionQueue, APersonTiresWhileBusyRecoversWhileIdleAndSlowsDownWhenTired) {
  const Scenario s = pair();
  const CapacityParams& c = s.time->capacity;
  PersonTraits traits;
  traits.f0 = 0.3;
  ExecutionQueue q(s, 0, traits);
  EXPECT_DOUBLE_EQ(q.state().f, 0.3);
  QueuedTask t1 = task(1, 0.0, 0.8);
  t1.duration_draw = 0.5;
  q.push(t1);
  auto e = q.advance(0.0);
  ASSERT_EQ(e.size(), 1u);
  const double nominal = 0.4 + 1.2 * 0.8;
  EXPECT_DOUBLE_EQ(e[0].run.nominal, nominal);
  const double d = human_duration(c, nominal, 0.3, 0.5);
  EXPECT_DOUBLE_EQ(e[0].run.finish, d);
  EXPECT_GT(d, nominal) << "a tired person is slower, and z = 0.5 adds to it";
  e = q.advance(d);
  ASSERT_EQ(e.size(), 1u);
  const CapacityState busy = after_busy({0, 0.3}, d, intensity(c, t1.requirements), traits, c);
  EXPECT_DOUBLE_EQ(e[0].after.f, busy.f);
  EXPECT_GT(e[0].after.f, 0.3);
  EXPECT_GT(e[0].after.u, 0.0);
  q.push(task(2, d + 10.0));
  e = q.advance(d + 10.0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].idle, 10.0);
  const CapacityState rested = after_idle(busy, 10.0, traits, c);
  EXPECT_DOUBLE_EQ(e[0].run.at_start.f, rested.f);
  EXPECT_LT(e[0].run.at_start.f, busy.f);
}

TEST(ExecutionQueue, SuccessIsTheDrawAgainstTheCapacityAdjustedProbability) {
  const Scenario s = pair();
  PersonTraits traits;
  traits.f0 = 0.9;
  ExecutionQueue q(s, 0, traits);
  const Vector x = Vector::Constant(2, 0.85);
  const double tired = q.success_probability(x, {0.0, 0.9});
  const double rested = q.success_probability(x, {0.5, 0.0});
  EXPECT_LT(tired, rested) << "fatigue slides the capability down and adds lapses";
  QueuedTask t = task(1, 0.0, 0.85);
  t.outcome_draw = 0.5 * (tired + rested);  // between the two: fails while tired
  q.push(t);
  const auto e = q.advance(std::numeric_limits<double>::infinity());
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FALSE(e[1].run.success);
}

TEST(ExecutionQueue, AdvancingInStepsGivesTheEventsOfOneAdvance) {
  const Scenario s = pair();
  PersonTraits traits;
  traits.f0 = 0.2;
  ExecutionQueue one(s, 0, traits), steps(s, 0, traits);
  for (int k = 0; k < 24; ++k) {
    QueuedTask t = task(static_cast<std::uint64_t>(k), 0.3 * k, 0.1 * (k % 9));
    t.duration_draw = std::sin(k);
    t.outcome_draw = 0.04 * k;
    one.push(t);
    steps.push(t);
  }
  const auto all = one.advance(100.0);
  std::vector<ExecutionEvent> stepped;
  for (double t = 0; t <= 100.0; t += 0.37) {
    for (auto& e : steps.advance(t)) stepped.push_back(e);
  }
  for (auto& e : steps.advance(100.0)) stepped.push_back(e);
  ASSERT_EQ(all.size(), stepped.size());
  int missed = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].kind, stepped[i].kind) << i;
    EXPECT_DOUBLE_EQ(all[i].at, stepped[i].at) << i;
    EXPECT_EQ(all[i].run.success, stepped[i].run.success) << i;
    missed += all[i].kind == Kind::Missed;
  }
  EXPECT_GT(missed, 0) << "a task every 0.3 min is more than she can do: some are missed";
}

}  // namespace
}  // namespace trustalloc
