#pragma once
/// Small helpers shared by the subcommands: progress on a terminal, default files, a bench's
/// options and its result printed.

#include <iostream>
#include <string>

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

/// The default scenario for a command, resolved against the source tree the binary came from.
std::string default_scenario(const std::string& file_name);

/// The options of a libs/bench function (a bench, `rogue`, `team status`) as its subcommand
/// fills them, and `--json`.
template <typename Options>
struct BenchCommand {
  Options bench;
  bool json = false;
};

/// Prints `result` as one JSON object when `json`, else as `text()`.
template <typename Json, typename Text>
void print_result(const Json& result, bool json, Text&& text) {
  if (json) {
    std::cout << result.dump(2) << "\n";
  } else {
    std::cout << text();
  }
}

}  // namespace trustalloc::cli
