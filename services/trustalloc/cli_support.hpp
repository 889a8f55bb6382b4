#pragma once
/// Small helpers shared by the subcommands: progress on a terminal, percentiles, default files.

#include <string>
#include <vector>

namespace trustalloc::cli {

/// Prints "label done/total" on stderr, overwriting itself, only when stderr is a terminal.
class Progress {
 public:
  /// `label` prefixes every line.
  explicit Progress(std::string label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Reports `done` of `total`.
  void update(int done, int total);

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
};

/// The q-quantile of `v` (nearest rank; 0 when empty).
double percentile(std::vector<double> v, double q);

/// The default scenario for a command, resolved against the source tree the binary came from.
std::string default_scenario(const std::string& file_name);

}  // namespace trustalloc::cli
