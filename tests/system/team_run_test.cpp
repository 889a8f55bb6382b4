// The real processes: 1 coordinator, 2 human and 2 robot trust-agents, a task source, 300 tasks.
#include "in_memory_team.hpp"
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/shift_simulation.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

using namespace trustalloc;

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;

// Every task of the run appears once in the summary, with one final state.
void expect_every_task_final_once(const nlohmann::json& s, int tasks) {
  EXPECT_EQ(s["tasks_published"], tasks);
  EXPECT_EQ(s["tasks_completed"], tasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  std::set<std::uint64_t> seen;
  for (const auto& a : s["assignments"]) {
    EXPECT_TRUE(seen.insert(a["task"].get<std::uint64_t>()).second)
        << "task " << a["task"] << " twice";
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(tasks));
  int executed = 0;
  for (const auto& [id, agent] : s["agents"].items()) {
    EXPECT_EQ(agent["executed"], agent["tasks"]) << id << " executed what it was given, once";
    executed += agent["executed"].get<int>();
  }
  EXPECT_EQ(executed, tasks);
}

// `trustalloc team report --check` on a summary: its exit code and what it printed.
test::Captured report_check(const std::filesystem::path& summary) {
  return test::run_capturing(std::string(TRUSTALLOC_BIN_DIR) +
                             "/trustalloc team report --summary " + summary.string() +
                             " --check 2>&1");
}

std::vector<std::string> assignees(const nlohmann::json& s) {
  std::vector<std::string> out;
  for (const auto& a : s["assignments"]) out.push_back(a["agent"]);
  return out;
}

}  // namespace

TEST(TeamRun, DefaultTeamFinishesEveryTaskOnceAndLearnsTheRobots) {
  const std::string scenario = kSource + "/config/scenarios/default.yaml";
  const auto run = test::run_team(scenario, 121, "default");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  expect_every_task_final_once(s, 300);
  EXPECT_EQ(s["rejected"]["total"], 0);
  // `team report` prints what `team run` printed, and --check passes on it; not on a summary that
  // lost a task (the compose demo and the docker tests read a container's summary so).
  const auto dir =
      std::filesystem::temp_directory_path() / ("trustalloc-default-" + std::to_string(getpid()));
  const auto [code, table] = report_check(dir / "summary.json");
  EXPECT_EQ(code, 0) << table;
  EXPECT_NE(table.find("300 of 300 tasks completed"), std::string::npos) << table;
  EXPECT_NE(run.output.find(table.substr(0, table.find('\n'))), std::string::npos) << run.output;
  nlohmann::json lost = s;
  lost["tasks_lost"] = 1;
  std::ofstream(dir / "lost.json") << lost.dump();
  const auto [lost_code, lost_out] = report_check(dir / "lost.json");
  EXPECT_EQ(lost_code, 1) << lost_out;
  EXPECT_NE(lost_out.find("1 lost"), std::string::npos) << lost_out;
  EXPECT_GT(s["disagreements"].get<int>(), 0)
      << "natural and artificial trust should disagree sometimes";
  // The agents that did enough work are known: their learned interval holds (or nearly holds)
  // the true capability and is narrow.
  int checked = 0;
  for (const auto& [id, agent] : s["agents"].items()) {
    if (agent["tasks"].get<int>() < 50) continue;
    ++checked;
    for (std::size_t i = 0; i < agent["true_capabilities"].size(); ++i) {
      const double truth = agent["true_capabilities"][i];
      const double lower = agent["learned_bounds"][i][0], upper = agent["learned_bounds"][i][1];
      EXPECT_LT(upper - lower, 0.25) << id << " dimension " << i;
      EXPECT_GT(truth, lower - 0.05) << id << " dimension " << i;
      EXPECT_LT(truth, upper + 0.05) << id << " dimension " << i;
    }
  }
  EXPECT_GE(checked, 2);
  // The processes computed what the core computes.
  const Scenario core_scenario = config::load_scenario(scenario);
  test::InMemoryTeam core(core_scenario, core_scenario.seed);
  core.run();
  ASSERT_EQ(core.decisions.size(), 300u);
  const auto distributed = assignees(s);
  for (std::size_t t = 0; t < 300; ++t) {
    ASSERT_EQ(distributed[t], core_scenario.agents[core.decisions[t].assignee].id) << "task " << t;
  }
}

class SameAsSimulate : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(SameAsSimulate, AssignmentsMatchTheCentralSimulatorTaskForTask) {
  const std::string scenario = kSource + "/tests/system/data/" + GetParam().first;
  const auto run = test::run_team(scenario, GetParam().second, GetParam().first);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  expect_every_task_final_once(run.summary, 300);
  EXPECT_EQ(run.summary["disagreements"], 0);
  Scenario s = config::load_scenario(scenario);
  s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
  const SimulationResult central = simulate(s, 1, s.seed);
  const auto distributed = assignees(run.summary);
  const auto& expected = central.methods[0].first_run;
  ASSERT_EQ(distributed.size(), expected.size());
  for (std::size_t t = 0; t < expected.size(); ++t) {
    ASSERT_EQ(distributed[t], s.agents[expected[t].agent].id) << "task " << t;
    ASSERT_EQ(run.summary["assignments"][t]["success"].get<bool>(), expected[t].success)
        << "task " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(BothProtocolsAndExploring, SameAsSimulate,
                         ::testing::Values(std::pair{"team-artificial.yaml", 122},
                                           std::pair{"team-artificial-ask.yaml", 123},
                                           std::pair{"team-exploring.yaml", 218}),
                         [](const auto& p) {
                           return std::string(p.param.second == 122   ? "predict"
                                              : p.param.second == 123 ? "ask"
                                                                      : "exploring");
                         });

// Humans (natural trust) and robots (artificial trust) disagree; they negotiate over DDS as the
// in-memory core does, every negotiation ends in a decision, and the summary compares the team
// with the same seed where the coordinator decides alone.
// A scenario with time, in scaled real time: the task source publishes each task at its arrival
// (20 shift minutes at 240× take 5 s), every agent works through its queue, a task that waits
// past max_wait is missed; every task still ends once.
TEST(TeamRun, AShiftInScaledTimeQueuesTasksAndMissesWhatWaitsTooLong) {
  const std::string scenario = kSource + "/tests/system/data/short-shift.yaml";
  const Scenario loaded = config::load_scenario(scenario);
  const auto tasks = static_cast<int>(draw_shift_inputs(loaded, 0, loaded.seed).tasks.size());
  const auto run = test::run_team(scenario, 202, "short-shift", "--time-scale 240");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  EXPECT_EQ(s["tasks_expected"], tasks);
  EXPECT_EQ(s["tasks_published"], tasks);
  EXPECT_EQ(s["tasks_completed"], tasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["agents_lost"], 0);
  const int missed = s["missed"].get<int>();
  EXPECT_GT(missed, 0) << "more work than the pair can do: some tasks wait past max_wait";
  int executed = 0;
  for (const auto& [id, agent] : s["agents"].items()) executed += agent["executed"].get<int>();
  EXPECT_EQ(executed + missed, tasks) << "a task is executed or missed, never both";
  EXPECT_GE(s["duration_s"].get<double>(), 0.95 * 20 * 60 / 240) << "the shift took its time";
  // The person's own estimate of their capacity, as their last status said; a robot has none.
  const auto& human = s["agents"]["human"]["capacity"];
  ASSERT_TRUE(human.is_object()) << s["agents"].dump();
  EXPECT_GT(human["workload"].get<double>(), 0.3) << "busy most of an overloaded shift";
  EXPECT_GT(human["fatigue"].get<double>(), 0.0);
  EXPECT_LT(human["fatigue"].get<double>(), 1.0);
  EXPECT_GT(human["fatigue_sd"].get<double>(), 0.0);
  EXPECT_TRUE(s["agents"]["robot"]["capacity"].is_null());
  // The same shift in memory (virtual time) misses a like number (timing over DDS differs by
  // milliseconds, which can move a task from one queue to the other).
  Scenario reference = loaded;
  test::InMemoryTeam team(reference, loaded.seed);
  team.run();
  const auto in_memory = static_cast<int>(team.coordinator.counters().missed);
  EXPECT_NEAR(missed, in_memory, std::max(3, in_memory / 2)) << "in memory: " << in_memory;
}

// The same in virtual time (no --time-scale): the coordinator moves the shift's clock to each
// task's arrival once every agent's work has reached it, so the processes decide task for task as
// `simulate`'s capacity-reported method does (the queues, and the fatigue each person's
// trust-agent estimates), miss the same tasks, and take seconds for an 8-hour shift.
TEST(TeamRun, AShiftInVirtualTimeMakesTheSimulatorsAssignments) {
  const std::string scenario = kSource + "/tests/system/data/shift-artificial.yaml";
  const auto run = test::run_team(scenario, 203, "shift-artificial");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  Scenario loaded = config::load_scenario(scenario);
  loaded.methods = {MethodSpec::of("capacity-reported", MethodKind::CapacityReported)};
  const ShiftMetrics central = simulate_shift(loaded, 1, loaded.seed).methods[0].runs[0];
  const auto tasks = static_cast<int>(central.assignees.size());
  EXPECT_EQ(s["tasks_published"], tasks);
  EXPECT_EQ(s["tasks_completed"], tasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["timeouts"], 0);
  EXPECT_EQ(s["missed"].get<int>(), central.missed);
  EXPECT_GT(central.missed, 0) << "a load at which queues overflow now and then";
  const auto distributed = assignees(s);
  ASSERT_EQ(distributed.size(), central.assignees.size());
  for (std::size_t t = 0; t < central.assignees.size(); ++t)
    ASSERT_EQ(distributed[t], loaded.agents[central.assignees[t]].id) << "task " << t;
  // The person's estimate at the end of the shift, from their trust-agent's last status.
  EXPECT_TRUE(s["agents"]["human"]["capacity"].is_object()) << s["agents"].dump();
}

// The shipped shift, the person judging by natural trust: disagreements settled by the fallback
// rule, as the team's logic decides them in memory (TeamSimulation), task for task.
TEST(TeamRun, AShiftInVirtualTimeDisagreesAndDecidesAsTheTeamInMemory) {
  const std::string scenario = kSource + "/config/scenarios/shift.yaml";
  const auto run = test::run_team(scenario, 204, "shift");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  const Scenario loaded = config::load_scenario(scenario);
  test::InMemoryTeam team(loaded, loaded.seed);
  team.run();
  EXPECT_GT(s["disagreements"].get<int>(), 0);
  EXPECT_EQ(s["disagreements"], team.coordinator.counters().disagreements);
  EXPECT_EQ(s["missed"], team.coordinator.counters().missed);
  EXPECT_NEAR(s["team_total_reward"].get<double>(), team_total_reward(loaded, team.coordinator),
              1e-9);
  const auto distributed = assignees(s);
  ASSERT_EQ(distributed.size(), team.decisions.size());
  for (std::size_t t = 0; t < distributed.size(); ++t)
    ASSERT_EQ(distributed[t], loaded.agents[team.decisions[t].assignee].id) << "task " << t;
}

TEST(TeamRun, NegotiatingTeamResolvesEveryTaskAsTheCoreDoes) {
  const std::string scenario = kSource + "/config/scenarios/negotiation.yaml";
  const auto run = test::run_team(scenario, 127, "negotiation");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  expect_every_task_final_once(s, 300);
  EXPECT_GT(s["negotiations"].get<int>(), 0);
  EXPECT_EQ(s["negotiations"], s["disagreements"]);
  EXPECT_EQ(s["negotiated_agreements"].get<int>() + s["fallbacks"].get<int>(),
            s["negotiations"].get<int>());
  EXPECT_GE(s["rounds"].get<int>(), s["negotiations"].get<int>());
  ASSERT_TRUE(s["baseline"].is_object());

  const Scenario core_scenario = config::load_scenario(scenario);
  test::InMemoryTeam core(core_scenario, core_scenario.seed);
  core.run();
  EXPECT_EQ(s["negotiations"], core.coordinator.counters().negotiations);
  EXPECT_EQ(s["rounds"], core.coordinator.counters().negotiation_rounds);
  EXPECT_NEAR(s["team_total_reward"].get<double>(),
              team_total_reward(core_scenario, core.coordinator), 1e-9);
  const auto distributed = assignees(s);
  ASSERT_EQ(core.decisions.size(), distributed.size());
  for (std::size_t t = 0; t < distributed.size(); ++t) {
    ASSERT_EQ(distributed[t], core_scenario.agents[core.decisions[t].assignee].id) << "task " << t;
  }
  Scenario alone = core_scenario;
  alone.team.negotiation.enabled = false;
  test::InMemoryTeam baseline(alone, alone.seed);
  baseline.run();
  EXPECT_NEAR(s["baseline"]["team_total_reward"].get<double>(),
              team_total_reward(alone, baseline.coordinator), 1e-9);
}
