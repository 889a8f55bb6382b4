// node::AgentNode: the trust-agent's lifecycle rules on an in-memory port — introduction,
// persist-before-publish, resume after a restart, what it says again, when its beliefs go out.
#include "builders.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/node/agent_node.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

using namespace trustalloc;

namespace {

// Records what the node sends; `ready` says whether the coordinator can be heard.
struct RecordingPort : node::AgentPort {
  bool ready = false;
  std::vector<std::vector<Outcome>> outcomes;
  std::vector<BeliefUpdate> beliefs;
  std::vector<AgentStatus> statuses;
  std::vector<Preference> preferences;
  std::vector<negotiation::Reply> replies;
  std::function<void(const std::vector<Outcome>&)> on_outcomes;  // called before recording
  void publish(const std::vector<Outcome>& o) override {
    if (on_outcomes) on_outcomes(o);
    outcomes.push_back(o);
  }
  void publish(const BeliefUpdate& u) override { beliefs.push_back(u); }
  void publish(const Preference& p) override { preferences.push_back(p); }
  void publish(const negotiation::Reply& r) override { replies.push_back(r); }
  void publish(const AgentStatus& s) override { statuses.push_back(s); }
  void assert_liveliness() override { ++assertions; }
  int assertions = 0;
  bool coordinator_ready(double) override { return ready; }
  std::string waiting_for() const override { return "the test"; }
  std::vector<std::uint64_t> published_tasks() const {
    std::vector<std::uint64_t> ids;
    for (const auto& batch : outcomes) {
      for (const auto& o : batch) ids.push_back(o.task_id);
    }
    return ids;
  }
};

spdlog::logger& quiet() {
  static spdlog::logger log("agent-node-test", std::make_shared<spdlog::sinks::null_sink_mt>());
  return log;
}

struct AgentNodeTest : ::testing::Test {
  Scenario scenario =
      config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml");
  AgentIndex arm = scenario.agent_index("arm");
  AgentIndex rover = scenario.agent_index("rover");
  RecordingPort port;
  std::filesystem::path dir;

  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("agent-node-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::unique_ptr<node::AgentNode> make(node::AgentOptions options = {},
                                        std::uint64_t incarnation = 1) {
    return std::make_unique<node::AgentNode>(scenario, arm, incarnation, port, quiet(),
                                             std::move(options));
  }
  Assignment decision(std::uint64_t task, AgentIndex to, std::uint64_t sequence) const {
    Assignment a;
    a.task_id = task;
    a.assignee = to;
    a.requirements = test::make_task({0.3, 0.2});
    a.sequence_number = sequence;
    return a;
  }
  void introduce(node::AgentNode& n) {
    port.ready = true;
    n.tick(0.0);
    ASSERT_TRUE(n.introduced());
  }
  // A pipelined team's agent (8 in flight, views may lag 8 outcomes) on the test's clock, `steady`.
  double steady = 0.0;
  std::unique_ptr<node::AgentNode> make_pipelined() {
    scenario.team.max_in_flight = 8;
    scenario.team.staleness = 8;
    node::AgentOptions o;
    o.clock = [this] { return steady; };
    return make(o);
  }
};

TEST_F(AgentNodeTest, IntroducesItselfWithEveryBeliefOnceTheCoordinatorIsReady) {
  auto n = make();
  n->tick(0.0);
  n->tick(1.0);
  EXPECT_FALSE(n->introduced());
  EXPECT_TRUE(port.beliefs.empty()) << "no beliefs before the coordinator hears them";
  EXPECT_FALSE(port.statuses.empty()) << "the status goes out from the start (its liveliness)";
  port.ready = true;
  n->tick(1.1);
  ASSERT_TRUE(n->introduced());
  ASSERT_EQ(port.beliefs.size(), 1u);
  EXPECT_TRUE(port.beliefs[0].full);
  EXPECT_EQ(port.beliefs[0].beliefs.size(), scenario.agents.size());
  n->tick(1.2);
  n->publish_state();
  EXPECT_EQ(port.beliefs.size(), 1u) << "nothing changed since";
}

TEST_F(AgentNodeTest, IntroducesItselfAnywayOnceTheTimeoutHasPassed) {
  auto n = make();
  n->tick(100.0);
  n->tick(129.0);
  EXPECT_FALSE(n->introduced());
  n->tick(130.5);
  EXPECT_TRUE(n->introduced());
  ASSERT_EQ(port.beliefs.size(), 1u);
  EXPECT_TRUE(port.beliefs[0].full);
}

TEST_F(AgentNodeTest, ADirectDecisionIsDoneAtOnceAndItsBroadcastCopyIsNoNews) {
  auto n = make();
  introduce(*n);
  n->on_direct_assignment(decision(1, arm, 1));
  n->after_inputs();
  ASSERT_EQ(port.outcomes.size(), 1u);
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>{1});
  n->on_assignment(decision(1, arm, 1));
  n->after_inputs();
  EXPECT_EQ(port.outcomes.size(), 1u);
  EXPECT_EQ(n->logic().executed(), 1u);
}

TEST_F(AgentNodeTest, SavesABurstBeforeItPublishesItsOutcomes) {
  node::AgentOptions options;
  options.state = (dir / "arm.sqlite").string();
  auto n = make(options);
  introduce(*n);
  bool checked = false;
  port.on_outcomes = [&](const std::vector<Outcome>&) {
    store::AgentStore reader(options.state, scenario, arm);
    const auto saved = reader.load();
    ASSERT_EQ(saved.learned.size(), 1u);
    EXPECT_EQ(saved.learned[0].task_id, 7u);
    EXPECT_EQ(saved.unpublished, std::vector<std::uint64_t>{7})
        << "not marked published before the publish";
    checked = true;
  };
  n->on_direct_assignment(decision(7, arm, 1));
  n->after_inputs();
  EXPECT_TRUE(checked);
  store::AgentStore reader(options.state, scenario, arm);
  EXPECT_TRUE(reader.load().unpublished.empty()) << "marked published after it";
}

TEST_F(AgentNodeTest, ARestartSaysAgainWhatItMayNotHaveSaidThenDoesWhatItHeld) {
  node::AgentOptions held;
  held.state = (dir / "arm.sqlite").string();
  std::vector<Assignment> handed;
  held.execute = [&](const Assignment& a) { handed.push_back(a); };  // a person, slow to answer
  {
    auto first = make(held, 1);
    introduce(*first);
    first->on_direct_assignment(decision(1, arm, 1));
    first->on_direct_assignment(decision(2, arm, 2));
    ASSERT_EQ(handed.size(), 2u);
    first->finish(handed[0], true);  // task 1 done; task 2 still in hand
    port.on_outcomes = [](const std::vector<Outcome>&) { throw std::runtime_error("killed"); };
    EXPECT_THROW(first->after_inputs(), std::runtime_error);  // saved, then killed in the publish
  }
  port = RecordingPort{};
  node::AgentOptions simulated;
  simulated.state = held.state;
  auto second = make(simulated, 2);
  EXPECT_EQ(second->resumed_tasks(), 1u);
  second->tick(0.0);
  EXPECT_TRUE(port.outcomes.empty()) << "nothing before the coordinator can hear it";
  port.ready = true;
  second->tick(0.1);
  EXPECT_EQ(port.published_tasks(), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(second->logic().executed(), 2u);
}

TEST_F(AgentNodeTest, SaysItsUnconfirmedOutcomesAgainToACoordinatorThatRestarted) {
  auto n = make();
  introduce(*n);
  n->on_direct_assignment(decision(1, arm, 1));
  n->on_direct_assignment(decision(2, arm, 2));
  n->after_inputs();
  TaskResult confirmed{decision(2, arm, 2), true};
  confirmed.success = port.outcomes.back().back().success;
  n->on_result(confirmed);  // the ledger has task 2
  CoordinatorStatus status;
  status.coordinator_id = "coordinator";
  status.incarnation = 10;
  n->on_coordinator_status(status);
  n->after_inputs();
  EXPECT_EQ(port.outcomes.size(), 1u) << "the first status of a coordinator is no restart";
  status.incarnation = 11;
  n->on_coordinator_status(status);
  n->after_inputs();
  ASSERT_EQ(port.outcomes.size(), 2u);
  EXPECT_EQ(port.outcomes[1].size(), 1u);
  EXPECT_EQ(port.outcomes[1][0].task_id, 1u) << "only what the ledger has not confirmed";
}

TEST_F(AgentNodeTest, SendsEveryBeliefToALateReaderAndWhenTheCoordinatorAsks) {
  auto n = make();
  introduce(*n);
  n->on_beliefs_reader_joined();
  n->publish_state();
  ASSERT_EQ(port.beliefs.size(), 2u);
  EXPECT_TRUE(port.beliefs[1].full);
  n->on_result({decision(3, rover, 1), true});
  n->publish_state();
  ASSERT_EQ(port.beliefs.size(), 3u);
  EXPECT_FALSE(port.beliefs[2].full) << "what changed: rover";
  EXPECT_EQ(port.beliefs[2].beliefs.size(), 1u);
  CoordinatorStatus status;
  status.coordinator_id = "coordinator";
  status.beliefs_wanted = {rover, arm};
  n->on_coordinator_status(status);
  n->publish_state();
  ASSERT_EQ(port.beliefs.size(), 4u);
  EXPECT_TRUE(port.beliefs[3].full);
}

// A pipelined team (8 in flight, views may lag 8 outcomes): a belief delta goes at once after a
// quiet spell, then waits until a quarter of the staleness is learned (2) or 5 ms have passed,
// when the tick sends it with everything learned meanwhile.
TEST_F(AgentNodeTest, APipelinedTeamsDeltaWaitsForAQuarterOfTheStalenessOrFiveMs) {
  auto n = make_pipelined();
  introduce(*n);
  ASSERT_EQ(port.beliefs.size(), 1u);
  const auto learn = [&](std::uint64_t task, double now) {
    steady = now;
    n->on_result({decision(task, rover, task), true});
    n->after_inputs();
    n->publish_state();
  };
  learn(1, 1.000);
  EXPECT_EQ(port.beliefs.size(), 2u) << "the first after a quiet spell";
  learn(2, 1.001);
  EXPECT_EQ(port.beliefs.size(), 2u) << "held";
  EXPECT_NEAR(n->next_beliefs_in(1.001), 0.004, 1e-9);
  learn(3, 1.002);
  ASSERT_EQ(port.beliefs.size(), 3u) << "two learned: a quarter of the staleness";
  EXPECT_EQ(port.beliefs.back().version, 3u);
  learn(4, 1.003);
  steady = 1.006;
  n->tick(1.006);
  EXPECT_EQ(port.beliefs.size(), 3u) << "4 ms after the last";
  steady = 1.0071;
  n->tick(1.0071);
  ASSERT_EQ(port.beliefs.size(), 4u) << "5 ms after";
  EXPECT_EQ(port.beliefs.back().version, 4u);
  EXPECT_FALSE(port.beliefs.back().full);
}

// A pipelined team: its outcomes go at once after a quiet spell, then wait up to 2 ms (or a
// quarter of the staleness) to go in one sample.
TEST_F(AgentNodeTest, APipelinedTeamsOutcomesWaitUpToTwoMsToGoTogether) {
  auto n = make_pipelined();
  introduce(*n);
  const auto execute = [&](std::uint64_t task, double now) {
    steady = now;
    n->on_direct_assignment(decision(task, arm, task));
    n->after_inputs();
  };
  execute(1, 1.0000);
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>{1}) << "after a quiet spell";
  execute(2, 1.0005);
  EXPECT_EQ(port.outcomes.size(), 1u) << "held";
  EXPECT_NEAR(n->next_outcomes_in(1.0005), 0.0015, 1e-9);
  execute(3, 1.0010);
  EXPECT_EQ(port.outcomes.size(), 2u) << "two held: a quarter of the staleness";
  execute(4, 1.0015);
  steady = 1.0030;
  n->tick(1.0030);
  ASSERT_EQ(port.outcomes.size(), 3u) << "2 ms after the last sample, by the tick";
  EXPECT_EQ(port.published_tasks(), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(n->next_outcomes_in(1.1), std::numeric_limits<double>::infinity());
}

TEST_F(AgentNodeTest, APersonsAnswerForATaskReallocatedMeanwhileIsNotReported) {
  node::AgentOptions options;
  std::vector<Assignment> handed;
  options.execute = [&](const Assignment& a) { handed.push_back(a); };
  auto n = make(options);
  introduce(*n);
  n->on_direct_assignment(decision(4, arm, 1));
  ASSERT_EQ(handed.size(), 1u);
  n->on_assignment(decision(4, rover, 2));  // reallocated while the person was deciding
  n->finish(handed[0], true);
  n->after_inputs();
  EXPECT_TRUE(port.outcomes.empty());
  EXPECT_EQ(n->logic().executed(), 0u);
}

}  // namespace

// A big team's agent publishes its status as much less often as its status writer's lease is
// longer (dds::liveliness_scale).
TEST_F(AgentNodeTest, PublishesItsStatusWithinItsScaledLease) {
  node::AgentOptions o;
  o.liveliness_scale = 4.0;  // status every 4 × 0.45 s
  auto n = make(o);
  introduce(*n);
  const std::size_t first = port.statuses.size();
  for (double t = 0.1; t < 1.75; t += 0.1) n->tick(t);
  EXPECT_EQ(port.statuses.size() + static_cast<std::size_t>(port.assertions), first)
      << "published or asserted again within 4 × 0.45 s";
  n->tick(1.85);
  EXPECT_EQ(port.statuses.size() + static_cast<std::size_t>(port.assertions), first + 1);
}

// An unchanged status is not written again: its lease is renewed by a liveliness assertion,
// which costs no acknowledgements. A changed one is published.
TEST_F(AgentNodeTest, RenewsItsLeaseWithAnAssertionWhileItsStatusIsUnchanged) {
  auto n = make();
  introduce(*n);  // its first status
  const std::size_t statuses = port.statuses.size();
  ASSERT_GT(statuses, 0u);
  n->tick(0.5);
  n->tick(1.0);
  EXPECT_EQ(port.statuses.size(), statuses) << "nothing changed";
  EXPECT_EQ(port.assertions, 2);
  n->on_direct_assignment(decision(1, arm, 1));  // executed at once (simulated)
  n->tick(1.5);
  EXPECT_GT(port.statuses.size(), statuses) << "its load changed";
  EXPECT_EQ(port.statuses.back().executed, 1u);
}

// The short shift's agent `who` on the steady clock `clock`, a shift minute a real second.
struct OnShift {
  Scenario scenario = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                            "/tests/system/data/short-shift.yaml");
  double clock = 0.0;
  std::unique_ptr<node::AgentNode> node(const std::string& who, node::AgentPort& port) {
    node::AgentOptions o;
    o.time_scale = 60.0;
    o.clock = [this] { return clock; };
    return std::make_unique<node::AgentNode>(scenario, scenario.agent_index(who), 1, port, quiet(),
                                             o);
  }
  /// Task `id` (λ̄ = 0.5, 0.5) given to `to`, arrived at minute `arrival`.
  static Assignment decision(std::uint64_t id, AgentIndex to, std::uint64_t sequence,
                             double arrival) {
    Assignment a;
    a.task_id = id;
    a.assignee = to;
    a.requirements = test::make_task({0.5, 0.5});
    a.sequence_number = sequence;
    a.arrival = arrival;
    return a;
  }
};

// A scenario with time (the agent is a robot of the short shift): a task goes into the queue and
// its outcome comes when the scaled clock passes its finish; the next task waits its turn, and
// one that would start past max_wait is reported missed.
TEST_F(AgentNodeTest, WithTimeExecutesFromAQueueOnTheScaledClock) {
  OnShift shift;
  shift.clock = 100.0;
  const AgentIndex robot = shift.scenario.agent_index("robot");
  auto node = shift.node("robot", port);
  node::AgentNode& n = *node;
  introduce(n);
  auto task = [&](std::uint64_t id, double arrival, std::uint64_t sequence) {
    return OnShift::decision(id, robot, sequence, arrival);
  };
  const double d = 0.2 + 0.6 * 0.5;  // the robot's duration of that task: minutes, so seconds
  n.on_direct_assignment(task(1, 0.0, 1));  // arrives at the shift's minute 0 = clock 100 s
  n.after_inputs();
  EXPECT_TRUE(port.published_tasks().empty()) << "queued, not done at once";
  EXPECT_EQ(n.next_work_in(100.0), 0.0) << "it starts at once";
  n.tick(100.0);
  EXPECT_NEAR(n.next_work_in(100.0), d, 1e-9) << "then its finish, in real seconds";
  n.on_direct_assignment(task(2, 0.1, 2));
  n.on_direct_assignment(task(3, -2.0, 3));  // long queued: past max_wait when its turn comes
  n.after_inputs();
  n.tick(100.0 + d - 0.01);
  EXPECT_TRUE(port.published_tasks().empty()) << "not finished yet";
  n.tick(100.0 + d);
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>({1}));
  n.tick(100.0 + 2 * d + 0.01);
  ASSERT_EQ(port.published_tasks(), std::vector<std::uint64_t>({1, 2, 3}));
  const Outcome& missed = port.outcomes.back().back();
  EXPECT_TRUE(missed.missed);
  EXPECT_FALSE(missed.success);
  EXPECT_EQ(n.logic().executed(), 2u) << "the missed task was never executed";
  EXPECT_EQ(n.next_work_in(200.0), std::numeric_limits<double>::infinity()) << "nothing left";
}

// Virtual time (no time scale): the agent's work follows the coordinator's clock, not the steady
// one, and only once it holds every task the coordinator says it gave it; its status says how far
// its work got and how many outcomes it has published by then.
TEST_F(AgentNodeTest, InVirtualTimeWorksToTheCoordinatorsClockOnceItHoldsWhatItWasGiven) {
  OnShift shift;
  node::AgentOptions o;          // time_scale 0: virtual
  o.clock = [] { return 1e6; };  // the steady clock, which must not matter
  const AgentIndex robot = shift.scenario.agent_index("robot");
  node::AgentNode n(shift.scenario, robot, 1, port, quiet(), o);
  introduce(n);
  const double d = 0.2 + 0.6 * 0.5;  // the robot's duration of each task, minutes
  auto clock = [&](double minute, std::uint64_t given) {
    CoordinatorStatus c;
    c.coordinator_id = "coordinator";
    c.incarnation = 1;
    c.clock = minute;
    c.latest_task.assign(shift.scenario.agents.size(), 0);
    c.latest_task[robot] = given;
    n.on_coordinator_status(c);
    n.after_inputs();
    n.publish_state();
  };
  n.on_direct_assignment(OnShift::decision(1, robot, 1, 0.0));
  n.after_inputs();
  n.tick(2e6);
  EXPECT_EQ(n.next_work_in(2e6), std::numeric_limits<double>::infinity()) << "no steady timing";
  EXPECT_TRUE(port.published_tasks().empty()) << "the steady clock moves nothing";
  clock(d - 0.01, 2);  // task 1 is the latest given
  EXPECT_TRUE(port.published_tasks().empty()) << "not finished by that minute";
  ASSERT_FALSE(port.statuses.empty());
  EXPECT_EQ(port.statuses.back().clock_reached, d - 0.01);
  EXPECT_EQ(port.statuses.back().outcomes_published, 0u);
  // The clock at 2d with task 2 given, before it is here: the agent waits for it.
  clock(2 * d, 3);
  EXPECT_TRUE(port.published_tasks().empty()) << "task 2 is not here yet";
  EXPECT_EQ(port.statuses.back().clock_reached, d - 0.01);
  n.on_direct_assignment(OnShift::decision(2, robot, 2, 0.1));
  n.after_inputs();
  n.publish_state();
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>({1, 2}));
  EXPECT_NEAR(port.outcomes.back().back().finished, 2 * d, 1e-12);
  EXPECT_EQ(port.statuses.back().clock_reached, 2 * d);
  EXPECT_EQ(port.statuses.back().outcomes_published, 2u);
}

// A task given to another agent while it waited in this one's queue (this agent was cut off, say)
// takes none of its time: it leaves the queue, the next one starts when the running one ends.
TEST_F(AgentNodeTest, WithTimeATaskReallocatedWhileQueuedLeavesTheQueue) {
  OnShift shift;
  shift.clock = 100.0;
  const AgentIndex robot = shift.scenario.agent_index("robot");
  const AgentIndex human = shift.scenario.agent_index("human");
  auto node = shift.node("robot", port);
  node::AgentNode& n = *node;
  introduce(n);
  auto task = [&](std::uint64_t id, AgentIndex to, std::uint64_t sequence) {
    return OnShift::decision(id, to, sequence, 0.0);
  };
  const double d = 0.2 + 0.6 * 0.5;  // the robot's duration: minutes at 60×, so seconds
  n.on_direct_assignment(task(1, robot, 1));
  n.on_direct_assignment(task(2, robot, 2));
  n.on_direct_assignment(task(3, robot, 3));
  n.after_inputs();
  n.tick(100.0);                           // task 1 runs, 2 and 3 wait
  n.on_result({task(2, human, 4), true});  // task 2 went to the person, who did it
  n.tick(100.0 + d);
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>({1}));
  EXPECT_NEAR(n.next_work_in(100.0 + d), d, 1e-9) << "task 3 runs next, not task 2";
  n.tick(100.0 + 2 * d);
  EXPECT_EQ(port.published_tasks(), std::vector<std::uint64_t>({1, 3}));
  EXPECT_EQ(n.logic().executed(), 2u);
}

// A person over a shift estimates their own fatigue (their capacity filter) and says it in their
// status, with their workload; it follows their work: up after a task, as the filter says.
TEST_F(AgentNodeTest, APersonOverAShiftPublishesTheirWorkloadAndEstimatedFatigue) {
  OnShift shift;
  const AgentIndex human = shift.scenario.agent_index("human");
  auto node = shift.node("human", port);
  node::AgentNode& n = *node;
  introduce(n);
  ASSERT_FALSE(port.statuses.empty());
  EXPECT_TRUE(port.statuses.back().capacity);
  const double rested = port.statuses.back().fatigue;
  EXPECT_EQ(port.statuses.back().workload, 0.0) << "nothing done yet";
  for (std::uint64_t k = 0; k < 6; ++k) {
    Assignment a;
    a.task_id = k;
    a.assignee = human;
    a.requirements = test::make_task({0.6, 0.6});
    a.sequence_number = k + 1;
    a.arrival = 1.0 * static_cast<double>(k);  // a task a minute: none waits past max_wait
    n.on_direct_assignment(a);
  }
  n.after_inputs();
  for (double t = 0; t < 20.0; t += 0.05) n.tick(t);
  EXPECT_EQ(n.logic().executed(), 6u);
  ASSERT_EQ(port.published_tasks().size(), 6u);
  const AgentStatus& s = port.statuses.back();
  EXPECT_TRUE(s.capacity);
  EXPECT_GT(s.workload, 0.3) << "six tasks back to back";
  EXPECT_GT(s.fatigue, rested) << "working tires: the filter's estimate rose";
  EXPECT_GT(s.fatigue_sd, 0.0);
}
