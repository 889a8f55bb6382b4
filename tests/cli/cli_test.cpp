// Runs build/bin/trustalloc as a user would and checks what it prints and exits with.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

const std::string kSource = TRUSTALLOC_SOURCE_DIR;

std::string scenario(const std::string& name) {
  return kSource + "/config/scenarios/" + name;
}

fs::path temp_dir() {
  fs::path dir = fs::temp_directory_path() / ("trustalloc-cli-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

// `program args`: its exit code, standard output and standard error.
Result run(const std::string& program, const std::string& args) {
  const fs::path err_file = temp_dir() / "stderr.txt";
  const std::string command = program + " " + args + " 2>" + err_file.string();
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

Result trustalloc(const std::string& args) {
  return run(TRUSTALLOC_BIN, args);
}

void expect_summary(const nlohmann::json& metric) {
  for (const char* k : {"mean", "median", "sd"}) EXPECT_TRUE(metric.contains(k)) << k;
}

}  // namespace

TEST(Simulate, CaseOnePrintsTheContractJson) {
  const Result r =
      trustalloc("simulate --scenario " + scenario("scirep-case1.yaml") + " --runs 10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scenario"], "scirep-case1");
  EXPECT_EQ(j["runs"], 10);
  for (const char* method : {"trust", "random", "threshold", "oracle"}) {
    ASSERT_TRUE(j["methods"].contains(method)) << method;
    for (const char* metric : {"team_performance", "team_total_reward", "human_performance",
                               "robot_performance", "human_share", "total_reward", "regret"}) {
      ASSERT_TRUE(j["methods"][method].contains(metric)) << method << " " << metric;
      expect_summary(j["methods"][method][metric]);
    }
  }
  // The published ordering: trust beats random and threshold on team performance.
  const double trust = j["methods"]["trust"]["team_performance"]["mean"];
  EXPECT_GT(trust, j["methods"]["random"]["team_performance"]["mean"].get<double>());
  EXPECT_GT(trust, j["methods"]["threshold"]["team_performance"]["mean"].get<double>());
}

TEST(Simulate, CaseTwoRunsBothThresholdGuesses) {
  const Result r =
      trustalloc("simulate --scenario " + scenario("scirep-case2.yaml") + " --runs 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["methods"].contains("threshold"));
  EXPECT_TRUE(j["methods"].contains("threshold-minus"));
  EXPECT_EQ(j["runs"], 3);
}

TEST(Simulate, DrawsTheCapabilitiesPerRunWhenAskedAndOnlyWithoutTime) {
  const std::string args = "simulate --scenario " + scenario("scirep-case2.yaml") + " --runs 3";
  const Result given = trustalloc(args + " --json");
  const Result drawn = trustalloc(args + " --json --draw-capabilities");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  const auto g = nlohmann::json::parse(given.out);
  const auto d = nlohmann::json::parse(drawn.out);
  EXPECT_EQ(g["capabilities"], "given");
  EXPECT_EQ(d["capabilities"], "drawn");
  EXPECT_NE(g["methods"]["trust"]["human_share"]["mean"],
            d["methods"]["trust"]["human_share"]["mean"]);
  EXPECT_EQ(d["methods"]["oracle"]["regret"]["mean"], 0.0);
  const Result table = trustalloc(args + " --draw-capabilities");
  EXPECT_NE(table.out.find("capabilities drawn per run"), std::string::npos) << table.out;

  const Result shift = trustalloc("simulate --scenario " + scenario("shift-light.yaml") +
                                  " --runs 1 --draw-capabilities");
  EXPECT_EQ(shift.exit_code, 2);
  EXPECT_NE(shift.err.find("--draw-capabilities"), std::string::npos) << shift.err;
}

TEST(Simulate, SameSeedSameOutput) {
  const std::string args =
      "simulate --scenario " + scenario("team-3h3r.yaml") + " --runs 2 --seed 5 --json";
  const Result a = trustalloc(args);
  const Result b = trustalloc(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(Simulate, PrintsATableAndWritesThePlot) {
  const fs::path plot = temp_dir() / "map.svg";
  fs::remove(plot);
  const Result r = trustalloc("simulate --scenario " + scenario("scirep-case1.yaml") +
                              " --runs 1 --plot " + plot.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("team perf %"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("oracle"), std::string::npos);
  ASSERT_TRUE(fs::exists(plot));
  std::ifstream in(plot);
  std::string first;
  std::getline(in, first);
  EXPECT_NE(first.find("<svg"), std::string::npos);
}

TEST(Simulate, ABadScenarioExitsTwoAndWritesNothing) {
  const fs::path plot = temp_dir() / "never.svg";
  fs::remove(plot);
  const std::string bad = kSource + "/tests/unit/data/bad/nan.yaml";
  const Result r = trustalloc("simulate --scenario " + bad + " --json --plot " + plot.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(bad + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outcome.eta"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(plot));
}

// A secured team without its credentials: `team run` says so, and how to make them, before it
// starts anything.
TEST(TeamRun, ASecuredTeamWithoutCredentialsExitsTwoBeforeStartingAnything) {
  const fs::path dir = temp_dir() / "no-credentials";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(scenario("secure.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml = yaml.substr(0, yaml.find("\nsecurity:")) +
         "\nsecurity:\n  credentials: " + (dir / "credentials").string() + "\n";
  const fs::path file = dir / "secure.yaml";
  std::ofstream(file) << yaml;
  const fs::path summary = dir / "summary.json";
  const Result r = trustalloc("team run --scenario " + file.string() + " --domain 216 --summary " +
                              summary.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("security.credentials"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trustalloc security init --team " + file.string() + " --out " +
                       (dir / "credentials").string()),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "summary-logs")) << "nothing was started";
}

TEST(Simulate, AMissingScenarioIsAUsageError) {
  const Result r = trustalloc("simulate --scenario /no/such/file.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
}

TEST(Converge, BtmBoundsEndWithinTheTarget) {
  const Result r =
      trustalloc("converge --scenario " + scenario("btm-convergence.yaml") + " --tasks 800 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["true"].size(), 2u);
  ASSERT_EQ(j["bounds"].size(), 2u);
  EXPECT_EQ(j["trajectory"].size(), 800u);
  EXPECT_TRUE(j.contains("loss"));
  for (int i = 0; i < 2; ++i) {
    const double l = j["bounds"][i][0], u = j["bounds"][i][1], t = j["true"][i];
    EXPECT_LT(std::abs(l - t) + std::abs(u - t), 0.12) << "dimension " << i;
  }
}

TEST(Converge, WritesThePlot) {
  const fs::path plot = temp_dir() / "bounds.svg";
  fs::remove(plot);
  const Result r = trustalloc("converge --scenario " + scenario("btm-convergence.yaml") +
                              " --tasks 50 --plot " + plot.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(plot));
  EXPECT_NE(r.out.find("trustee"), std::string::npos);
}

TEST(Bench, FitPrintsTheContractJson) {
  const Result r = trustalloc("bench fit --json --min-seconds 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"fit_us", "adam_us", "fit_loss", "adam_loss"})
    ASSERT_TRUE(j.contains(k)) << k;
  EXPECT_LE(j["fit_loss"].get<double>(), j["adam_loss"].get<double>() + 1e-12);
}

std::string negotiation_script(const std::string& name) {
  return kSource + "/tests/negotiation/" + name;
}

TEST(Bench, ScaleRefusesATeamSizeOutOfRange) {
  // Each size is checked before any process starts: 1 is below a team, 200 above the DDS bound.
  for (const char* sizes : {"1,200", "10,200", "1"}) {
    const Result r = trustalloc(std::string("bench scale --agents ") + sizes);
    EXPECT_EQ(r.exit_code, 2) << sizes << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("--agents"), std::string::npos) << r.err;
  }
  const Result help = trustalloc("bench scale --help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_NE(help.out.find("--pipelined-tasks"), std::string::npos) << help.out;
}

TEST(Negotiate, PrintsTheRoundsTheTranscriptAndTheVerdict) {
  const Result r = trustalloc("negotiate --script " + negotiation_script("concede-after-k.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("round 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("concession → rover"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("as expected"), std::string::npos) << r.out;
}

TEST(Negotiate, JsonCarriesTheResultAndEveryEvent) {
  const Result r =
      trustalloc("negotiate --script " + negotiation_script("human-refuses.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pass"], true);
  EXPECT_EQ(j["result"]["assignee"], "arm");
  EXPECT_EQ(j["result"]["agreed"], true);
  EXPECT_EQ(j["result"]["rounds"], 2);
  bool refusal = false;
  for (const auto& e : j["transcript"])
    refusal = refusal || (e["event"] == "refusal" && e["party"] == "alice");
  EXPECT_TRUE(refusal);
}

TEST(Negotiate, AnOutcomeOtherThanExpectedExitsOneWithTheDifference) {
  const fs::path script = temp_dir() / "wrong-expectation.yaml";
  std::ifstream in(negotiation_script("two-party-concession.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("assignee: rover"), 15, "assignee: arm");
  std::ofstream(script) << yaml;
  const Result r = trustalloc("negotiate --script " + script.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("NOT as expected"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("assignee: expected arm, got rover"), std::string::npos) << r.out;
}

TEST(Negotiate, ABadScriptExitsTwoNamingLineAndKey) {
  const fs::path script = temp_dir() / "bad-script.yaml";
  std::ofstream(script) << "name: bad\ntask: {requirements: [0.5]}\nagents:\n"
                           "  - {id: a, kind: robot, utilities: {a: 1.0}, behaviour: sulking}\n"
                           "expect: {assignee: a}\n";
  const Result r = trustalloc("negotiate --script " + script.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(script.string() + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("behaviour"), std::string::npos) << r.err;
}

TEST(Help, EveryCommandHasHelp) {
  for (const char* cmd :
       {"", "simulate", "converge", "bench", "bench fit", "bench e2e", "bench negotiation",
        "bench scale", "bench soak", "team", "team run", "team up", "team status", "negotiate"}) {
    const Result r = trustalloc(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--help"), std::string::npos) << cmd;
  }
}

TEST(Help, EveryServiceHasHelpAndRejectsABadConfig) {
  const std::string bin =
      std::string(TRUSTALLOC_BIN).substr(0, std::string(TRUSTALLOC_BIN).rfind('/'));
  for (const char* service : {"coordinator", "trust-agent", "task-source", "ros-bridge"}) {
    const std::string path = bin + "/" + service;
    FILE* pipe = popen((path + " --help 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    const int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 0) << service;
    EXPECT_NE(out.find("--config"), std::string::npos) << service;
    // A bad scenario fails at start with its file, line and key, and exit code 2.
    const std::string bad = kSource + "/tests/unit/data/bad/nan.yaml";
    const std::string agent = std::string(service) == "trust-agent" ? " --agent r1" : "";
    pipe = popen((path + " --scenario " + bad + agent + " 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    out.clear();
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
    EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << service << ": " << out;
    EXPECT_NE(out.find(bad + ":4:"), std::string::npos) << service << ": " << out;
  }
}

TEST(Help, TheRosBridgeRefusesAScenarioThatDoesNotDeclareItsSource) {
  // default.yaml declares only the team's own task-source: every bridged request would be
  // rejected by the coordinator, so the bridge stops at start, naming file, key and source.
  const std::string bridge =
      std::string(TRUSTALLOC_BIN).substr(0, std::string(TRUSTALLOC_BIN).rfind('/')) + "/ros-bridge";
  const std::string file = scenario("default.yaml");
  const Result r = run(bridge, "--scenario " + file + " --domain 227");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ": sources: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'ros-bridge'"), std::string::npos) << r.err;
  const Result named =
      run(bridge, "--scenario " + scenario("ros2.yaml") + " --source ward-terminal --domain 227");
  EXPECT_EQ(named.exit_code, 2) << named.err;
  EXPECT_NE(named.err.find("'ward-terminal'"), std::string::npos) << named.err;
}

TEST(TeamRun, ALinkCutWithoutHostsIsBadInputNamingTheFault) {
  // A cut needs the team spread over network namespaces: refused before anything starts.
  const std::string file = kSource + "/tests/system/data/faults-cut.yaml";
  const Result r = trustalloc("team run --scenario " + file + " --summary " +
                              (temp_dir() / "cut.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(file + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("faults[0].cut"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--hosts"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(temp_dir() / "cut.json"));
}

TEST(TeamRun, ABadFaultIsBadInputNamingFileLineAndKey) {
  const std::string file = kSource + "/tests/unit/data/bad/fault-unknown-agent.yaml";
  const Result r = trustalloc("team run --scenario " + file + " --summary " +
                              (temp_dir() / "bad.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ":23:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("faults[1].kill"), std::string::npos) << r.err;
}

TEST(Help, AServiceRejectsABadDiscoveryServerNamingTheKey) {
  const std::string bin =
      std::string(TRUSTALLOC_BIN).substr(0, std::string(TRUSTALLOC_BIN).rfind('/'));
  const fs::path config = temp_dir() / "bad-ds.yaml";
  std::ofstream(config) << "scenario: " << scenario("default.yaml")
                        << "\ndomain: 3\ndiscovery_server: 10.77.0.1\n";
  FILE* pipe = popen((bin + "/task-source --config " + config.string() + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << out;
  EXPECT_NE(out.find(config.string() + ":3:"), std::string::npos) << out;
  EXPECT_NE(out.find("discovery_server"), std::string::npos) << out;
  EXPECT_NE(out.find("IPv4:PORT"), std::string::npos) << out;
}

// An open-ended scenario (no tasks.count) is `team up`'s: what runs a finite number of tasks
// refuses it at start, with the file, the line and the key, and `team up` refuses a finite one.
TEST(OpenEnded, CommandsThatNeedACountRefuseAnOpenEndedScenarioAndTeamUpAFiniteOne) {
  const std::string open = scenario("open-ended.yaml");
  const Result simulate = trustalloc("simulate --scenario " + open);
  EXPECT_EQ(simulate.exit_code, 2) << simulate.err;
  EXPECT_NE(simulate.err.find(open + ":"), std::string::npos) << simulate.err;
  EXPECT_NE(simulate.err.find("tasks: expected a count: `simulate` runs a finite number of tasks"),
            std::string::npos)
      << simulate.err;
  const Result team_run = trustalloc("team run --scenario " + open + " --summary " +
                                     (temp_dir() / "open.json").string());
  EXPECT_EQ(team_run.exit_code, 2) << team_run.err;
  EXPECT_NE(team_run.err.find("`team run` runs a finite number of tasks"), std::string::npos)
      << team_run.err;
  EXPECT_NE(team_run.err.find("team up"), std::string::npos) << team_run.err;
  const Result up = trustalloc("team up --scenario " + scenario("default.yaml") + " --dir " +
                               (temp_dir() / "up").string());
  EXPECT_EQ(up.exit_code, 2) << up.err;
  EXPECT_NE(up.err.find("tasks.count"), std::string::npos) << up.err;
  EXPECT_NE(up.err.find("no count: `team up` runs a team until it is stopped"), std::string::npos)
      << up.err;
  // A task source of an open-ended team needs to be told how many or how fast.
  const std::string bin =
      std::string(TRUSTALLOC_BIN).substr(0, std::string(TRUSTALLOC_BIN).rfind('/'));
  const Result source = run(bin + "/task-source", "--scenario " + open);
  EXPECT_EQ(source.exit_code, 2) << source.out << source.err;
  EXPECT_NE((source.out + source.err).find("--rate R"), std::string::npos) << source.err;
}
