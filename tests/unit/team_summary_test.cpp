// report::TeamSummary, the schema of the team summary: its one writer (to_json) and its one
// reader (team_summary_from_json, read_team_summary) agree key for key, and the reader refuses a
// summary that lacks a key or holds the wrong type, naming the key (and the file).
#include "in_memory_team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace trustalloc;
using Json = nlohmann::ordered_json;

namespace {

// The negotiating team, 40 tasks, in memory: a summary with every part filled in.
struct TeamSummaryTest : ::testing::Test {
  Scenario scenario = [] {
    Scenario s = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                       "/config/scenarios/negotiation.yaml");
    s.tasks_per_run = 40;
    return s;
  }();
  std::filesystem::path file = std::filesystem::temp_directory_path() /
                               ("team-summary-test-" + std::to_string(getpid()) + ".json");

  void TearDown() override { std::filesystem::remove(file); }

  // What the coordinator would write for the run (it ran with agent statuses from the ledger, the
  // last agent lost), and what only a coordinator that lost agents, a standby that took over, and
  // `team run` would add.
  report::TeamSummary summary() const {
    test::InMemoryTeam team(scenario, scenario.seed);
    team.run();
    std::vector<report::AgentReport> agents(scenario.agents.size());
    for (std::uint64_t id : team.coordinator.order()) {
      const LedgerEntry* e = team.coordinator.entry(id);
      auto& status = agents[e->assignee].status;
      if (!status) status = AgentStatus{e->assignee};
      ++status->executed;
      if (e->state == TaskState::Succeeded) ++status->successes;
    }
    agents.back().lost = true;
    report::TeamSummary s = report::make_team_summary(scenario, team.coordinator, agents, 12.5,
                                                      report::Baseline{"alone", 3.25, 7}, 100.0);
    s.faults.push_back({scenario.agents[0].id, 1.5, std::nullopt, {3, 4}, 0.25});
    s.faults.push_back({scenario.agents[1].id, 2.0, 4.0, {}, std::nullopt});
    s.failover = report::FailoverSummary{5.0, 5.3, 0.3};
    s.extra["network"] = {{"hosts", 3}, {"discovery_server", nullptr}};
    return s;
  }

  // The message of the error `read` throws, or "" when it throws none.
  template <class Read>
  static std::string refusal(Read&& read) {
    try {
      read();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(TeamSummaryTest, WriterThenReaderThenWriterGivesTheSameJson) {
  const report::TeamSummary s = summary();
  ASSERT_EQ(s.tasks_completed, 40u);
  ASSERT_GT(s.negotiations, 0u) << "the scenario should negotiate (a non-trivial summary)";
  ASSERT_TRUE(s.baseline);
  const Json first = report::to_json(s);
  const report::TeamSummary back = report::team_summary_from_json(first);
  EXPECT_EQ(report::to_json(back).dump(2), first.dump(2));
  // The fields hold what the JSON holds, the agents in the scenario's order.
  EXPECT_EQ(back.tasks_lost, s.tasks_lost);
  EXPECT_EQ(back.rejected.total, s.rejected.total);
  ASSERT_EQ(back.agents.size(), scenario.agents.size());
  for (std::size_t a = 0; a < scenario.agents.size(); ++a) {
    EXPECT_EQ(back.agents[a].first, scenario.agents[a].id);
    EXPECT_EQ(back.agents[a].second.beliefs.size(), scenario.agents.size());
  }
  EXPECT_TRUE(back.agents.back().second.lost);
  EXPECT_EQ(back.assignments.size(), 40u);
  ASSERT_EQ(back.faults.size(), 2u);
  EXPECT_FALSE(back.faults[0].back_at_s);
  EXPECT_EQ(back.faults[1].back_at_s, 4.0);
  ASSERT_TRUE(back.failover);
  EXPECT_EQ(back.failover->took_over_after_s, 0.3);
  EXPECT_EQ(back.extra, s.extra);
  EXPECT_EQ(first["baseline"]["reward_difference"].get<double>(), s.team_total_reward - 3.25);
}

TEST_F(TeamSummaryTest, TheCoordinatorsSummaryHasTheContractsKeysInOrder) {
  report::TeamSummary s = summary();
  s.failover.reset();
  s.extra = Json::object();
  const Json j = report::to_json(s);
  std::string keys;
  for (const auto& [key, v] : j.items()) keys += key + " ";
  EXPECT_EQ(
      keys,
      "scenario seed protocol max_in_flight duration_s started_at_monotonic_s "
      "tasks_expected tasks_published tasks_completed tasks_lost tasks_in_flight tasks_duplicated "
      "successes agreements disagreements negotiations rounds negotiated_agreements "
      "fallbacks team_total_reward agents_lost reallocations refusals missed faults negotiation "
      "baseline "
      "timeouts preferences_asked preferences_predicted belief_updates rejected agents "
      "assignments ");
  EXPECT_EQ(j["rejected"].size(), static_cast<std::size_t>(kRejectionKinds) + 1);
  EXPECT_TRUE(j["faults"][0]["back_at_s"].is_null()) << "never back: null, not absent";
  s.baseline.reset();
  EXPECT_TRUE(report::to_json(s)["baseline"].is_null());
}

TEST_F(TeamSummaryTest, ReadsTheFileItsWriterWrote) {
  const Json j = report::to_json(summary());
  std::ofstream(file) << j.dump(2) << "\n";
  EXPECT_EQ(report::to_json(report::read_team_summary(file.string())), j);
  const std::string missing = refusal([] { report::read_team_summary("/nonexistent/s.json"); });
  EXPECT_NE(missing.find("/nonexistent/s.json"), std::string::npos) << missing;
  std::ofstream(file) << "{\"scenario\": ";
  const std::string truncated = refusal([&] { report::read_team_summary(file.string()); });
  EXPECT_NE(truncated.find(file.string()), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("not JSON"), std::string::npos) << truncated;
}

TEST_F(TeamSummaryTest, RefusesASummaryWithoutTasksLostNamingTheKeyAndTheFile) {
  Json j = report::to_json(summary());
  j.erase("tasks_lost");
  const std::string in_memory = refusal([&] { report::team_summary_from_json(j); });
  EXPECT_NE(in_memory.find("missing key \"tasks_lost\""), std::string::npos) << in_memory;
  std::ofstream(file) << j.dump(2) << "\n";
  const std::string from_file = refusal([&] { report::read_team_summary(file.string()); });
  EXPECT_NE(from_file.find(file.string()), std::string::npos) << from_file;
  EXPECT_NE(from_file.find("\"tasks_lost\""), std::string::npos) << from_file;
}

TEST_F(TeamSummaryTest, RefusesAnIllTypedKeyNamingItsPath) {
  const Json good = report::to_json(summary());
  const std::string agent = scenario.agents[1].id;
  Json j = good;
  j["agents"][agent]["tasks"] = "many";
  std::string why = refusal([&] { report::team_summary_from_json(j); });
  EXPECT_NE(why.find("\"agents." + agent + ".tasks\""), std::string::npos) << why;
  EXPECT_NE(why.find("unsigned integer"), std::string::npos) << why;
  j = good;
  j["tasks_duplicated"] = -1;
  why = refusal([&] { report::team_summary_from_json(j); });
  EXPECT_NE(why.find("\"tasks_duplicated\""), std::string::npos) << why;
  j = good;
  j["assignments"][3].erase("agreed");
  why = refusal([&] { report::team_summary_from_json(j); });
  EXPECT_NE(why.find("missing key \"assignments[3].agreed\""), std::string::npos) << why;
  j = good;
  j["faults"][0]["lost_at_s"] = nullptr;
  why = refusal([&] { report::team_summary_from_json(j); });
  EXPECT_NE(why.find("\"faults[0].lost_at_s\""), std::string::npos) << why;
}
