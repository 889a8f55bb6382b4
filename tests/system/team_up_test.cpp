// An open-ended team (`trustalloc team up`, a scenario without tasks.count): it takes tasks sent
// after it started, from two task-source processes one after the other, more than any count,
// keeps running when they are done, shows itself to `team status` by the domain id alone, and
// on SIGTERM stops with a summary: every task completed, none lost, none duplicated.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
const std::string kBin = TRUSTALLOC_BIN_DIR;
constexpr int kDomain = 149;

using trustalloc::test::read_all;

bool running(pid_t pid) {
  return waitpid(pid, nullptr, WNOHANG) == 0;
}

}  // namespace

TEST(TeamUp, TakesTasksFromSourcesThatComeLaterAndStopsOnSigtermWithNothingLost) {
  const auto dir = trustalloc::test::scratch_dir("team-up");
  const std::string scenario = kSource + "/config/scenarios/open-ended.yaml";
  pid_t team = -1;
  trustalloc::test::ChildGuard guard(team);
  ASSERT_TRUE(trustalloc::test::team_up(kBin, scenario, kDomain, dir, team));
  // Its team, from the domain id alone.
  const auto status = trustalloc::test::run_capturing(
      kBin + "/trustalloc team status --json --seconds 10 --domain " + std::to_string(kDomain) +
      " 2>&1");
  ASSERT_EQ(status.exit_code, 0) << status.output;
  const auto heard = nlohmann::json::parse(status.output);
  ASSERT_TRUE(heard.contains("coordinator")) << status.output;
  for (const char* agent : {"alice", "bob", "arm", "rover"})
    EXPECT_TRUE(heard["agents"][agent]["alive"].get<bool>()) << agent << ": " << status.output;

  // Two sources, one after the other: each waits for its tasks' results, then exits.
  const std::string source = "timeout 120 " + kBin + "/task-source --scenario " + scenario +
                             " --domain " + std::to_string(kDomain);
  const auto first = trustalloc::test::run_capturing(source + " --count 40 --first-id 0 2>&1");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("40 tasks published"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("40 with their results"), std::string::npos) << first.output;
  const auto second =
      trustalloc::test::run_capturing(source + " --count 30 --first-id 5000 --rate 50 2>&1");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("30 with their results"), std::string::npos) << second.output;
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(running(team)) << "an open-ended team keeps running: "
                             << read_all(dir / "team-up.log");

  kill(team, SIGTERM);
  int st = 0;
  ASSERT_EQ(waitpid(team, &st, 0), team);
  team = -1;
  const std::string out = read_all(dir / "team-up.log");
  ASSERT_TRUE(WIFEXITED(st)) << out;
  EXPECT_EQ(WEXITSTATUS(st), 0) << out;
  EXPECT_NE(out.find("(open-ended) — 70 tasks completed, 0 in flight"), std::string::npos) << out;
  std::ifstream in(dir / "team" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_expected"], 0);
  EXPECT_EQ(s["tasks_published"], 70);
  EXPECT_EQ(s["tasks_completed"], 70);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_in_flight"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["rejected"]["total"], 0) << s["rejected"];
  EXPECT_NE(read_all(dir / "team" / "coordinator.log").find("stopped: 70 tasks completed"),
            std::string::npos);
}
