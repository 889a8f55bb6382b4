// Faults injected by `trustalloc team run` (the scenario's `faults:`): kill -9 an agent and
// restart it from SQLite, kill the primary coordinator (a standby takes over), cut a host's link
// when the team is spread over network namespaces, with multicast discovery or the Fast DDS
// discovery server. Each test on its own domain; namespaces are removed even when a test fails.
#include "team_process.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace trustalloc;

namespace {

const std::string kData = std::string(TRUSTALLOC_SOURCE_DIR) + "/tests/system/data/";

// The network namespaces whose names start with `prefix`.
std::vector<std::string> namespaces(const std::string& prefix) {
  std::vector<std::string> out;
  FILE* pipe = popen("ip netns list 2>/dev/null", "r");
  if (!pipe) return out;
  char line[512];
  while (fgets(line, sizeof line, pipe)) {
    std::string name(line);
    name = name.substr(0, name.find_first_of(" \n"));
    if (name.rfind(prefix, 0) == 0) out.push_back(name);
  }
  pclose(pipe);
  return out;
}

// Removes the namespaces of `team run --domain D` ("taD-...") before and after a test, whatever
// happens in it: a crashed run must not leave them, nor make the next run fail.
struct NamespaceGuard {
  std::string prefix;
  explicit NamespaceGuard(int domain) : prefix("ta" + std::to_string(domain) + "-") { clear(); }
  ~NamespaceGuard() { clear(); }
  void clear() const {
    for (const auto& n : namespaces(prefix)) {
      const std::string command = "ip netns delete " + n + " 2>/dev/null";
      if (std::system(command.c_str()) != 0)
        std::fprintf(stderr, "could not remove %s\n", n.c_str());
    }
  }
};

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : -1.0;
}

// Every task final once.
void expect_nothing_lost(const test::TeamRun& run, int tasks) {
  const auto& s = run.summary;
  ASSERT_FALSE(s.is_null()) << run.output;
  EXPECT_EQ(s["tasks_published"], tasks) << run.output;
  EXPECT_EQ(s["tasks_completed"], tasks) << run.output;
  EXPECT_EQ(s["tasks_lost"], 0) << run.output;
  EXPECT_EQ(s["tasks_duplicated"], 0) << run.output;
}

// A 10 s cut of host 1 (alice and arm) of a team on 3 hosts, then restored: both are declared
// lost within the lease and taken back after the restore.
void cut_for_ten_seconds(int domain, const std::string& name, const std::string& extra) {
  NamespaceGuard guard(domain);
  const auto run =
      test::run_team(kData + "faults-cut.yaml", domain, name, "--hosts 3 --rate 4 " + extra);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  expect_nothing_lost(run, 80);
  const auto& s = run.summary;
  ASSERT_TRUE(s.contains("network")) << run.output;
  EXPECT_EQ(s["network"]["hosts"], 3);
  EXPECT_EQ(s["network"]["agent_hosts"]["alice"], 1);
  EXPECT_EQ(s["network"]["agent_hosts"]["arm"], 1);
  ASSERT_TRUE(s.contains("faults_injected")) << run.output;
  ASSERT_EQ(s["faults_injected"].size(), 1u);
  const auto& cut = s["faults_injected"][0];
  EXPECT_EQ(cut["kind"], "cut_link");
  EXPECT_EQ(cut["target"], "alice");
  EXPECT_EQ(cut["host"], 1);
  EXPECT_NEAR(number(cut, "injected_at_s"), 3.0, 0.5);
  EXPECT_NEAR(number(cut, "restored_at_s"), 13.0, 0.5);
  // The coordinator (host 0) lost both agents of host 1 through liveliness, within the lease.
  ASSERT_TRUE(cut.contains("coordinator_saw")) << cut.dump();
  for (const char* agent : {"alice", "arm"}) {
    const auto& saw = cut["coordinator_saw"][agent];
    EXPECT_EQ(saw["declared_lost"], true) << agent << " " << cut.dump();
    EXPECT_GT(number(saw, "detected_after_s"), 0.0) << agent;
    EXPECT_LT(number(saw, "detected_after_s"), 2.0 + 0.5) << agent;
    // ... and took it back (same incarnation) once the link was up again.
    ASSERT_TRUE(saw.contains("back_at_s") && saw["back_at_s"].is_number())
        << agent << " " << cut.dump();
    EXPECT_GE(number(saw, "back_at_s"), number(cut, "restored_at_s")) << agent;
    EXPECT_LT(number(saw, "back_at_s"), number(cut, "restored_at_s") + 5.0) << agent;
  }
  EXPECT_TRUE(namespaces(guard.prefix).empty()) << "team run left its network namespaces";
}

}  // namespace

TEST(FaultsScenario, AnAgentKillWithRestartAndACoordinatorKillLoseNoTask) {
  constexpr int kDomain = 131;
  const auto run = test::run_team(kData + "faults-short.yaml", kDomain, "faults-short", "--rate 4");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  expect_nothing_lost(run, 60);
  const auto& s = run.summary;
  ASSERT_TRUE(s.contains("faults_injected")) << run.output;
  ASSERT_EQ(s["faults_injected"].size(), 2u);
  const auto& kill = s["faults_injected"][0];
  EXPECT_EQ(kill["kind"], "kill_agent");
  EXPECT_EQ(kill["target"], "bob");
  EXPECT_NEAR(number(kill, "injected_at_s"), 3.0, 0.5);
  EXPECT_NEAR(number(kill, "restarted_at_s"), 5.0, 0.5);
  // Detected through liveliness within the lease (2 s) and some slack for the machine.
  EXPECT_EQ(kill["declared_lost"], true) << kill.dump();
  EXPECT_GT(number(kill, "detected_after_s"), 0.0);
  EXPECT_LT(number(kill, "detected_after_s"), 2.0 + 0.5);
  EXPECT_TRUE(kill.contains("reallocated"));
  EXPECT_FALSE(kill.contains("clock")) << "the summary should carry started_at_monotonic_s";
  const auto& failover = s["faults_injected"][1];
  EXPECT_EQ(failover["kind"], "kill_coordinator");
  EXPECT_NEAR(number(failover, "injected_at_s"), 8.0, 0.5);
  EXPECT_GT(number(failover, "failover_after_s"), 0.0) << failover.dump();
  EXPECT_LT(number(failover, "failover_after_s"), 2.0 + 0.5) << failover.dump();
  // The restarted bob resumed from his SQLite state (the evidence he had learned), not empty.
  const auto logs = std::filesystem::temp_directory_path() /
                    ("trustalloc-faults-short-" + std::to_string(getpid())) / "summary-logs";
  const std::string log = read(logs / "bob.log");
  const auto last = log.rfind("resumed from");
  ASSERT_NE(last, std::string::npos) << log;
  EXPECT_NE(last, log.find("resumed from")) << "bob was not restarted: " << log;
  const std::string line = log.substr(last, log.find('\n', last) - last);
  EXPECT_EQ(line.find(" 0 outcomes processed"), std::string::npos) << line;
}

TEST(MultiHost, AHostCutOffForTenSecondsLosesNoTaskAndTheNamespacesGo) {
  cut_for_ten_seconds(132, "multihost-cut", "");
}

TEST(MultiHost, TheSameThroughTheFastDdsDiscoveryServer) {
  cut_for_ten_seconds(133, "multihost-ds", "--discovery-server");
  // The discovery server ran on host 0 and every service was its client.
  const auto log = std::filesystem::temp_directory_path() /
                   ("trustalloc-multihost-ds-" + std::to_string(getpid())) / "summary-logs" /
                   "discovery-server.log";
  EXPECT_NE(read(log).find("Server is running"), std::string::npos) << read(log);
}
