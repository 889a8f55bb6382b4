#pragma once
/// A configuration error that says where it is and what was expected.

#include <stdexcept>
#include <string>

namespace trustalloc::config {

/// Bad configuration: thrown at start-up, never in operation. what() reads
/// "FILE:LINE:COLUMN: KEY: expected EXPECTED" followed by ", got GOT" when known.
class ConfigError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based; 0 when unknown.
  ConfigError(std::string file, int line, int column, std::string key, std::string expected,
              std::string got = {});

  const std::string& file() const { return file_; }  ///< the file
  int line() const { return line_; }                 ///< 1-based line
  int column() const { return column_; }             ///< 1-based column
  const std::string& key() const { return key_; }    ///< dotted key path, e.g. agents[1].kind
  const std::string& expected() const { return expected_; }  ///< what would have been valid

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string expected_;
};

}  // namespace trustalloc::config
