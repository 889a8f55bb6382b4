// The `security:` map of a scenario: where the team's DDS Security credentials are
// (docs/security.md, docs/scenarios.md).
#include "parsers.hpp"

#include <filesystem>

namespace trustalloc::config::detail {

SecuritySpec parse_security(const YamlNode& node, const std::string& base_dir) {
  node.expect_map();
  node.allow_only({"credentials"});
  SecuritySpec spec;
  const YamlNode dir =
      node.required("credentials", "the directory `trustalloc security init` wrote");
  std::filesystem::path path(dir.text());
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  spec.credentials = path.lexically_normal().string();
  return spec;
}

}  // namespace trustalloc::config::detail
