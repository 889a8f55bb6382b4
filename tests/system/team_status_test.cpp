// `trustalloc team status` on a team that is running.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

TEST(TeamStatus, ShowsTheAgentsOfARunningTeam) {
  const std::string scenario =
      std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml";
  constexpr int kDomain = 126;
  auto team = std::async(std::launch::async, [&] {
    return trustalloc::test::run_team(scenario, kDomain, "status", "--rate 50");  // 6 s of work
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::string command = std::string(TRUSTALLOC_BIN_DIR) +
                              "/trustalloc team status --scenario " + scenario + " --domain " +
                              std::to_string(kDomain) + " --json --seconds 4";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  ASSERT_EQ(pclose(pipe), 0) << out;
  const auto status = nlohmann::json::parse(out);
  ASSERT_TRUE(status.contains("coordinator")) << out;  // heard from the coordinator
  EXPECT_GT(status["coordinator"]["tasks_published"].get<int>(), 0);
  EXPECT_FALSE(status["coordinator"]["finished"].get<bool>());
  for (const char* id : {"alice", "bob", "arm", "rover"}) {
    ASSERT_TRUE(status["agents"].contains(id)) << id;
    EXPECT_TRUE(status["agents"][id]["alive"].get<bool>()) << id;
    EXPECT_EQ(status["agents"][id]["learned_bounds"].size(), 2u) << id;
  }
  EXPECT_GT(status["agents"]["arm"]["outcomes_learned"].get<int>(), 0);
  EXPECT_EQ(team.get().exit_code, 0);
}
