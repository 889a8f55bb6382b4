// A secured team run (`trustalloc team run` on a scenario with `security:`) while an intruder
// without credentials and an impostor with alice's credentials forge tasks, assignments,
// coordinator status and outcomes in bob's name: every legitimate task completes, nothing is
// lost, no forged task is accepted, the impostor's outcomes are counted as `impostor`, and the
// intruder hears nothing. Domain 199.
#include "security_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace trustalloc {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr int kDomain = 199;

TEST(SecureTeam, ARogueAndAnImpostorChangeNothingInASecuredRun) {
  TempDir dir("trustalloc-secure-team");
  const fs::path credentials = dir.path() / "team";
  make_credentials(credentials);
  ASSERT_FALSE(HasFatalFailure());
  const fs::path scenario = dir.path() / "secure-default.yaml";
  {
    std::ofstream out(scenario);
    out << slurp(source_path("config/scenarios/default.yaml")) << "\nsecurity: {credentials: team}\n";
  }
  const fs::path summary = dir.path() / "summary.json";
  const pid_t team = start(binary("trustalloc"),
                           {"team", "run", "--scenario", scenario.string(), "--summary", summary.string(),
                            "--domain", std::to_string(kDomain), "--rate", "60", "--timeout", "60"},
                           (dir.path() / "team.log").string());
  ASSERT_GT(team, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  auto rogue = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"rogue", "--scenario", scenario.string(), "--domain", std::to_string(kDomain),
                                     "--seconds", "3", "--json", "--victim", "bob"};
    args.insert(args.end(), extra.begin(), extra.end());
    return start(binary("trustalloc"), args, (dir.path() / (name + ".log")).string());
  };
  const pid_t intruder = rogue("intruder", {"--no-credentials"});
  const pid_t impostor = rogue("impostor", {"--as", "alice"});
  EXPECT_EQ(wait_for(intruder), 0) << slurp(dir.path() / "intruder.log");
  EXPECT_EQ(wait_for(impostor), 0) << slurp(dir.path() / "impostor.log");
  ASSERT_EQ(wait_for(team), 0) << slurp(dir.path() / "team.log");

  const auto s = nlohmann::json::parse(slurp(summary));
  EXPECT_EQ(s["tasks_published"], s["tasks_expected"]);  // no forged task was taken
  EXPECT_EQ(s["tasks_completed"], s["tasks_expected"]);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_GT(s["rejected"]["impostor"].get<int>(), 0) << s["rejected"].dump();

  // What the rogues report: the last line of their logs is their JSON.
  auto report = [&](const std::string& name) {
    const std::string text = slurp(dir.path() / (name + ".log"));
    const auto start_of_json = text.rfind("\n{");
    return nlohmann::json::parse(start_of_json == std::string::npos ? text : text.substr(start_of_json + 1));
  };
  const auto in = report("intruder");
  EXPECT_EQ(in["received"]["task_requests"], 0);
  EXPECT_EQ(in["received"]["assignments"], 0);
  EXPECT_EQ(in["received"]["outcomes"], 0);
  EXPECT_EQ(in["task_requests"]["matched_readers"], 0);
  EXPECT_EQ(in["assignments"]["matched_readers"], 0);
  const auto im = report("impostor");
  EXPECT_FALSE(im["task_requests"]["writer"]);
  EXPECT_FALSE(im["assignments"]["writer"]);
  EXPECT_FALSE(im["coordinator_status"]["writer"]);
  EXPECT_FALSE(im["outcomes_in_victims_partition"]["writer"]);
  EXPECT_GT(im["outcomes_as_victim"]["published"].get<int>(), 0);  // written, and refused by the readers
}

}  // namespace
}  // namespace trustalloc
