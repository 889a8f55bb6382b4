#include "cli_support.hpp"

#include <unistd.h>

#include <cstdio>

namespace trustalloc::cli {

Progress::Progress(std::string label) : label_(std::move(label)), enabled_(isatty(STDERR_FILENO)) {}

Progress::~Progress() {
  if (shown_) std::fputs("\n", stderr);
}

void Progress::update(int done, int total) {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%s %d/%d", label_.c_str(), done, total);
  std::fflush(stderr);
  shown_ = true;
}

std::string default_scenario(const std::string& file_name) {
  return std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/" + file_name;
}

}  // namespace trustalloc::cli
