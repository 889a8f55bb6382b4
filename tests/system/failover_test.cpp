// The hot-standby coordinator: a primary and a standby coordinator, four agents and a task
// source, all real processes. Once the primary has made some decisions it is killed with
// SIGKILL; the standby notices through DDS liveliness, takes over (EXCLUSIVE ownership lets the
// agents accept it once the primary's writers are dead), finishes the run and writes the summary.
// Every task must end in exactly one final state, none executed twice, and the take-over must
// come within 2 s of the kill. The same kill without a standby: the coordinator is started
// again on its SQLite ledger — at once, or once the team has dropped the dead one — and finishes
// the run.
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace trustalloc;

namespace {

double monotonic_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Who finishes the run after the kill: the standby started beside the primary, or the primary
/// started again on its ledger once the team has dropped the dead process (its participant lease
/// ran out) and its files are gone from /dev/shm.
enum class Finisher { Standby, RestartWhenForgotten };

/// Four agents, a coordinator and a task source (300 tasks at 100/s: the kill lands mid-run). The
/// coordinator is killed with SIGKILL after 60 decisions; then `how` says who finishes the run.
/// Returns the summary of the coordinator that finished, and when the kill and the restart were
/// (CLOCK_MONOTONIC).
struct KillRun {
  nlohmann::json summary;
  double killed_at = 0;
  double restarted_at = 0;
  std::string dir;
};

KillRun run_with_coordinator_kill(int domain, const std::string& name, Finisher how) {
  const std::string scenario_file =
      std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml";
  const Scenario scenario = config::load_scenario(scenario_file);
  const auto dir = test::scratch_dir(name);
  KillRun result;
  result.dir = dir.string();
  const std::string bin = TRUSTALLOC_BIN_DIR;
  const std::vector<std::string> common = {"--scenario", scenario_file, "--domain",
                                           std::to_string(domain)};
  auto args = [&](const std::string& program, std::vector<std::string> extra) {
    std::vector<std::string> a = {bin + "/" + program};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  std::atomic<int> decisions{0};
  dds::BusOptions o;
  o.domain = domain;
  o.participant_name = "test-watcher";
  dds::Bus watcher(scenario, o, nullptr);
  watcher.on_assignment([&](const Assignment&) { ++decisions; });

  std::vector<pid_t> others;
  for (const auto& a : scenario.agents) {
    others.push_back(
        test::spawn(args("trust-agent", {"--agent", a.id}), (dir / (a.id + ".log")).string()));
  }
  const std::string summary = (dir / "summary.json").string();
  const bool restart = how != Finisher::Standby;
  const std::vector<std::string> coordinator_args =
      restart ? args("coordinator", {"--summary", summary, "--state", (dir / "ledger.db").string()})
              : args("coordinator", {"--summary", summary});
  const pid_t primary = test::spawn(coordinator_args, (dir / "primary.log").string());
  pid_t finisher = restart ? -1
                           : test::spawn(args("coordinator", {"--summary", summary, "--standby"}),
                                         (dir / "standby.log").string());
  others.push_back(
      test::spawn(args("task-source", {"--rate", "100"}), (dir / "task-source.log").string()));
  auto stop_all = [&] {
    if (finisher > 0) others.push_back(finisher);
    for (pid_t p : others) kill(p, SIGTERM);
    // Known (docs/reliability.md): once, after a coordinator restart, the task source's Fast DDS
    // event thread spun in StatefulWriter::add_gaps_for_holes_in_history_ and the process could
    // not stop. A process that does not stop is killed after 10 s, said on the output.
    const auto grace = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (pid_t p : others) {
      int status = 0;
      while (waitpid(p, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > grace) {
          std::cout << "process " << p << " did not stop on SIGTERM within 10 s: killed\n";
          kill(p, SIGKILL);
          waitpid(p, &status, 0);
          test::remove_shared_memory_of(p, domain);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (decisions < 60 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_GE(decisions.load(), 60) << "the coordinator made too few decisions; see " << dir;
  kill(primary, SIGKILL);
  result.killed_at = monotonic_now();
  int status = 0;
  waitpid(primary, &status, 0);
  if (restart) {
    // Nothing of the team goes through /dev/shm (config/qos/trustalloc.xml): with Fast DDS's
    // shared-memory transport or data sharing, what a killed process left there made its
    // successor deaf to the team, or killed a teammate (docs/reliability.md).
    EXPECT_EQ(test::shared_memory_files_of(primary, domain), std::vector<std::string>{})
        << "the killed coordinator left Fast DDS files in /dev/shm";
  }
  if (how == Finisher::RestartWhenForgotten) {
    // The team drops the dead participant when its 3 s lease runs out: the watcher, a reader of
    // its assignments, sees that writer unmatched. Then whatever it left in /dev/shm goes.
    while (watcher.matched_writers(dds::Topic::Assignments) > 0 &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::cout << "the team dropped the killed coordinator " << monotonic_now() - result.killed_at
              << " s after the kill\n";
    test::remove_shared_memory_of(primary, domain);
  }
  if (restart) {
    result.restarted_at = monotonic_now();
    finisher = test::spawn(coordinator_args, (dir / "restarted.log").string());
  }

  bool ended = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(finisher, &status, WNOHANG) == finisher) {
      ended = true;
      finisher = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  stop_all();
  test::remove_shared_memory_of(primary, domain);
  EXPECT_TRUE(ended) << "the run did not finish; see " << dir;
  std::ifstream in(summary);
  if (in) result.summary = nlohmann::json::parse(in);
  return result;
}

void expect_every_task_final_once(const KillRun& r) {
  const auto& s = r.summary;
  ASSERT_FALSE(s.is_null()) << "no summary; see " << r.dir;
  EXPECT_EQ(s["tasks_completed"], 300);
  EXPECT_EQ(s["tasks_lost"], 0);
  EXPECT_EQ(s["tasks_duplicated"], 0);
  std::set<std::uint64_t> tasks;
  for (const auto& a : s["assignments"])
    EXPECT_TRUE(tasks.insert(a["task"].get<std::uint64_t>()).second);
  EXPECT_EQ(tasks.size(), 300u);
}

// No standby: the coordinator started again on its SQLite ledger resumed and finished the run.
void expect_resumed(const KillRun& r) {
  expect_every_task_final_once(r);
  std::ifstream log(r.dir + "/restarted.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("resumed from"), std::string::npos)
      << "the restarted coordinator did not resume; see " << r.dir;
  // It takes over once it hears every agent (or after its 30 s assembly timeout, without them).
  const std::string assembled = "team assembled in ";
  const auto at = text.find(assembled);
  ASSERT_NE(at, std::string::npos) << "the restarted coordinator never took over; see " << r.dir;
  const double assembly = std::stod(text.substr(at + assembled.size()));
  std::cout << "restarted " << r.restarted_at - r.killed_at
            << " s after the kill; heard the team after " << assembly << " s\n";
  EXPECT_LT(assembly, 5.0) << "the restarted coordinator did not hear the team; see " << r.dir;
}

}  // namespace

TEST(Failover, TheStandbyTakesOverWithinTwoSecondsAndNoTaskIsLostOrDoneTwice) {
  const KillRun r = run_with_coordinator_kill(128, "failover", Finisher::Standby);
  expect_every_task_final_once(r);
  const auto& s = r.summary;
  ASSERT_TRUE(s.contains("failover")) << "the summary was not written by a standby that took over";
  const double took_over =
      s["started_at_monotonic_s"].get<double>() + s["failover"]["took_over_at_s"].get<double>();
  const double failover = took_over - r.killed_at;
  std::cout << "failover: took over " << failover << " s after the kill (primary lost after "
            << s["started_at_monotonic_s"].get<double>() +
                   s["failover"]["primary_lost_at_s"].get<double>() - r.killed_at
            << " s)\n";
  EXPECT_GT(failover, 0.0);
  EXPECT_LT(failover, 2.0);
}

// A coordinator restarted at once resumes from its ledger as its own standby and takes over
// once the team is back: that rule is CoordinatorNodeTest.ARestartResumesFromTheLedgerAnd…
// (tests/unit/coordinator_node_test.cpp). Here, the harder case with real processes: the team
// had already dropped the dead coordinator when the new one came.
TEST(CoordinatorRestart, RestartedAfterTheTeamDroppedItItResumesAndNoTaskIsLostOrDoneTwice) {
  expect_resumed(
      run_with_coordinator_kill(141, "coordinator-restart-late", Finisher::RestartWhenForgotten));
}
