// The hot-standby coordinator: a primary and a standby coordinator, four agents and a task
// source, all real processes. Once the primary has made some decisions it is killed with
// SIGKILL; the standby notices through DDS liveliness, takes over (EXCLUSIVE ownership lets the
// agents accept it once the primary's writers are dead), finishes the run and writes the summary.
// Every task must end in exactly one final state, none executed twice, and the take-over must
// come within 2 s of the kill.
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

using namespace trustalloc;

TEST(Failover, TheStandbyTakesOverWithinTwoSecondsAndNoTaskIsLostOrDoneTwice) {
  constexpr int kDomain = 128;
  const std::string scenario_file = std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml";
  const Scenario scenario = config::load_scenario(scenario_file);
  const auto dir = test::scratch_dir("failover");
  const std::string bin = TRUSTALLOC_BIN_DIR;
  const std::vector<std::string> common = {"--scenario", scenario_file, "--domain", std::to_string(kDomain)};
  auto args = [&](const std::string& program, std::vector<std::string> extra) {
    std::vector<std::string> a = {bin + "/" + program};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };

  std::atomic<int> decisions{0};
  dds::BusOptions o;
  o.domain = kDomain;
  o.participant_name = "test-watcher";
  dds::Bus watcher(scenario, o, nullptr);
  watcher.on_assignment([&](const Assignment&) { ++decisions; });

  std::vector<pid_t> others;
  for (const auto& a : scenario.agents) {
    others.push_back(test::spawn(args("trust-agent", {"--agent", a.id}), (dir / (a.id + ".log")).string()));
  }
  const std::string summary = (dir / "summary.json").string();
  const pid_t primary = test::spawn(args("coordinator", {"--summary", summary}), (dir / "primary.log").string());
  const pid_t standby =
      test::spawn(args("coordinator", {"--summary", summary, "--standby"}), (dir / "standby.log").string());
  // 100 tasks/s: the run lasts a few seconds, so the kill lands in the middle of it.
  others.push_back(test::spawn(args("task-source", {"--rate", "100"}), (dir / "task-source.log").string()));
  for (pid_t p : others) ASSERT_GT(p, 0);
  ASSERT_GT(primary, 0);
  ASSERT_GT(standby, 0);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (decisions < 60 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GE(decisions.load(), 60) << "the primary made too few decisions; see " << dir;
  ASSERT_EQ(kill(primary, SIGKILL), 0);
  const double killed_at = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  int status = 0;
  waitpid(primary, &status, 0);

  bool ended = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(standby, &status, WNOHANG) == standby) {
      ended = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!ended) {
    kill(standby, SIGTERM);
    waitpid(standby, &status, 0);
  }
  for (pid_t p : others) kill(p, SIGTERM);
  for (pid_t p : others) waitpid(p, &status, 0);
  test::remove_shared_memory_of(primary, kDomain);
  ASSERT_TRUE(ended) << "the standby did not finish the run; see " << dir;

  std::ifstream in(summary);
  ASSERT_TRUE(in) << "no summary; see " << dir;
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_completed"], scenario.tasks_per_run);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  ASSERT_TRUE(s.contains("failover")) << "the summary was not written by a standby that took over";
  const double took_over = s["started_at_monotonic_s"].get<double>() + s["failover"]["took_over_at_s"].get<double>();
  const double failover = took_over - killed_at;
  std::cout << "failover: took over " << failover << " s after the kill (primary lost after "
            << s["started_at_monotonic_s"].get<double>() + s["failover"]["primary_lost_at_s"].get<double>() - killed_at
            << " s)\n";
  EXPECT_GT(failover, 0.0);
  EXPECT_LT(failover, 2.0);
  // Every task has exactly one entry, with one assignee.
  std::set<std::uint64_t> tasks;
  for (const auto& a : s["assignments"]) EXPECT_TRUE(tasks.insert(a["task"].get<std::uint64_t>()).second);
  EXPECT_EQ(tasks.size(), static_cast<std::size_t>(scenario.tasks_per_run));
}
