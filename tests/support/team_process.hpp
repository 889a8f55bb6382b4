#pragma once
// Runs `trustalloc team run` as a process and reads back its summary.

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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

/// `trustalloc team run` on `scenario` and `domain`, with `extra` flags.
inline TeamRun run_team(const std::string& scenario, int domain, const std::string& name,
                        const std::string& extra = "") {
  const auto dir = scratch_dir(name);
  const auto summary = dir / "summary.json";
  const std::string command = std::string(TRUSTALLOC_BIN_DIR) + "/trustalloc team run --scenario " +
                              scenario + " --domain " + std::to_string(domain) + " --summary " +
                              summary.string() + " --timeout 120 " + extra + " 2>&1";
  TeamRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (std::filesystem::exists(summary)) {
    std::ifstream in(summary);
    r.summary = nlohmann::json::parse(in);
  }
  return r;
}

}  // namespace trustalloc::test
