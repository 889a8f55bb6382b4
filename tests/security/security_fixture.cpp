#include "security_fixture.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>

extern char** environ;

namespace trustalloc::test {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& name) {
  std::random_device rd;
  path_ = fs::temp_directory_path() /
          (name + "-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  // Kept when the test failed, with its logs, for whoever looks into it.
  if (::testing::Test::HasFailure()) {
    std::cerr << "kept " << path_.string() << " (the test failed)\n";
    return;
  }
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string binary(const std::string& name) {
  return std::string(TRUSTALLOC_BIN_DIR) + "/" + name;
}

pid_t start(const std::string& program, const std::vector<std::string>& args,
            const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> all = args;
  all.insert(all.begin(), program);
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int wait_for(pid_t pid) {
  int status = 0;
  if (pid <= 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int stop(pid_t pid, int signal) {
  if (pid <= 0) return -1;
  kill(pid, signal);
  return wait_for(pid);
}

int run(const std::string& program, const std::vector<std::string>& args, const std::string& log) {
  return wait_for(start(program, args, log));
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void make_credentials(const fs::path& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"security", "init",
                                   "--team",   source_path("config/scenarios/default.yaml"),
                                   "--out",    dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::string log = dir.string() + ".init.log";
  const int rc = run(binary("trustalloc"), args, log);
  ASSERT_EQ(rc, 0) << slurp(log);
}

dds::BusOptions secure_options(int domain, const std::string& name, const fs::path& credentials) {
  dds::BusOptions o = bus_options(domain, name);
  o.security.credentials = credentials.string();
  return o;
}

Assignment make_assignment(std::uint64_t id, AgentIndex to) {
  Assignment a;
  a.task_id = id;
  a.assignee = to;
  a.requirements = Vector::Constant(2, 0.5);
  a.sequence_number = id;
  return a;
}

}  // namespace trustalloc::test
