// WorkView and the coordinator's capacity-aware rule: where the work an allocator knows of leaves
// a new task (start, workload, fatigue), the effective trust it makes of that, and the choice.
#include "trustalloc/core/work_forecast.hpp"

#include "trustalloc/core/agent_work.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include "builders.hpp"
#include "trustalloc/core/coordination.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace trustalloc {
namespace {

// A person (ann) and a robot (rob) equally able (0.9, believed within ±0.01), the robot three
// times as dear; d₀ = 0.4 + 1.2·max λ̄ and 0.15 + 0.30·max λ̄, max_wait 5; everyone judges by
// artificial trust, no negotiation.
Scenario pair() {
  Scenario s;
  s.name = "pair";
  s.outcome.eta = 0.02;
  s.reward.success = LinearForm::sum(2, 0.5);
  s.reward.failure = LinearForm::zero(2);
  const Bounds belief = test::make_bounds({0.89, 0.89}, {0.91, 0.91});
  s.agents.push_back(
      test::make_agent("ann", AgentKind::Human, test::make_vec({0.9, 0.9}), belief, 0.1));
  s.agents.push_back(
      test::make_agent("rob", AgentKind::Robot, test::make_vec({0.9, 0.9}), belief, 0.3));
  s.time.emplace();
  s.time->phases = {LoadPhase{60.0, 1.0}};
  s.team.humans_use_natural_trust = false;
  s.team.negotiation.enabled = false;
  s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  return s;
}

const Vector kHalf = Vector::Constant(2, 0.5);
// Near ann's capability: a tired person's κ_F·F takes it past what she is believed able to do.
const Vector kHard = Vector::Constant(2, 0.85);
constexpr std::size_t kAnn = 0, kRob = 1;

TEST(WorkView, ARobotsTaskStartsWhenTheTasksItHoldsAreExpectedDone) {
  const Scenario s = pair();
  WorkView v(s, kRob);
  const double d = 0.15 + 0.30 * 0.5;
  EXPECT_DOUBLE_EQ(v.forecast(2.0).points[0].start, 2.0) << "idle: at once";
  v.assigned(1, kHalf, 2.0);
  v.assigned(2, kHalf, 2.0);
  EXPECT_DOUBLE_EQ(v.forecast(2.0).points[0].start, 2.0 + 2 * d);
  // Still running past its expected end (no outcome yet): not done before now.
  EXPECT_DOUBLE_EQ(v.forecast(2.0 + 1.5 * d).points[0].start, 2.0 + 2.5 * d);
  v.finished(1, 2.0 + d, std::nullopt);
  EXPECT_EQ(v.held(), 1u);
  EXPECT_DOUBLE_EQ(v.forecast(2.0 + d).points[0].start, 2.0 + 2 * d);
  v.removed(2);  // reallocated
  EXPECT_DOUBLE_EQ(v.forecast(2.0 + d).points[0].start, 2.0 + d);
}

TEST(WorkView, ATaskThatWillBeMissedTakesNoTimeAndOneThatWaitsTooLongHasNoChance) {
  const Scenario s = pair();
  WorkView v(s, kRob);
  const double d = 0.15 + 0.30 * 0.5;
  auto trust = [](const Vector&) { return 0.8; };
  for (std::uint64_t k = 0; k < 10; ++k) v.assigned(k, kHalf, 0.0);
  const Forecast soon = v.forecast(0.0);
  EXPECT_NEAR(soon.points[0].start, 10 * d, 1e-9);
  EXPECT_DOUBLE_EQ(effective_trust(soon, s.time->capacity, kHalf, trust), 0.8) << "in time";
  for (std::uint64_t k = 10; k < 40; ++k) v.assigned(k, kHalf, 0.0);
  // Tasks 0..16 start within max_wait (16·0.3 ≤ 5); the rest will be missed and take no time.
  const Forecast late = v.forecast(0.0);
  EXPECT_NEAR(late.points[0].start, 17 * d, 1e-9);
  EXPECT_GT(late.points[0].start - late.arrival, late.max_wait);
  EXPECT_EQ(effective_trust(late, s.time->capacity, kHalf, trust), 0.0) << "it would be missed";
}

TEST(WorkView, APersonsReportedFatigueLowersTheirEffectiveTrust) {
  const Scenario s = pair();
  const CapacityParams& c = s.time->capacity;
  auto trust = [](const Vector& x) { return x.maxCoeff() < 0.55 ? 0.95 : 0.5; };
  WorkView v(s, kAnn);
  const Forecast prior = v.forecast(0.0);
  ASSERT_EQ(prior.count, 3);
  EXPECT_NEAR(prior.mean().f, 0.5 * c.f0_max, 1e-12) << "the filter's prior until a report";
  v.assigned(1, kHalf, 0.0);
  v.finished(1, 1.0, CapacityReport{0.3, 0.05, 0.0});
  const Forecast rested = v.forecast(1.0);
  v.assigned(2, kHalf, 1.0);
  v.finished(2, 2.0, CapacityReport{0.5, 0.8, 0.05});
  const Forecast tired = v.forecast(2.0);
  EXPECT_NEAR(rested.mean().f, 0.05, 1e-12) << "reported at this very minute";
  EXPECT_NEAR(tired.mean().f, 0.8, 1e-12);
  EXPECT_NEAR(tired.points[2].f - tired.points[1].f, std::sqrt(3.0) * 0.05, 1e-12);
  const double t_rested = effective_trust(rested, c, kHalf, trust);
  const double t_tired = effective_trust(tired, c, kHalf, trust);
  // Rested: 0.5 + κ_F·0.05 stays under 0.55, lapses small; tired: past it, and lapses grow.
  EXPECT_GT(t_rested, 0.85);
  EXPECT_LT(t_tired, 0.5);
  // Fatigue recovers while idle: ten minutes later the same report weighs less.
  EXPECT_LT(v.forecast(12.0).mean().f, 0.8 * std::exp(-c.mu_f * 9.0));
}

// Every agent's beliefs reflect `outcomes` outcomes (unchanged): the coordinator may decide.
void beliefs_at(Coordination& c, std::uint64_t outcomes) {
  Coordination::Output out;
  for (BeliefSnapshot b : c.beliefs()) {
    b.version = outcomes;
    c.on_snapshot(b, 0.0, out);
  }
}

// The coordinator allocates with the queues it knows and the capacity its people report: the
// person is the better choice while rested and idle; once they report being tired, the robot.
TEST(WorkView, TheCoordinatorGivesATiredPersonsTaskToTheRobot) {
  const Scenario s = pair();
  Coordination c(s);
  Coordination::Output out;
  auto decide = [&](std::uint64_t id, double minute) {
    out.clear();
    c.on_task({id, kHard, minute}, 0.0, out);
    EXPECT_EQ(out.assignments.size(), 1u);
    return out.assignments.empty() ? s.agents.size() : out.assignments[0].assignee;
  };
  ASSERT_EQ(decide(0, 0.0), kAnn) << "cheaper and as able";
  Outcome done{0, kAnn, true};
  done.finished = 1.0;
  done.capacity = CapacityReport{0.5, 0.9, 0.02};
  out.clear();
  ASSERT_FALSE(c.on_outcome(done, 0.0, out));
  beliefs_at(c, 1);
  EXPECT_EQ(decide(1, 1.0), kRob) << "she said she is exhausted";
  // Blind to capacity, the same team keeps giving her the work.
  Scenario blind = s;
  blind.time->team_uses_capacity = false;
  Coordination b(blind);
  out.clear();
  b.on_task({0, kHard, 0.0}, 0.0, out);
  b.on_outcome(done, 0.0, out);
  beliefs_at(b, 1);
  out.clear();
  b.on_task({1, kHard, 1.0}, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_EQ(out.assignments[0].assignee, kAnn);
}

// The time price (docs/capacity.md) in the coordinator's rule: each candidate's E is charged
// ρ × the nominal minutes the task claims of it. The person is cheaper but three times slower on
// a hard task (1.42 min against 0.405): at ρ = 0.3 the robot's time is worth its higher cost.
TEST(WorkView, TheTimePriceGivesTheTaskToTheAgentWhoseTimeItCostsLeast) {
  for (const double rho : {0.0, 0.3}) {
    Scenario s = pair();
    s.time->time_price = rho;
    Coordination c(s);
    Coordination::Output out;
    c.on_task({0, kHard, 0.0}, 0.0, out);
    ASSERT_EQ(out.assignments.size(), 1u);
    EXPECT_EQ(out.assignments[0].assignee, rho > 0 ? kRob : kAnn) << "ρ = " << rho;
  }
}

TEST(WorkView, TheCoordinatorSpreadsABurstOverTheQueues) {
  const Scenario s = pair();
  Coordination c(s);
  Coordination::Output out;
  int robot = 0;
  for (std::uint64_t k = 0; k < 30; ++k) {
    out.clear();
    c.on_task({k, kHalf, 0.0}, 0.0, out);
    ASSERT_EQ(out.assignments.size(), 1u);
    robot += out.assignments[0].assignee == kRob;
  }
  // Thirty tasks at once: more than the person can start within max_wait, so the robot,
  // dearer, takes some; blind, everything would queue behind her.
  EXPECT_GT(robot, 0);
  EXPECT_LT(robot, 30);
}

// Virtual time (docs/capacity.md): the task that arrives at minute t is decided once every agent
// holding an unfinished task has said its work reached t, every outcome it published by then has
// been heard, and the beliefs reflect them; the clock then moves to the next arrival, and to the
// end of the shift after the last task.
TEST(Coordination, InVirtualTimeATaskWaitsForTheWorkOfEveryBusyAgentUpToItsArrival) {
  Scenario s = pair();
  s.tasks_per_run = 3;
  Coordination c(s);
  c.run_in_virtual_time();
  Coordination::Output out;
  EXPECT_LT(c.clock(), 0);
  c.on_task({0, kHard, 0.5}, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u) << "nobody busy: decided at once";
  const AgentIndex first = out.assignments[0].assignee;
  EXPECT_EQ(c.clock(), 0.5);
  EXPECT_EQ(c.latest_given()[first], 1u) << "task 0";
  out.clear();
  c.on_task({1, kHard, 2.0}, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "task 0's assignee has not worked to minute 2";
  EXPECT_EQ(c.clock(), 2.0);
  AgentStatus status{first, 1};
  status.clock_reached = 2.0;
  status.outcomes_published = 1;  // task 0, finished by minute 2: not heard yet
  c.on_agent_status(status, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "its outcome is not here";
  Outcome done{0, first, true};
  done.finished = 1.5;
  c.on_outcome(done, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "the beliefs do not reflect it yet";
  for (BeliefSnapshot b : c.beliefs()) {  // every agent's beliefs reflect that outcome
    b.version = 1;
    c.on_snapshot(b, 0.0, out);
  }
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_EQ(out.assignments[0].task_id, 1u);
  out.clear();
  c.on_task({2, kHard, 2.5}, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "task 1's assignee is busy again";
  AgentStatus second{out.assignments.empty() ? c.entry(1)->assignee : first, 1};
  second.clock_reached = 2.5;
  second.outcomes_published = second.agent == first ? 1 : 0;
  c.on_agent_status(second, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u) << "its work reached 2.5 with nothing finished";
  EXPECT_EQ(c.clock(), kEndOfShift) << "every task of the shift decided";
}

// A person in the loop: each task from when it reached her (or she finished the one before) to her
// answer; her workload from that schedule, her filter from her answers and her reports.
TEST(ObservedWork, APersonsTasksRunOneAfterAnotherAndHerReportMovesHerEstimate) {
  const Scenario s = pair();
  const TrusteeModel belief(s.agents[kAnn].belief, s.agents[kAnn].model);
  ObservedWork rested(s, kAnn, 5), tired(s, kAnn, 5);
  for (ObservedWork* w : {&rested, &tired}) {
    w->received(1, kHalf, 0.0);
    w->received(2, kHalf, 0.5);  // waits for the first
    ASSERT_TRUE(w->answered(1, true, 1.0, belief));
    EXPECT_DOUBLE_EQ(w->free_since(), 1.0);
    const auto r = w->answered(2, true, 99.0, belief, 1.5);  // she says it took 1.5 minutes
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(w->free_since(), 2.5) << "from the first's end, for 1.5 minutes";
    EXPECT_GT(r->u, 0.2) << "busy 2.5 minutes in a row";
    EXPECT_FALSE(w->answered(3, true, 3.0, belief)) << "never received";
  }
  const double before = tired.report().f;
  for (int k = 0; k < 5; ++k) {
    rested.self_report(1, 2.5);
    tired.self_report(9, 2.5);
  }
  EXPECT_GT(tired.report().f, before + 0.1);
  EXPECT_LT(rested.report().f, before);
  EXPECT_FALSE(tired.report_due(100.0)) << "no self-report period in this scenario";
}

}  // namespace
}  // namespace trustalloc
