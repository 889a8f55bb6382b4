#pragma once
/// A YAML node that knows its file and key path, so every check can fail with a ConfigError
/// that points at the offending text. Used by every loader in libs/config.

#include "trustalloc/config/config_error.hpp"
#include "trustalloc/core/types.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace trustalloc::config {

/// A checked view of one YAML node.
class YamlNode {
 public:
  /// The document root of `file`.
  YamlNode(YAML::Node node, std::string file, std::string path = {});

  /// Parses `text`; a syntax error becomes a ConfigError at its line and column.
  static YamlNode parse(const std::string& text, const std::string& file);

  /// The child `key` of this map; missing → ConfigError at this map, naming the key.
  YamlNode required(const std::string& key, const std::string& expected) const;
  /// The child `key` when present (and not null).
  std::optional<YamlNode> optional(const std::string& key) const;
  /// Every key of this map must be in `keys`; otherwise ConfigError at the unknown key.
  void allow_only(std::initializer_list<const char*> keys) const;

  /// This node as a map (ConfigError otherwise).
  const YamlNode& expect_map() const;
  /// This node's items as a list.
  std::vector<YamlNode> items() const;
  /// This map's (key, value) pairs in file order.
  std::vector<std::pair<std::string, YamlNode>> entries() const;

  /// A finite number in [min, max].
  double number(double min = -1e300, double max = 1e300) const;
  /// An integer in [min, max].
  long integer(long min, long max) const;
  /// A non-empty string.
  std::string text() const;
  /// One of `choices`.
  std::string choice(std::initializer_list<const char*> choices) const;
  /// A boolean.
  bool boolean() const;
  /// A list of exactly `size` finite numbers in [min, max]; a scalar is repeated when
  /// `allow_scalar`.
  Vector vector(int size, double min, double max, bool allow_scalar = false) const;

  /// Throws a ConfigError at this node.
  [[noreturn]] void fail(const std::string& expected, const std::string& got = {}) const;

  const std::string& path() const { return path_; }  ///< dotted key path
  const std::string& file() const { return file_; }  ///< file name for messages
  const YAML::Node& raw() const { return node_; }    ///< the underlying node

 private:
  std::string describe() const;
  std::string child_path(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_ = 0;
  int column_ = 0;
};

}  // namespace trustalloc::config
