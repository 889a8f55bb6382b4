#pragma once
/// Result files (a summary, a plot), written whole or not at all.

#include <string>

namespace trustalloc::report {

/// Writes `text` to `path` atomically (a temporary file renamed into place); throws
/// std::runtime_error naming the path on failure.
void write_file(const std::string& path, const std::string& text);

}  // namespace trustalloc::report
