// A secured team run (`trustalloc team run` on a scenario with `security:` and `adversaries:`):
// an intruder without credentials and an impostor with alice's credentials, started by the run
// itself, forge tasks, assignments, coordinator status and outcomes in bob's name (for bob's real
// tasks, when they can hear them). Every legitimate task completes, nothing is lost, the team
// accepted nothing from either (`rogue_accepted` = 0, measured from every team process's
// provenance file), and the intruder heard nothing. The same adversaries against the same team
// without security get hundreds of samples accepted: the measure can fail. Domains 199 and 189.
#include "security_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace trustalloc {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr const char* kAdversaries = R"(
adversaries:
  - {kind: intruder, victim: bob, at: 0.5, for: 3.0}
  - {kind: impostor, as: alice, victim: bob, at: 0.5, for: 3.0}
)";

struct TeamRun {
  nlohmann::json summary;
  int exit_code = -1;
};

// The default team plus the two adversaries (and `security` when given), run to the end.
TeamRun run_team(const TempDir& dir, int domain, const std::string& security) {
  const fs::path scenario = dir.path() / "team.yaml";
  {
    std::ofstream out(scenario);
    // 100 tasks, not 300: a secured team with an impostor sometimes crawls (docs/security.md,
    // known limits; issue open) — this test is about what the rogues get accepted, and still
    // requires every task done, with time to do it.
    std::string team = slurp(source_path("config/scenarios/default.yaml"));
    const auto at = team.find("count: 300");
    if (at != std::string::npos) team.replace(at, 10, "count: 100");
    out << team << kAdversaries << security;
  }
  const fs::path summary = dir.path() / "summary.json";
  const pid_t team =
      start(binary("trustalloc"),
            {"team", "run", "--scenario", scenario.string(), "--summary", summary.string(),
             "--domain", std::to_string(domain), "--rate", "40", "--timeout", "300"},
            (dir.path() / "team.log").string());
  TeamRun r;
  r.exit_code = team > 0 ? wait_for(team) : -1;
  if (fs::exists(summary)) r.summary = nlohmann::json::parse(slurp(summary));
  return r;
}

const nlohmann::json& adversary(const nlohmann::json& summary, const std::string& name) {
  for (const auto& a : summary["adversaries"]) {
    if (a["name"] == name) return a;
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no adversary " << name << " in " << summary["adversaries"].dump();
  return none;
}

TEST(SecureTeam, ARogueAndAnImpostorGetNothingAcceptedInASecuredRun) {
  TempDir dir("trustalloc-secure-team");
  make_credentials(dir.path() / "team");
  ASSERT_FALSE(HasFatalFailure());
  const TeamRun result = run_team(dir, 199, "\nsecurity: {credentials: team}\n");
  ASSERT_EQ(result.exit_code, 0) << slurp(dir.path() / "team.log");
  const auto& s = result.summary;
  EXPECT_EQ(s["tasks_published"], s["tasks_expected"]);  // no forged task was taken
  EXPECT_EQ(s["tasks_completed"], s["tasks_expected"]);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["rogue_accepted"], 0) << s["adversaries"].dump(2);
  EXPECT_EQ(s["intruder_received"], 0);
  EXPECT_TRUE(s["provenance_missing"].empty()) << s["provenance_missing"].dump();
  EXPECT_GT(s["rejected"]["impostor"].get<int>(), 0) << s["rejected"].dump();

  // What the rogues report they did (their own JSON, kept in the summary).
  const auto& in = adversary(s, "intruder-1")["report"];
  EXPECT_EQ(in["received"]["task_requests"], 0);
  EXPECT_EQ(in["received"]["assignments"], 0);
  EXPECT_EQ(in["received"]["outcomes"], 0);
  EXPECT_EQ(in["task_requests"]["matched_readers"], 0);
  EXPECT_EQ(in["assignments"]["matched_readers"], 0);
  EXPECT_GT(in["task_requests"]["published"].get<int>(), 0);  // it tried
  const auto& im = adversary(s, "impostor-2")["report"];
  EXPECT_FALSE(im["task_requests"]["writer"]);
  EXPECT_FALSE(im["assignments"]["writer"]);
  EXPECT_FALSE(im["coordinator_status"]["writer"]);
  EXPECT_FALSE(im["outcomes_in_victims_partition"]["writer"]);
  EXPECT_GT(im["outcomes_as_victim"]["published"].get<int>(),
            0);  // written, and refused by the readers
}

TEST(SecureTeam, TheSameRoguesGetHundredsOfSamplesAcceptedByAPlainTeam) {
  TempDir dir("trustalloc-plain-team");
  const TeamRun result = run_team(dir, 189, "");
  ASSERT_FALSE(result.summary.is_null())
      << slurp(dir.path() / "team.log");  // it may lose tasks: not asserted
  const auto& s = result.summary;
  ASSERT_TRUE(s["rogue_accepted"].is_number()) << s["adversaries"].dump(2);
  EXPECT_GT(s["rogue_accepted"].get<int>(), 100) << s["adversaries"].dump(2);
  EXPECT_GT(s["intruder_received"].get<int>(), 0);
  for (const char* name : {"intruder-1", "impostor-2"}) {
    const auto& a = adversary(s, name);
    EXPECT_GT(a["accepted"]["task_requests"].get<int>(), 0)
        << name;  // the coordinator took forged tasks
    EXPECT_GT(a["accepted"]["outcomes"].get<int>(), 0) << name;  // and outcomes in bob's name
    EXPECT_GT(a["accepted_by"]["coordinator"].get<int>(), 0) << name;
  }
}

}  // namespace
}  // namespace trustalloc
