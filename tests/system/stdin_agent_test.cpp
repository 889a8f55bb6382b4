// A person's agent that reads outcomes from another program: trust-agent --outcomes-from-stdin.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

TEST(StdinAgent, OutcomesComeFromTheInputInTaskOrder) {
  const std::string bin = TRUSTALLOC_BIN_DIR;
  const std::string scenario =
      std::string(TRUSTALLOC_SOURCE_DIR) + "/tests/system/data/one-person.yaml";
  const auto dir = trustalloc::test::scratch_dir("stdin-agent");
  const auto summary = (dir / "summary.json").string();
  const std::string flags = " --scenario " + scenario + " --domain 125";
  // A comment and a bad line are skipped. The agent's stdin is the pipe, kept on fd 3: a
  // background job's stdin is /dev/null before its own redirections apply.
  const std::string command =
      "printf '# outcomes\\nsuccess\\nmaybe\\nf\\ns\\n1\\nfailure\\n' | sh -c 'exec 3<&0; " + bin +
      "/trust-agent" + flags + " --agent pat --outcomes-from-stdin <&3 >" + dir.string() +
      "/agent.log 2>&1 & A=$!; " + bin + "/task-source" + flags + " </dev/null >" + dir.string() +
      "/source.log 2>&1 & T=$!; timeout 60 " + bin + "/coordinator" + flags + " --summary " +
      summary + " </dev/null >" + dir.string() + "/coordinator.log 2>&1; kill -TERM $A $T; wait'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::ifstream in(summary);
  ASSERT_TRUE(in) << "no summary; see " << dir;
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["tasks_completed"], 5);
  EXPECT_EQ(s["tasks_lost"], 0);
  const bool expected[] = {true, false, true, true, false};
  ASSERT_EQ(s["assignments"].size(), 5u);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(s["assignments"][t]["agent"], "pat");
    EXPECT_EQ(s["assignments"][t]["success"].get<bool>(), expected[t]) << "task " << t;
  }
  EXPECT_EQ(s["agents"]["pat"]["successes"], 3);
}
