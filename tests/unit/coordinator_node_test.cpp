// node::CoordinatorNode: the coordinator's lifecycle rules on an in-memory port — assembly,
// the ledger saved before a decision goes out, resuming from it, the standby's take-over, the
// summary.
#include "builders.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/limits.hpp"
#include "trustalloc/node/coordinator_node.hpp"
#include "trustalloc/store/ledger_store.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>

using namespace trustalloc;

namespace {

// Records what the node sends; `readers`: the agents' readers of decisions matched.
struct RecordingPort : node::CoordinatorPort {
  int readers = 0;
  int liveliness = 0;
  std::vector<Assignment> decisions;
  std::vector<TaskResult> results;
  int result_samples = 0;  // publish calls of results
  std::vector<CoordinatorStatus> statuses;
  std::function<void(const std::vector<Assignment>&)> on_decisions;  // called before recording
  void publish(const TaskAnnouncement&) override {}
  void publish(const negotiation::Call&) override {}
  void publish(const negotiation::Transcript&) override {}
  void publish(const std::vector<Assignment>& d) override {
    if (on_decisions) on_decisions(d);
    decisions.insert(decisions.end(), d.begin(), d.end());
  }
  void publish(const std::vector<TaskResult>& r) override {
    results.insert(results.end(), r.begin(), r.end());
    ++result_samples;
  }
  void publish(const CoordinatorStatus& s) override { statuses.push_back(s); }
  void publish_team(const std::string& id) override { teams.push_back(id); }
  std::vector<std::string> teams;  // who published the team's description
  void assert_liveliness() override { ++liveliness; }
  int decision_readers() const override { return readers; }
  bool check_handshakes(double) override { return false; }
  bool handshakes_settled(double) const override { return true; }
};

spdlog::logger& quiet() {
  static spdlog::logger log("coordinator-node-test",
                            std::make_shared<spdlog::sinks::null_sink_mt>());
  return log;
}

struct CoordinatorNodeTest : ::testing::Test {
  Scenario scenario = [] {
    Scenario s = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                       "/config/scenarios/default.yaml");
    s.team.negotiation.enabled = false;
    s.tasks_per_run = 2;
    return s;
  }();
  RecordingPort port;
  std::filesystem::path dir;
  int stops = 0;

  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("coordinator-node-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  node::CoordinatorOptions options() {
    node::CoordinatorOptions o;
    o.stop = [this] { ++stops; };
    return o;
  }
  std::unique_ptr<node::CoordinatorNode> make(node::CoordinatorOptions o, double now = 0.0) {
    return std::make_unique<node::CoordinatorNode>(scenario, port, quiet(), std::move(o), now);
  }
  // Every agent's introduction (all its beliefs, as in the scenario) and every reader matched.
  void assemble(node::CoordinatorNode& n, double now) {
    for (AgentIndex a = 0; a < scenario.agents.size(); ++a)
      n.on_beliefs(full_update(n.coordination().beliefs()[a]), now);
    port.readers = static_cast<int>(scenario.agents.size());
    n.tick(now);
    ASSERT_TRUE(n.started());
  }
  static TaskRequest task(std::uint64_t id) { return {id, test::make_task({0.4, 0.3})}; }
  // An assembled coordinator that has decided tasks 1..`count` at once (`count` in flight).
  std::unique_ptr<node::CoordinatorNode> deciding(int count) {
    scenario.team.max_in_flight = count;
    scenario.tasks_per_run = count;
    auto n = make(options());
    assemble(*n, 0.0);
    for (int id = 1; id <= count; ++id) n->on_task(task(static_cast<std::uint64_t>(id)), 0.1);
    n->after_inputs(0.1);
    return n;
  }
  // The results published so far are the first decisions', in the same order.
  void expect_results_in_decision_order() const {
    ASSERT_LE(port.results.size(), port.decisions.size());
    for (std::size_t k = 0; k < port.results.size(); ++k)
      EXPECT_EQ(port.results[k].decision.task_id, port.decisions[k].task_id);
  }
};

TEST_F(CoordinatorNodeTest, DecidesNothingBeforeTheTeamHasAssembledThenWhatCameEarly) {
  auto n = make(options());
  n->on_task(task(1), 0.1);
  n->after_inputs(0.1);
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a)
    n->on_beliefs(full_update(n->coordination().beliefs()[a]), 0.2);
  n->tick(0.3);
  EXPECT_FALSE(n->started()) << "beliefs heard, but no agent's reader of decisions matched yet";
  EXPECT_TRUE(port.decisions.empty());
  EXPECT_TRUE(port.teams.empty()) << "the team's description once it decides";
  port.readers = 4;
  n->tick(0.4);
  EXPECT_TRUE(n->started());
  EXPECT_EQ(port.teams, std::vector<std::string>{"coordinator"});
  ASSERT_EQ(port.decisions.size(), 1u);
  EXPECT_EQ(port.decisions[0].task_id, 1u);
  EXPECT_GT(port.liveliness, 0) << "liveliness is asserted from the first tick";
}

TEST_F(CoordinatorNodeTest, DecidesWithoutTheWholeTeamOnceTheAssemblyTimesOut) {
  auto n = make(options(), 100.0);
  n->on_task(task(1), 100.1);
  n->tick(129.0);
  EXPECT_FALSE(n->started());
  n->tick(130.5);
  EXPECT_TRUE(n->started());
  EXPECT_EQ(port.decisions.size(), 1u);
}

TEST_F(CoordinatorNodeTest, SavesTheLedgerBeforeADecisionGoesOut) {
  auto o = options();
  o.state = (dir / "ledger.sqlite").string();
  auto n = make(o);
  assemble(*n, 0.0);
  bool checked = false;
  port.on_decisions = [&](const std::vector<Assignment>& d) {
    store::LedgerStore reader(o.state, scenario);
    const auto saved = reader.load();
    ASSERT_EQ(saved.size(), 1u);
    EXPECT_EQ(saved[0].task_id, d[0].task_id);
    EXPECT_EQ(saved[0].entry.state, TaskState::Assigned);
    EXPECT_EQ(saved[0].entry.assignee, d[0].assignee);
    checked = true;
  };
  n->on_task(task(1), 0.5);
  n->after_inputs(0.5);
  EXPECT_TRUE(checked);
}

TEST_F(CoordinatorNodeTest,
       ARestartResumesFromTheLedgerAndPublishesTheDecisionsInForceOnceTheTeamIsBack) {
  auto o = options();
  o.state = (dir / "ledger.sqlite").string();
  Assignment first;
  {
    auto n = make(o);
    assemble(*n, 0.0);
    n->on_task(task(1), 0.5);
    n->after_inputs(0.5);
    ASSERT_EQ(port.decisions.size(), 1u);
    first = port.decisions[0];
  }
  port = RecordingPort{};
  auto again = make(o, 10.0);
  EXPECT_EQ(again->coordination().role(), Coordination::Role::Standby)
      << "its own standby until the team is back";
  again->tick(10.1);
  EXPECT_TRUE(port.decisions.empty());
  assemble(*again, 10.2);
  EXPECT_EQ(again->coordination().role(), Coordination::Role::Active);
  ASSERT_EQ(port.decisions.size(), 1u) << "the decision in force, for an agent that missed it";
  EXPECT_EQ(port.decisions[0].task_id, first.task_id);
  EXPECT_EQ(port.decisions[0].assignee, first.assignee);
}

TEST_F(CoordinatorNodeTest, AStandbyFollowsThePrimaryAndTakesOverAMarginAfterItIsLost) {
  auto o = options();
  o.standby = true;
  o.summary = (dir / "summary.json").string();
  auto n = make(o);
  Assignment decided;
  decided.task_id = 1;
  decided.assignee = scenario.agent_index("arm");
  decided.requirements = task(1).requirements;
  decided.sequence_number = 1;
  n->on_task(task(1), 0.1);
  n->on_decision(decided, 0.2);
  n->tick(1.0);
  EXPECT_TRUE(port.decisions.empty()) << "a standby publishes nothing";
  EXPECT_TRUE(port.statuses.empty()) << "not even its status";
  EXPECT_TRUE(port.teams.empty()) << "nor the team's description";
  n->on_primary_lost("primary-writer", 5.0);
  n->tick(5.1);
  EXPECT_TRUE(port.decisions.empty()) << "within the margin the agents may still hold the primary";
  n->tick(5.31);
  EXPECT_EQ(n->coordination().role(), Coordination::Role::Active);
  ASSERT_EQ(port.decisions.size(), 1u);
  EXPECT_EQ(port.decisions[0].assignee, decided.assignee);
  EXPECT_EQ(port.teams.size(), 1u) << "the team's description, now from the new active one";
  // It finishes the run and says when it took over.
  n->on_outcome({1, decided.assignee, true}, 5.4);
  n->on_task(task(2), 5.5);
  double now = 5.5;
  while (port.decisions.size() < 2 && now < 20.0) n->tick(now += 0.1);  // past the wait for beliefs
  ASSERT_EQ(port.decisions.size(), 2u);
  n->on_outcome({2, port.decisions[1].assignee, false}, now);
  n->tick(now + 0.1);
  n->tick(now + 2.5);  // 2 s for the agents' last words
  ASSERT_TRUE(n->summary_written());
  std::ifstream in(o.summary);
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_completed"], 2);
  ASSERT_TRUE(s.contains("failover"));
  EXPECT_NEAR(s["failover"]["took_over_after_s"].get<double>(), 0.31, 1e-9);
  EXPECT_EQ(stops, 1);
}

// A burst's results go out together, in the ledger's order: one sample, not one per task (every
// agent reads them; secured, each sample costs every reader two decryptions).
TEST_F(CoordinatorNodeTest, PublishesTheResultsOfABurstTogether) {
  auto n = deciding(3);
  ASSERT_EQ(port.decisions.size(), 3u);
  for (const auto& d : port.decisions) n->on_outcome({d.task_id, d.assignee, true}, 0.2);
  n->after_inputs(0.2);
  EXPECT_EQ(port.result_samples, 1);
  ASSERT_EQ(port.results.size(), 3u);
  expect_results_in_decision_order();
}

// A pipelined team (8 in flight, views may lag 8 outcomes): the first result after a quiet spell
// goes at once; the next wait until a quarter of the staleness is held (2) or 5 ms have passed
// since the last sample, when the tick sends them.
TEST_F(CoordinatorNodeTest, APipelinedTeamsResultsWaitForAQuarterOfTheStalenessOrFiveMs) {
  scenario.team.staleness = 8;
  auto n = deciding(8);
  ASSERT_EQ(port.decisions.size(), 8u);
  const auto outcome = [&](std::size_t k, double now) {
    n->on_outcome({port.decisions[k].task_id, port.decisions[k].assignee, true}, now);
    n->after_inputs(now);
  };
  outcome(0, 1.000);
  EXPECT_EQ(port.result_samples, 1) << "the first after a quiet spell";
  outcome(1, 1.001);
  EXPECT_EQ(port.result_samples, 1) << "held";
  EXPECT_NEAR(n->next_results_in(1.001), 0.004, 1e-9);
  outcome(2, 1.002);
  EXPECT_EQ(port.result_samples, 2) << "two held: a quarter of the staleness";
  EXPECT_EQ(port.results.size(), 3u);
  outcome(3, 1.003);
  n->tick(1.006);
  EXPECT_EQ(port.result_samples, 2) << "4 ms after the last sample";
  n->tick(1.0071);
  EXPECT_EQ(port.result_samples, 3) << "5 ms after";
  ASSERT_EQ(port.results.size(), 4u);
  expect_results_in_decision_order();
  EXPECT_EQ(n->next_results_in(1.1), std::numeric_limits<double>::infinity());
}

// Lockstep: the next assignee waits for the results, so each goes at once.
TEST_F(CoordinatorNodeTest, ALockstepTeamsResultsGoAtOnce) {
  auto n = make(options());
  assemble(*n, 0.0);
  for (int k = 0; k < 2; ++k) {
    n->on_task(task(k + 1), 0.1 + k * 0.001);
    n->after_inputs(0.1 + k * 0.001);
    ASSERT_EQ(port.decisions.size(), static_cast<std::size_t>(k + 1));
    n->on_outcome({port.decisions[k].task_id, port.decisions[k].assignee, true},
                  0.1005 + k * 0.001);
    n->after_inputs(0.1005 + k * 0.001);
    EXPECT_EQ(port.result_samples, k + 1);
  }
}

TEST_F(CoordinatorNodeTest, PublishesItsStatusWhenProgressChangesAndOnlyThen) {
  auto n = make(options());
  assemble(*n, 0.0);
  const auto after_assembly = port.statuses.size();
  n->tick(0.1);
  EXPECT_EQ(port.statuses.size(), after_assembly) << "at most every 0.2 s";
  n->tick(0.5);
  n->tick(0.8);
  EXPECT_EQ(port.statuses.size(), after_assembly) << "nothing changed";
  n->on_task(task(1), 0.9);
  n->tick(1.0);
  ASSERT_EQ(port.statuses.size(), after_assembly + 1);
  EXPECT_EQ(port.statuses.back().tasks_published, 1u);
  const int asserted = port.liveliness;
  n->tick(2.5);
  n->tick(5.0);
  EXPECT_EQ(port.statuses.size(), after_assembly + 1)
      << "unchanged, the readers hold it already (TRANSIENT_LOCAL)";
  EXPECT_GT(port.liveliness, asserted) << "its lease is renewed by assertions instead";
}

// A request for beliefs is repeated until it is answered: the answer can be lost.
TEST_F(CoordinatorNodeTest, RepeatsAnUnansweredRequestForBeliefsEverySecond) {
  auto n = make(options());
  n->tick(0.3);
  ASSERT_FALSE(port.statuses.empty());
  const auto first = port.statuses.size();
  n->tick(0.9);
  EXPECT_EQ(port.statuses.size(), first) << "within the second";
  n->tick(1.4);
  ASSERT_EQ(port.statuses.size(), first + 1);
  EXPECT_EQ(port.statuses.back().beliefs_wanted.size(), scenario.agents.size());
}

// An agent's introduction written before the coordinator's reader matched its writer is lost:
// while it has heard nothing from an agent, the coordinator's status asks that agent for all
// its beliefs, as it does for an agent whose deltas have a gap.
TEST_F(CoordinatorNodeTest, AsksForTheBeliefsOfEveryAgentItHasNotHeard) {
  auto n = make(options());
  n->tick(0.3);
  ASSERT_FALSE(port.statuses.empty());
  EXPECT_EQ(port.statuses.back().beliefs_wanted.size(), scenario.agents.size());
  for (AgentIndex a = 1; a < scenario.agents.size(); ++a)
    n->on_beliefs(full_update(n->coordination().beliefs()[a]), 0.4);
  n->tick(0.6);
  EXPECT_EQ(port.statuses.back().beliefs_wanted, std::vector<AgentIndex>{0}) << "only agent 0";
  n->on_beliefs(full_update(n->coordination().beliefs()[0]), 0.7);
  n->tick(0.9);
  EXPECT_TRUE(port.statuses.back().beliefs_wanted.empty());
}

}  // namespace

// A big team's coordinator asserts its writers' liveliness as much less often as their lease is
// longer (dds::liveliness_scale): three times a lease, 1/3 s × the scale.
TEST_F(CoordinatorNodeTest, AssertsLivelinessThreeTimesAScaledLease) {
  auto o = options();
  o.liveliness_scale = 4.0;
  auto n = make(o);
  n->tick(0.0);
  const int first = port.liveliness;
  EXPECT_EQ(first, 1);
  for (double t = 0.1; t < 1.3; t += 0.1) n->tick(t);
  EXPECT_EQ(port.liveliness, first) << "asserted again within 4 / 3 s";
  n->tick(1.34);
  EXPECT_EQ(port.liveliness, first + 1);
}

// An open-ended team (no tasks.count) never summarises by itself; stopped, it publishes what it
// holds and writes what it did so far: its unfinished tasks in flight (in its ledger), none lost.
TEST_F(CoordinatorNodeTest, AnOpenEndedCoordinatorSummarisesWhenStoppedWithNothingLost) {
  scenario.tasks_per_run = 0;
  scenario.team.max_in_flight = 2;
  auto o = options();
  o.summary = (dir / "summary.json").string();
  o.state = (dir / "ledger.sqlite").string();
  auto n = make(o);
  assemble(*n, 0.0);
  for (std::uint64_t id = 1; id <= 3; ++id) n->on_task(task(id), 0.1);
  n->after_inputs(0.1);
  ASSERT_EQ(port.decisions.size(), 2u) << "two in flight at most";
  n->on_outcome({1, port.decisions[0].assignee, true}, 0.2);
  n->after_inputs(0.2);
  for (double now = 0.3; now < 30.0; now += 0.5) n->tick(now);
  EXPECT_FALSE(n->summary_written());
  EXPECT_FALSE(std::filesystem::exists(o.summary));
  EXPECT_EQ(stops, 0);
  std::set<std::uint64_t> decided;  // (decisions in force are published again every 2 s)
  for (const auto& d : port.decisions) decided.insert(d.task_id);
  ASSERT_EQ(decided, (std::set<std::uint64_t>{1, 2, 3})) << "task 3 once task 1 was final";
  n->stop(30.0);
  ASSERT_TRUE(n->summary_written());
  std::ifstream in(o.summary);
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_expected"], 0);
  EXPECT_EQ(s["tasks_published"], 3);
  EXPECT_EQ(s["tasks_completed"], 1);
  EXPECT_EQ(s["tasks_in_flight"], 2);
  EXPECT_EQ(s["tasks_lost"], 0);
  ASSERT_FALSE(port.statuses.empty());
  EXPECT_FALSE(port.statuses.back().finished) << "stopped, not finished: a standby takes over";
  EXPECT_EQ(port.statuses.back().tasks_pending, 2u);
  ASSERT_EQ(port.results.size(), 1u);
  n->stop(31.0);  // once
  EXPECT_EQ(port.results.size(), 1u);
}

// Thousands of tasks through the node: what it holds stays bounded, while its ledger on disk keeps
// every one of them.
TEST_F(CoordinatorNodeTest, AnOpenEndedCoordinatorsMemoryIsBoundedItsLedgerComplete) {
  scenario.tasks_per_run = 0;  // lockstep, beliefs replicated: each decision at once
  auto o = options();
  o.state = (dir / "ledger.sqlite").string();
  auto n = make(o);
  assemble(*n, 0.0);
  constexpr std::uint64_t kTasks = 6000;
  std::size_t most = 0;
  double now = 0.1;
  for (std::uint64_t id = 1; id <= kTasks; ++id) {
    n->on_task(task(id), now);
    n->after_inputs(now);
    ASSERT_EQ(port.decisions.size(), id);
    // Its outcome at once, as its assignee would.
    n->on_outcome({id, port.decisions.back().assignee, id % 3 != 0}, now += 0.001);
    n->after_inputs(now);
    most = std::max(most, n->coordination().held());
  }
  EXPECT_EQ(n->coordination().counters().tasks_completed, kTasks);
  EXPECT_LE(most, 3 * kOpenEndedKeptTasks + 200);
  EXPECT_EQ(store::LedgerStore(o.state, scenario).load().size(), kTasks);
}
