// An open-ended team of the ask protocol runs past the instance limits of its readers. Requests,
// announcements and preferences are keyed by task; a reader frees an instance only once it is not
// alive, and past its max_instances alive ones it refuses every new sample. Here every limit is
// 200 instances (the project's QoS file with 100,000 replaced, through
// FASTDDS_DEFAULT_PROFILES_FILE) and the team takes 400 tasks: 1,600 preferences of four agents.
// It gets through only because every writer of them unregisters a task's instance once the task
// is final: the source its request, the coordinator its announcement, each agent its preference.
// Without that, past 50 tasks the coordinator's reader refuses the preferences and each task
// waits out the decision timeout (counted in `timeouts`). The source is not paced: its own writer
// refuses a task while it holds 200 without a result, and the source tries it again as results
// come. Domain 212.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

namespace {

using trustalloc::test::read_all;

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
const std::string kBin = TRUSTALLOC_BIN_DIR;
constexpr int kDomain = 212;
constexpr int kTasks = 400;

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

}  // namespace

TEST(InstanceLimits, AnOpenEndedAskTeamRunsPastItsReadersInstanceLimits) {
  const auto dir = trustalloc::test::scratch_dir("instance-limits");
  const std::string qos = read_all(kSource + "/config/qos/trustalloc.xml");
  const std::string limited =
      std::regex_replace(qos, std::regex("<max_instances>100000</max_instances>"),
                         "<max_instances>200</max_instances>");
  ASSERT_NE(limited, qos);
  write(dir / "qos.xml", limited);
  // The open-ended team of config/scenarios/open-ended.yaml, asking every agent every task, and
  // deciding without an answer after 1 s.
  std::string scenario = read_all(kSource + "/config/scenarios/open-ended.yaml");
  const std::string team = "team:\n";
  ASSERT_NE(scenario.find(team), std::string::npos);
  scenario.replace(scenario.find(team), team.size(),
                   "team:\n  protocol: ask\n  decision_timeout: 1.0\n");
  write(dir / "ask.yaml", scenario);
  setenv("FASTDDS_DEFAULT_PROFILES_FILE", (dir / "qos.xml").c_str(), 1);

  pid_t up = -1;
  trustalloc::test::ChildGuard guard(up);
  ASSERT_TRUE(trustalloc::test::team_up(kBin, (dir / "ask.yaml").string(), kDomain, dir, up));
  const auto source = trustalloc::test::run_capturing(
      "timeout 240 " + kBin + "/task-source --scenario " + (dir / "ask.yaml").string() +
      " --domain " + std::to_string(kDomain) + " --count " + std::to_string(kTasks) + " 2>&1");
  ASSERT_EQ(source.exit_code, 0) << source.output;
  EXPECT_NE(source.output.find(std::to_string(kTasks) + " with their results"), std::string::npos)
      << source.output;
  EXPECT_NE(source.output.find("trying again as results come"), std::string::npos)
      << "the source outran the team's 200 instances: " << source.output;

  kill(up, SIGTERM);
  int st = 0;
  ASSERT_EQ(waitpid(up, &st, 0), up);
  up = -1;
  ASSERT_TRUE(WIFEXITED(st)) << read_all(dir / "team-up.log");
  EXPECT_EQ(WEXITSTATUS(st), 0) << read_all(dir / "team-up.log");
  std::ifstream in(dir / "team" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["protocol"], "ask");
  EXPECT_EQ(s["tasks_completed"], kTasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  // Every task past the 50th would wait out the timeout (and the source's 240 s would not do);
  // on a loaded machine an answer is late now and then.
  EXPECT_LT(s["timeouts"].get<int>(), kTasks / 10) << "decided without every agent's answer";
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["rejected"]["total"], 0) << s["rejected"];
}
