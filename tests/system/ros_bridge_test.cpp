// A ROS 2 node's view of a team: `team run` on config/scenarios/ros2.yaml starts the bridge
// (the scenario declares its source, `ros-bridge`), and a client written against Eclipse Cyclone
// DDS (examples/ros2_client, built here with Cyclone's idlc from idl/ros2/trustalloc_msgs.idl)
// uses only ROS 2 names and QoS: rt/trustalloc/... topics, trustalloc_msgs::msg::dds_::..._
// types, keyless, SHARED, reliable, keep last. It learns the team from the bridge's status,
// submits every task, hears each one's decision and result with its client id, and gets a
// rejection for each invalid request, which never reaches the coordinator.
//
// Private domain: 226.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
constexpr int kDomain = 226;
constexpr int kTasks = 20;  // config/scenarios/ros2.yaml's tasks.count

using trustalloc::test::read_all;

// The ids of the tasks on the client's lines that start with `kind` ("result", "assignment"),
// each line's `client=` checked.
std::set<std::string> tasks_on(const std::string& output, const std::string& kind) {
  std::set<std::string> tasks;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(kind + " ", 0) != 0) continue;
    std::istringstream words(line);
    std::string word, id, client, assignee;
    words >> word >> id >> client >> assignee;
    EXPECT_EQ(client, "client=ros2-test") << line;
    const std::string who = assignee.substr(assignee.find('=') + 1);
    EXPECT_TRUE(who == "alice" || who == "bob" || who == "arm" || who == "rover") << line;
    tasks.insert(id);
  }
  return tasks;
}

}  // namespace

TEST(Ros2Client, SubmitsTasksThroughTheBridgeAndFollowsTheirDecisionsAndResults) {
  // Two invalid requests besides the tasks: one dimension too many, a requirement of 1.5.
  const auto r = trustalloc::test::run_client_example(
      kSource + "/examples/ros2_client", "trustalloc-ros2-client",
      kSource + "/config/scenarios/ros2.yaml", kDomain, "ros2",
      "-c ros2-test -n " + std::to_string(kTasks) + " -b 2 -t 90");
  ASSERT_EQ(r.build.exit_code, 0) << r.build.output;
  const auto& client = r.client;
  const auto& run = r.team;
  ASSERT_EQ(client.exit_code, 0) << client.output << "\nteam:\n" << run.output;
  // The team, learned from rt/trustalloc/status alone (transient local).
  EXPECT_NE(client.output.find("team: 2 dimensions, 4 agents: alice bob arm rover"),
            std::string::npos)
      << client.output;
  const std::string all = std::to_string(kTasks);
  EXPECT_NE(client.output.find("done: " + all + " of " + all + " results, " + all +
                               " assignments, 2 of 2 rejections"),
            std::string::npos)
      << client.output;
  EXPECT_EQ(tasks_on(client.output, "result").size(), static_cast<std::size_t>(kTasks));
  EXPECT_EQ(tasks_on(client.output, "assignment").size(), static_cast<std::size_t>(kTasks));
  const auto first_bad = std::to_string(2000000 + kTasks);
  const auto second_bad = std::to_string(2000000 + kTasks + 1);
  EXPECT_NE(client.output.find("rejected " + first_bad + " client=ros2-test: wrong_dimension"),
            std::string::npos)
      << client.output;
  EXPECT_NE(client.output.find("rejected " + second_bad + " client=ros2-test: out_of_range"),
            std::string::npos)
      << client.output;

  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& s = run.summary;
  EXPECT_EQ(s["tasks_completed"], kTasks);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  // The bridge refused the invalid requests: the coordinator never saw them.
  EXPECT_EQ(s["rejected"]["total"], 0) << s["rejected"];
  // The bridge logged each refusal with its sender and client.
  const auto at = run.output.find("logs in ");
  ASSERT_NE(at, std::string::npos) << run.output;
  const std::string logs = run.output.substr(at + 8, run.output.find('\n', at) - at - 8);
  const std::string bridge_log = read_all(std::filesystem::path(logs) / "ros-bridge.log");
  EXPECT_NE(bridge_log.find("dropped a sample on rt/trustalloc/task_requests from "),
            std::string::npos)
      << bridge_log;
  EXPECT_NE(bridge_log.find("(client 'ros2-test', task " + first_bad + "): wrong_dimension"),
            std::string::npos)
      << bridge_log;
  EXPECT_NE(bridge_log.find("20 requests bridged, 2 refused"), std::string::npos) << bridge_log;
}
