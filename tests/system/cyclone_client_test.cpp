// A client written against Eclipse Cyclone DDS (examples/cyclone_client, built here from the
// project's IDL with Cyclone's idlc, as docs/interop.md tells a newcomer to) is the only task
// source of a team: it submits every task, follows the results and the coordinator's status,
// and the team completes what it submitted, nothing lost, nothing rejected.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
constexpr int kDomain = 222;
constexpr int kTasks = 20;  // config/scenarios/interop.yaml's tasks.count

}  // namespace

TEST(CycloneClient, SubmitsEveryTaskOfATeamAndFollowsItsResults) {
  // No -k: it asks the team.
  const auto r = trustalloc::test::run_client_example(
      kSource + "/examples/cyclone_client", "trustalloc-client",
      kSource + "/config/scenarios/interop.yaml", kDomain, "cyclone",
      "-s cyclone-client -n " + std::to_string(kTasks) + " -t 90");
  ASSERT_EQ(r.build.exit_code, 0) << r.build.output;
  const auto& client = r.client;
  const auto& run = r.team;
  ASSERT_EQ(client.exit_code, 0) << client.output << "\nteam:\n" << run.output;
  // It learned the team from trustalloc/team alone (SHARED, transient local).
  EXPECT_NE(client.output.find("team of coordinator (protocol 2): 2 dimensions, 4 agents, "
                               "cyclone-client is declared"),
            std::string::npos)
      << client.output;
  const std::string all = std::to_string(kTasks);
  EXPECT_NE(client.output.find("done: " + all + " of " + all + " results"), std::string::npos)
      << client.output;
  std::set<std::string> tasks;
  std::istringstream lines(client.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("result ", 0) != 0) continue;
    std::istringstream words(line);
    std::string word, id, assignee;
    words >> word >> id >> assignee;
    tasks.insert(id);
    const std::string who = assignee.substr(assignee.find('=') + 1);
    EXPECT_TRUE(who == "alice" || who == "bob" || who == "arm" || who == "rover") << line;
  }
  EXPECT_EQ(tasks.size(), static_cast<std::size_t>(kTasks)) << client.output;
  // The client heard the coordinator's status (EXCLUSIVE, transient local) too.
  EXPECT_NE(client.output.find("coordinator coordinator:"), std::string::npos) << client.output;

  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  EXPECT_EQ(s["tasks_completed"], kTasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  EXPECT_EQ(s["rejected"]["total"], 0) << s["rejected"];
}
