// A person who holds a task and dies (SIGKILL): the coordinator notices through DDS liveliness,
// reallocates the task after the grace period, and the run ends with every task final once.
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <thread>

using namespace trustalloc;

TEST(Reallocation, ATaskHeldByAnAgentThatDiesIsGivenToAnotherAndNothingIsLost) {
  constexpr int kDomain = 130;
  const std::string scenario_file =
      std::string(TRUSTALLOC_SOURCE_DIR) + "/tests/system/data/team-realloc.yaml";
  const Scenario scenario = config::load_scenario(scenario_file);
  const AgentIndex alice = scenario.agent_index("alice");
  const auto dir = test::scratch_dir("reallocation");
  const std::string bin = TRUSTALLOC_BIN_DIR;
  const std::vector<std::string> common = {"--scenario", scenario_file, "--domain",
                                           std::to_string(kDomain)};
  auto args = [&](const std::string& program, std::vector<std::string> extra) {
    std::vector<std::string> a = {bin + "/" + program};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };

  // Watch the decisions: the moment alice holds a task, she dies.
  std::atomic<long long> held{-1};
  dds::BusOptions o;
  o.domain = kDomain;
  o.participant_name = "test-watcher";
  dds::Bus watcher(scenario, o, nullptr);
  watcher.on_assignment([&](const Assignment& a) {
    if (a.assignee == alice && held < 0) held = static_cast<long long>(a.task_id);
  });

  std::vector<pid_t> agents;
  pid_t alice_pid = -1;
  for (const auto& a : scenario.agents) {
    // Alice is a person whose answers never come (her stdin is empty): she holds what she gets.
    std::vector<std::string> extra = {"--agent", a.id};
    if (a.id == "alice") extra.push_back("--outcomes-from-stdin");
    const pid_t pid = test::spawn(args("trust-agent", extra), (dir / (a.id + ".log")).string());
    ASSERT_GT(pid, 0);
    (a.id == "alice" ? alice_pid : agents.emplace_back(pid)) = pid;
  }
  const std::string summary = (dir / "summary.json").string();
  const pid_t coordinator =
      test::spawn(args("coordinator", {"--summary", summary}), (dir / "coordinator.log").string());
  const pid_t source = test::spawn(args("task-source", {}), (dir / "task-source.log").string());
  ASSERT_GT(coordinator, 0);
  ASSERT_GT(source, 0);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (held < 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_GE(held, 0) << "alice was never given a task; see " << dir;
  ASSERT_EQ(kill(alice_pid, SIGKILL), 0);
  int status = 0;
  waitpid(alice_pid, &status, 0);

  // The coordinator ends the run (summary written) by itself once every task is final.
  bool ended = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(coordinator, &status, WNOHANG) == coordinator) {
      ended = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!ended) {
    kill(coordinator, SIGTERM);
    waitpid(coordinator, &status, 0);
  }
  for (pid_t p : agents) kill(p, SIGTERM);
  kill(source, SIGTERM);
  for (pid_t p : agents) waitpid(p, &status, 0);
  waitpid(source, &status, 0);
  ASSERT_TRUE(ended) << "the run did not finish; see " << dir;

  std::ifstream in(summary);
  ASSERT_TRUE(in) << "no summary; see " << dir;
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_completed"], 40);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_GE(s["reallocations"].get<int>(), 1);
  ASSERT_EQ(s["faults"].size(), 1u);
  const auto& f = s["faults"][0];
  EXPECT_EQ(f["agent"], "alice");
  ASSERT_FALSE(f["reallocated"].empty());
  EXPECT_EQ(f["reallocated"][0], held.load());
  // Reallocated after the grace period, once the loss was seen (detection: the 2 s lease).
  EXPECT_GE(f["reallocation_after_s"].get<double>(), 0.5 - 1e-9);
  EXPECT_LT(f["reallocation_after_s"].get<double>(), 0.5 + 0.5);
  for (const auto& a : s["assignments"]) {
    if (a["task"] == held.load()) {
      EXPECT_NE(a["agent"], "alice") << "the held task stayed with alice";
    }
  }
  test::remove_shared_memory_of(alice_pid, kDomain);
}
