#pragma once
// Runs `trustalloc team run` as a process and reads back its summary.

#include "trustalloc/launch/shared_memory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <string>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;

namespace trustalloc::test {

struct TeamRun {
  int exit_code = -1;
  std::string output;
  nlohmann::json summary;
};

/// A fresh directory under the temp dir for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("trustalloc-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Everything `file` holds (empty when it does not exist yet).
inline std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Runs a shell command; its exit code (-1: did not exit) and everything it printed.
struct Captured {
  int exit_code = -1;
  std::string output;
};
inline Captured run_capturing(const std::string& command) {
  Captured r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `trustalloc team run` on `scenario` and `domain`, with `extra` flags.
inline TeamRun run_team(const std::string& scenario, int domain, const std::string& name,
                        const std::string& extra = "") {
  const auto dir = scratch_dir(name);
  const auto summary = dir / "summary.json";
  const std::string command = std::string(TRUSTALLOC_BIN_DIR) + "/trustalloc team run --scenario " +
                              scenario + " --domain " + std::to_string(domain) + " --summary " +
                              summary.string() + " --timeout 120 " + extra + " 2>&1";
  TeamRun r;
  const Captured run = run_capturing(command);
  r.exit_code = run.exit_code;
  r.output = run.output;
  if (std::filesystem::exists(summary)) {
    std::ifstream in(summary);
    r.summary = nlohmann::json::parse(in);
  }
  return r;
}

/// A client example's run beside a team: its build, its own run, the team's.
struct ClientRun {
  Captured build;
  Captured client;
  TeamRun team;
};

/// Builds the CMake project `example` (a client in examples/, as docs/interop.md tells a newcomer
/// to) into a scratch directory named after `name`; then `trustalloc team run` on `scenario` and
/// `domain` (as run_team) and, meanwhile, the example's `binary -d DOMAIN args`. When the build
/// fails, nothing runs.
inline ClientRun run_client_example(const std::string& example, const std::string& binary,
                                    const std::string& scenario, int domain,
                                    const std::string& name, const std::string& args) {
  ClientRun r;
  const auto build = scratch_dir(name + "-client") / "build";
  r.build = run_capturing("cmake -S " + example + " -B " + build.string() +
                          " > /dev/null 2>&1 && cmake --build " + build.string() + " -j2 2>&1");
  if (r.build.exit_code != 0) return r;
  auto team =
      std::async(std::launch::async, [&] { return run_team(scenario, domain, name + "-team"); });
  r.client = run_capturing((build / binary).string() + " -d " + std::to_string(domain) + " " +
                           args + " 2>&1");
  r.team = team.get();
  return r;
}

/// Starts `args` (argv[0] a path) with stdout and stderr appended to `log`, stdin /dev/null.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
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

/// Stops and reaps the process `pid` names when it goes out of scope, if it still runs: a test
/// that fails half-way leaves no agent behind to talk into the next run on its domain. SIGTERM
/// first, for 10 s: a process that runs others (`trustalloc team up`) stops them on it, where
/// SIGKILL would leave them running on the domain. Then SIGKILL.
/// The test may kill, reap and respawn meanwhile (it holds `pid` by reference).
class ChildGuard {
 public:
  explicit ChildGuard(pid_t& pid) : pid_(pid) {}
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;
  ~ChildGuard() {
    if (pid_ <= 0 || waitpid(pid_, nullptr, WNOHANG) != 0) return;  // reaped already, or gone
    kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      usleep(100000);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t& pid_;
};

/// `trustalloc team up --scenario S --domain D --dir DIR/team`, its output in DIR/team-up.log;
/// returns once its coordinator logged "team assembled". A failure (the team exited, or did not
/// assemble in 60 s) says why, with the team's output; `pid` is set as soon as it is spawned, for
/// a ChildGuard.
inline ::testing::AssertionResult team_up(const std::string& bin, const std::string& scenario,
                                          int domain, const std::filesystem::path& dir,
                                          pid_t& pid) {
  pid = spawn({bin + "/trustalloc", "team", "up", "--scenario", scenario, "--domain",
               std::to_string(domain), "--dir", (dir / "team").string()},
              (dir / "team-up.log").string());
  if (pid <= 0) return ::testing::AssertionFailure() << "cannot spawn trustalloc team up";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_all(dir / "team" / "coordinator.log").find("team assembled") == std::string::npos) {
    if (waitpid(pid, nullptr, WNOHANG) != 0)
      return ::testing::AssertionFailure() << "the team exited: " << read_all(dir / "team-up.log");
    if (std::chrono::steady_clock::now() >= deadline)
      return ::testing::AssertionFailure()
             << "not assembled in 60 s: " << read_all(dir / "team-up.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return ::testing::AssertionSuccess();
}

// SIGKILL leaves the killed process's Fast DDS shared-memory files in /dev/shm (when a QoS file
// turns shared memory on; the project's does not); the helpers that find and remove them are
// shared with `trustalloc team run` (libs/launch).
using launch::remove_shared_memory_of;
using launch::shared_memory_files_of;

}  // namespace trustalloc::test
