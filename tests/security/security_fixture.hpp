#pragma once
// Helpers of the DDS Security tests: credentials made by `trustalloc security init` in a fresh
// temporary directory, child processes, files. Domains 193–199, one per test.

#include "bus_fixture.hpp"

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace trustalloc::test {

/// A fresh directory under the system's temporary directory, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// build/bin/<name>.
std::string binary(const std::string& name);

/// Runs `program args...` (no shell) with stdout+stderr into `log`; returns its exit status
/// (-1 when it did not exit normally).
int run(const std::string& program, const std::vector<std::string>& args, const std::string& log);

/// Starts `program args...` in the background, output into `log`.
pid_t start(const std::string& program, const std::vector<std::string>& args,
            const std::string& log);
/// SIGTERM (or `signal`) and wait; returns its exit status (-1 when killed by a signal).
int stop(pid_t pid, int signal = 15);
/// Waits for it to exit by itself; its exit status (-1 when killed by a signal).
int wait_for(pid_t pid);

/// `trustalloc security init --team config/scenarios/default.yaml --out DIR extra...`; fails the
/// test (ASSERT) when it does not succeed.
void make_credentials(const std::filesystem::path& dir, const std::vector<std::string>& extra = {});

/// The whole text of `file`.
std::string slurp(const std::filesystem::path& file);

/// A decision for the tests: task `id` to agent `to`, requirements (0.5, 0.5), sequence `id`.
Assignment make_assignment(std::uint64_t id, AgentIndex to);

/// Bus options of participant `name` secured with `credentials`.
dds::BusOptions secure_options(int domain, const std::string& name,
                               const std::filesystem::path& credentials);

}  // namespace trustalloc::test
