// A client written against Eclipse Cyclone DDS (examples/cyclone_client, built here from the
// project's IDL with Cyclone's idlc, as docs/interop.md tells a newcomer to) is the only task
// source of a team: it submits every task, follows the results and the coordinator's status,
// and the team completes what it submitted, nothing lost, nothing rejected. Its sockets are bound
// in its domain's own port range, never to ports the kernel picks. Domains 222 and 229.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace {

const std::string kSource = TRUSTALLOC_SOURCE_DIR;
constexpr int kDomain = 222;
constexpr int kTasks = 20;  // config/scenarios/interop.yaml's tasks.count

// The local ports of the IPv4 UDP sockets process `pid` has bound to every address (0.0.0.0):
// its sockets' inodes (/proc/PID/fd) looked up in /proc/net/udp.
std::set<int> wildcard_udp_ports(pid_t pid) {
  std::set<std::string> inodes;
  for (const auto& fd :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::set<int> ports;
  std::ifstream udp("/proc/net/udp");
  std::string line;
  std::getline(udp, line);  // the header
  while (std::getline(udp, line)) {
    std::istringstream f(line);
    std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
    f >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >>
        inode;
    if (!inodes.count(inode) || local.rfind("00000000:", 0) != 0) continue;
    ports.insert(std::stoi(local.substr(9), nullptr, 16));
  }
  return ports;
}

}  // namespace

// Cyclone's default binds a participant's unicast socket to a port the kernel picks; its peers
// go on sending there for seconds after it is gone (a rejoining client), and a participant of
// another domain that binds that port hears this team (Fast DDS 2.9 keeps domains apart by
// their ports alone). The client takes a participant index: every port it listens on is its
// domain's (7400 + 250 × domain + 0 … 249).
TEST(CycloneClient, ListensOnlyOnItsDomainsOwnPorts) {
  constexpr int kPortsDomain = 229;
  const auto build = trustalloc::test::scratch_dir("cyclone-ports") / "build";
  const auto built = trustalloc::test::run_capturing(
      "cmake -S " + kSource + "/examples/cyclone_client -B " + build.string() +
      " > /dev/null 2>&1 && cmake --build " + build.string() + " -j2 2>&1");
  ASSERT_EQ(built.exit_code, 0) << built.output;
  const std::string log = (build.parent_path() / "client.log").string();
  // No team on the domain: the client waits for its description for 5 s, then exits.
  pid_t client = trustalloc::test::spawn(
      {(build / "trustalloc-client").string(), "-d", std::to_string(kPortsDomain), "-t", "5"}, log);
  ASSERT_GT(client, 0);
  trustalloc::test::ChildGuard guard(client);
  std::set<int> ports;
  for (int k = 0; k < 40 && ports.size() < 4; ++k) {  // 2 multicast, 2 unicast
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ports = wildcard_udp_ports(client);
  }
  ASSERT_GE(ports.size(), 3u) << trustalloc::test::read_all(log);
  const int base = 7400 + 250 * kPortsDomain;
  for (int port : ports) {
    EXPECT_GE(port, base) << port;
    EXPECT_LT(port, base + 250) << port;
  }
}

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
