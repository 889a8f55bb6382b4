#include "trustalloc/launch/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace trustalloc::launch {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
}  // namespace

fs::path own_directory() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

Child spawn(const std::string& name, const fs::path& binary, std::vector<std::string> args,
            const fs::path& log, bool append) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  args.insert(args.begin(), binary.string());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child c{name};
  const int rc = posix_spawnp(&c.pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error("cannot start " + binary.string() + ": " + std::strerror(rc));
  return c;
}

bool reap(Child& c, bool block) {
  if (c.exited) return true;
  const pid_t r = waitpid(c.pid, &c.status, block ? 0 : WNOHANG);
  if (r == c.pid) c.exited = true;
  return c.exited;
}

double cpu_seconds(const Child& c) {
  if (c.exited) return std::nan("");
  std::ifstream in("/proc/" + std::to_string(c.pid) + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the command name (which may hold spaces, hence the last ')'): state is field
  // 3, utime and stime fields 14 and 15, in clock ticks.
  const auto paren = stat.rfind(')');
  if (paren == std::string::npos) return std::nan("");
  std::istringstream fields(stat.substr(paren + 1));
  std::string skip;
  for (int field = 3; field <= 13; ++field) fields >> skip;
  unsigned long long utime = 0, stime = 0;
  if (!(fields >> utime >> stime)) return std::nan("");
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

long resident_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// The parent is field 4 of /proc/PID/stat, after the command name (which may hold spaces).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream fields(stat.substr(paren + 1));
    std::string state;
    long ppid = 0;
    if (fields >> state >> ppid && ppid == parent) out.push_back(std::stoi(name));
  }
  return out;
}

std::string command_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(in, name);
  return name;
}

// Each its stop signal (SIGTERM), a grace period, then SIGKILL for whoever is left.
void stop_all(std::vector<Child>& children) {
  for (auto& c : children) {
    if (!reap(c, false)) kill(c.pid, c.stop_signal);
  }
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  for (auto& c : children) {
    while (!reap(c, false) && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!c.exited) {
      std::cerr << "team: " << c.name << " did not stop; killing it\n";
      kill(c.pid, SIGKILL);
      reap(c, true);
    }
  }
}

}  // namespace trustalloc::launch
