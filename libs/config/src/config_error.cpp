#include "trustalloc/config/config_error.hpp"

namespace trustalloc::config {
namespace {

std::string compose(const std::string& file, int line, int column, const std::string& key,
                    const std::string& expected, const std::string& got) {
  std::string m = file;
  if (line > 0) m += ":" + std::to_string(line) + ":" + std::to_string(column);
  m += ": ";
  if (!key.empty()) m += key + ": ";
  m += "expected " + expected;
  if (!got.empty()) m += ", got " + got;
  return m;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key,
                         std::string expected, std::string got)
    : std::runtime_error(compose(file, line, column, key, expected, got)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      expected_(std::move(expected)) {}

}  // namespace trustalloc::config
