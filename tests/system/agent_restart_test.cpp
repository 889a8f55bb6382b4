// A trust-agent killed with SIGKILL and restarted on the same SQLite state resumes with exactly
// the beliefs and evidence it had, and goes on. The test plays the rest of the team over DDS.
#include "team_process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/dds/bus.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <signal.h>
#include <spawn.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

extern char** environ;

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

// SIGKILL leaves the killed process's Fast DDS shared-memory files in /dev/shm: its ports (in
// this test's private domain, whose other participants have all closed by now) and its
// data-sharing segments (named by its GUID prefix, whose bytes 4–5 are its pid, little-endian).
void remove_shared_memory_of(pid_t pid) {
  namespace fs = std::filesystem;
  const int first_port = 7400 + 250 * kDomain, last_port = first_port + 250;
  char pid_bytes[8];
  std::snprintf(pid_bytes, sizeof pid_bytes, "%02x.%02x", pid & 0xff, (pid >> 8) & 0xff);
  std::error_code ec;
  for (const auto& f : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = f.path().filename().string();
    bool ours = false;
    const auto at = name.find("fastrtps_port");
    if (at != std::string::npos) {
      const int port = std::atoi(name.c_str() + at + 13);
      ours = port >= first_port && port < last_port;
    } else if (name.rfind("fast_datasharing_", 0) == 0) {
      ours = name.compare(17 + 12, 5, pid_bytes) == 0;  // "01.0f.hh.hh." then the pid bytes
    }
    if (ours) fs::remove(f.path(), ec);
  }
  // Its global segment: `fastrtps_<id>` with a lock file `fastrtps_<id>_el` that a live owner
  // holds locked. A lock we can take is a dead owner's.
  for (const auto& f : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("fastrtps_", 0) != 0 || name.size() < 3 || name.compare(name.size() - 3, 3, "_el") != 0) continue;
    const int fd = open(f.path().c_str(), O_RDWR);
    if (fd < 0) continue;
    const bool dead = flock(fd, LOCK_EX | LOCK_NB) == 0;
    close(fd);
    if (dead && name.rfind("fastrtps_port", 0) != 0) {
      fs::remove(f.path(), ec);
      fs::remove(f.path().string().substr(0, f.path().string().size() - 3), ec);
    }
  }
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// The latest beliefs the agent published.
struct Heard {
  std::mutex mutex;
  std::condition_variable cv;
  std::optional<BeliefSnapshot> latest;
  bool wait_for(const std::function<bool(const BeliefSnapshot&)>& ok) {
    std::unique_lock<std::mutex> l(mutex);
    return cv.wait_for(l, std::chrono::seconds(20), [&] { return latest && ok(*latest); });
  }
};

}  // namespace

TEST(AgentRestart, KilledWithSigkillItResumesWithExactlyItsBeliefsAndEvidence) {
  const std::string scenario_file = kSource + "/tests/system/data/team-artificial.yaml";
  const Scenario scenario = config::load_scenario(scenario_file);
  const AgentIndex arm = scenario.agent_index("arm");
  const auto dir = test::scratch_dir("agent-restart");
  const std::string db = (dir / "arm.db").string();
  const std::vector<std::string> args = {std::string(TRUSTALLOC_BIN_DIR) + "/trust-agent", "--scenario", scenario_file,
                                         "--domain", std::to_string(kDomain), "--agent", "arm", "--state", db};
  Heard heard;
  // The rest of the team: one participant per other member, so that arm, which introduces itself
  // once every member can hear its outcomes, starts at once.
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
  coordinator.advertise(dds::Topic::Outcomes);
  coordinator.on_beliefs([&](const BeliefSnapshot& b) {
    if (b.agent != arm) return;
    std::lock_guard<std::mutex> l(heard.mutex);
    heard.latest = b;
    heard.cv.notify_all();
  });

  pid_t pid = spawn(args, (dir / "arm.log").string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(heard.wait_for([](const BeliefSnapshot& b) { return b.version == 0; })) << "see " << dir;
  ASSERT_TRUE(eventually([&] { return coordinator.matched_readers(dds::Topic::Assignments) >= 1; }));

  // 24 tasks: every other one to arm, which executes it; the rest to peers, whose outcomes we send.
  Rng rng(5);
  TaskGenerator generator = scenario.tasks;
  const int tasks = 24;
  for (int t = 0; t < tasks; ++t) {
    const AgentIndex assignee = t % 2 ? arm : static_cast<AgentIndex>((t / 2) % 2 ? 3 : 0);
    const Assignment a{static_cast<std::uint64_t>(t), assignee, generator.next(rng), true, static_cast<std::uint64_t>(t + 1)};
    ASSERT_TRUE(coordinator.publish(a));
    if (assignee != arm) {
      ASSERT_TRUE(coordinator.publish(Outcome{a.task_id, assignee, outcome_draw(2, 0, a.task_id) < 0.5}));
    }
  }
  ASSERT_TRUE(heard.wait_for([&](const BeliefSnapshot& b) { return b.version == static_cast<std::uint64_t>(tasks); }))
      << "arm did not learn from every outcome; see " << dir;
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

  pid = spawn(args, (dir / "arm.log").string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(heard.wait_for([](const BeliefSnapshot&) { return true; })) << "the restarted agent said nothing";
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
  ASSERT_TRUE(eventually([&] { return coordinator.matched_readers(dds::Topic::Assignments) >= 1; }));
  ASSERT_TRUE(coordinator.publish(Assignment{static_cast<std::uint64_t>(tasks), arm, generator.next(rng), true,
                                             static_cast<std::uint64_t>(tasks + 1)}));
  EXPECT_TRUE(heard.wait_for([&](const BeliefSnapshot& b) { return b.version == static_cast<std::uint64_t>(tasks + 1); }));

  kill(pid, SIGTERM);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  team.clear();
  remove_shared_memory_of(killed);
}
