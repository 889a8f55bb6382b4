// A trust-agent killed with SIGKILL and restarted on the same SQLite state resumes with exactly
// the beliefs and evidence it had, and goes on; restarted after missing some of the team's
// tasks, it catches up from the coordinator's results. The test plays the rest of the team.
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/core/team_beliefs.hpp"
#include "trustalloc/dds/bus.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

using namespace trustalloc;

namespace {

constexpr int kDomain = 129;
const std::string kSource = TRUSTALLOC_SOURCE_DIR;

bool eventually(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The agent's beliefs as last published (since the last reset).
struct Heard {
  std::mutex mutex;
  std::condition_variable cv;
  std::optional<BeliefSnapshot> latest;
  bool wait_for(const std::function<bool(const BeliefSnapshot&)>& ok) {
    std::unique_lock<std::mutex> l(mutex);
    return cv.wait_for(l, std::chrono::seconds(20), [&] { return latest && ok(*latest); });
  }
  // As the coordinator does while it lacks an agent's beliefs: names it in its status, twice a
  // second, until they come. (An introduction written before our reader matched the agent's
  // writer never reaches this VOLATILE reader.)
  bool wait_asking(dds::Bus& coordinator, AgentIndex agent,
                   const std::function<bool(const BeliefSnapshot&)>& ok) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::unique_lock<std::mutex> l(mutex);
    while (!(latest && ok(*latest))) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      l.unlock();
      coordinator.publish(CoordinatorStatus{"test", 1, 0, 0, 0, 0, false, {agent}, -1, {}, {}});
      l.lock();
      cv.wait_for(l, std::chrono::milliseconds(500), [&] { return latest && ok(*latest); });
    }
    return true;
  }
};

}  // namespace

TEST(AgentRestart, KilledWithSigkillItResumesWithExactlyItsBeliefsAndEvidence) {
  const std::string scenario_file = kSource + "/tests/system/data/team-artificial.yaml";
  const Scenario scenario = config::load_scenario(scenario_file);
  const AgentIndex arm = scenario.agent_index("arm");
  const auto dir = test::scratch_dir("agent-restart");
  const std::string db = (dir / "arm.db").string();
  const std::vector<std::string> args = {std::string(TRUSTALLOC_BIN_DIR) + "/trust-agent",
                                         "--scenario",
                                         scenario_file,
                                         "--domain",
                                         std::to_string(kDomain),
                                         "--agent",
                                         "arm",
                                         "--state",
                                         db};
  Heard heard;
  // The rest of the team: one participant per other member (arm introduces itself once the
  // coordinator, the first of them, hears it).
  std::vector<std::unique_ptr<dds::Bus>> team;
  for (const auto& a : scenario.agents) {
    dds::BusOptions o;
    o.domain = kDomain;
    o.participant_name = "test-" + a.id;
    team.push_back(std::make_unique<dds::Bus>(scenario, o, nullptr));
    team.back()->on_outcome([](const Outcome&) {});
  }
  dds::Bus& coordinator = *team.front();
  coordinator.advertise(dds::Topic::Assignments);
  coordinator.advertise(dds::Topic::DirectAssignments);
  coordinator.advertise(dds::Topic::Outcomes);
  coordinator.advertise(dds::Topic::Results);
  coordinator.advertise(dds::Topic::CoordinatorStatus);
  // The agent's beliefs as a reader holds them: its full update, then the deltas on top.
  coordinator.on_beliefs([&](const BeliefUpdate& b) {
    if (b.agent != arm) return;
    std::lock_guard<std::mutex> l(heard.mutex);
    if (!heard.latest && !b.full) return;
    if (!heard.latest) heard.latest.emplace();
    apply_update(b, *heard.latest);
    heard.cv.notify_all();
  });

  pid_t pid = test::spawn(args, (dir / "arm.log").string());
  const test::ChildGuard guard(pid);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(
      heard.wait_asking(coordinator, arm, [](const BeliefSnapshot& b) { return b.version == 0; }))
      << "see " << dir;
  ASSERT_TRUE(
      eventually([&] { return coordinator.matched_readers(dds::Topic::DirectAssignments) >= 1; }));

  // 24 tasks: every other one to arm, which executes it; the rest to peers, whose results (what
  // the coordinator's ledger recorded) we send: agents learn their peers from results. As the
  // coordinator does, each decision goes to its assignee alone and on the broadcast, which arm
  // does not read.
  Rng rng(5);
  TaskGenerator generator = scenario.tasks;
  const int tasks = 24;
  for (int t = 0; t < tasks; ++t) {
    const AgentIndex assignee = t % 2 ? arm : static_cast<AgentIndex>((t / 2) % 2 ? 3 : 0);
    const Assignment a{static_cast<std::uint64_t>(t), assignee, generator.next(rng), true,
                       static_cast<std::uint64_t>(t + 1)};
    if (assignee == arm) {
      ASSERT_TRUE(coordinator.publish_direct(arm, {a}));
    }
    ASSERT_TRUE(coordinator.publish(a));
    if (assignee != arm) {
      ASSERT_TRUE(coordinator.publish(TaskResult{a, outcome_draw(2, 0, a.task_id) < 0.5}));
    }
  }
  ASSERT_TRUE(heard.wait_for([&](const BeliefSnapshot& b) {
    return b.version == static_cast<std::uint64_t>(tasks);
  })) << "arm did not learn from every outcome; see "
      << dir;
  BeliefSnapshot before;
  {
    std::lock_guard<std::mutex> l(heard.mutex);
    before = *heard.latest;
    heard.latest.reset();
  }

  const pid_t killed = pid;
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  {
    const auto saved = store::AgentStore(db, scenario, arm).load();
    EXPECT_EQ(saved.accepted.size(), static_cast<std::size_t>(tasks));
    EXPECT_EQ(saved.learned.size(), static_cast<std::size_t>(tasks));
  }

  pid = test::spawn(args, (dir / "arm.log").string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(heard.wait_asking(coordinator, arm, [](const BeliefSnapshot&) { return true; }))
      << "the restarted agent said nothing";
  BeliefSnapshot after;
  {
    std::lock_guard<std::mutex> l(heard.mutex);
    after = *heard.latest;
  }
  EXPECT_EQ(after.version, before.version);
  EXPECT_EQ(after.observations, before.observations);
  ASSERT_EQ(after.beliefs.size(), before.beliefs.size());
  for (std::size_t p = 0; p < before.beliefs.size(); ++p) {
    for (int i = 0; i < scenario.dimensions; ++i) {  // exactly: bit for bit
      EXPECT_EQ(after.beliefs[p].lower[i], before.beliefs[p].lower[i]) << scenario.agents[p].id;
      EXPECT_EQ(after.beliefs[p].upper[i], before.beliefs[p].upper[i]) << scenario.agents[p].id;
    }
  }
  // And it goes on where it was: a new task of its own is executed and learned from.
  ASSERT_TRUE(
      eventually([&] { return coordinator.matched_readers(dds::Topic::DirectAssignments) >= 1; }));
  ASSERT_TRUE(coordinator.publish_direct(
      arm, {Assignment{static_cast<std::uint64_t>(tasks), arm, generator.next(rng), true,
                       static_cast<std::uint64_t>(tasks + 1)}}));
  EXPECT_TRUE(heard.wait_for(
      [&](const BeliefSnapshot& b) { return b.version == static_cast<std::uint64_t>(tasks + 1); }));

  // Down again; meanwhile the team finishes six tasks arm never hears of. Restarted, it catches up
  // from the ledger's results (TRANSIENT_LOCAL: they wait in the coordinator's writer).
  kill(pid, SIGTERM);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  BeliefSnapshot before_missed;
  {
    std::lock_guard<std::mutex> l(heard.mutex);
    before_missed = *heard.latest;
    heard.latest.reset();
  }
  const int missed = 6;
  for (int t = tasks + 1; t < tasks + 1 + missed; ++t) {
    const Assignment d{static_cast<std::uint64_t>(t), 3, generator.next(rng), true,
                       static_cast<std::uint64_t>(t + 1)};
    ASSERT_TRUE(coordinator.publish(TaskResult{d, t % 2 == 0}));
  }
  pid = test::spawn(args, (dir / "arm.log").string());
  ASSERT_GT(pid, 0);
  EXPECT_TRUE(heard.wait_asking(coordinator, arm,
                                [&](const BeliefSnapshot& b) {
                                  return b.version ==
                                         static_cast<std::uint64_t>(tasks + 1 + missed);
                                }))
      << "the restarted agent did not learn the results it missed; see " << dir;
  {
    std::lock_guard<std::mutex> l(heard.mutex);
    if (heard.latest) {
      EXPECT_EQ(heard.latest->observations[3], before_missed.observations[3] + missed)
          << "rover's evidence";
    }
  }
  kill(pid, SIGTERM);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  team.clear();
  test::remove_shared_memory_of(killed, kDomain);
}
