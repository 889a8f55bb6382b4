#include "trustalloc/config/yaml_node.hpp"

#include <cmath>
#include <sstream>

namespace trustalloc::config {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range_text(double min, double max) {
  if (min <= -1e299 && max >= 1e299) return "";
  if (max >= 1e299) return " ≥ " + format_number(min);
  if (min <= -1e299) return " ≤ " + format_number(max);
  return " in [" + format_number(min) + ", " + format_number(max) + "]";
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined()) {
    const YAML::Mark mark = node_.Mark();
    if (mark.line >= 0) {
      line_ = mark.line + 1;
      column_ = mark.column + 1;
    }
  }
}

YamlNode YamlNode::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) {
      throw ConfigError(file, 1, 1, "", "a YAML map", "an empty document");
    }
    return YamlNode(root, file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, e.mark.line + 1, e.mark.column + 1, "", "valid YAML", e.msg);
  }
}

std::string YamlNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlNode::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size()) + " items";
  return "'" + node_.Scalar() + "'";
}

void YamlNode::fail(const std::string& expected, const std::string& got) const {
  throw ConfigError(file_, line_, column_, path_.empty() ? "(top level)" : path_, expected,
                    got.empty() ? describe() : got);
}

const YamlNode& YamlNode::expect_map() const {
  if (!node_.IsMap()) fail("a map");
  return *this;
}

YamlNode YamlNode::required(const std::string& key, const std::string& expected) const {
  expect_map();
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) {
    throw ConfigError(file_, line_, column_, child_path(key), expected,
                      "nothing (the key is missing)");
  }
  return YamlNode(child, file_, child_path(key));
}

std::optional<YamlNode> YamlNode::optional(const std::string& key) const {
  expect_map();
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return YamlNode(child, file_, child_path(key));
}

void YamlNode::allow_only(std::initializer_list<const char*> keys) const {
  expect_map();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool known = false;
    std::string list;
    for (const char* k : keys) {
      known = known || key == k;
      list += list.empty() ? k : std::string(", ") + k;
    }
    if (!known) {
      YamlNode at(it->first, file_, child_path(key));
      throw ConfigError(file_, at.line_, at.column_, child_path(key), "one of the keys " + list,
                        "unknown key '" + key + "'");
    }
  }
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) fail("a list");
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  expect_map();
  std::vector<std::pair<std::string, YamlNode>> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    out.emplace_back(key, YamlNode(it->second, file_, child_path(key)));
  }
  return out;
}

double YamlNode::number(double min, double max) const {
  const std::string expected = "a finite number" + range_text(min, max);
  if (!node_.IsScalar()) fail(expected);
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail(expected);
  }
  if (!std::isfinite(v)) fail(expected);
  if (v < min || v > max) fail(expected);
  return v;
}

long YamlNode::integer(long min, long max) const {
  const std::string expected =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!node_.IsScalar()) fail(expected);
  long v = 0;
  try {
    v = node_.as<long>();
  } catch (const YAML::Exception&) {
    fail(expected);
  }
  if (v < min || v > max) fail(expected);
  return v;
}

std::string YamlNode::text() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) fail("a non-empty string");
  return node_.Scalar();
}

std::string YamlNode::choice(std::initializer_list<const char*> choices) const {
  std::string list;
  for (const char* c : choices) list += list.empty() ? c : std::string(" | ") + c;
  if (!node_.IsScalar()) fail("one of " + list);
  const std::string v = node_.Scalar();
  for (const char* c : choices) {
    if (v == c) return v;
  }
  fail("one of " + list);
}

bool YamlNode::boolean() const {
  if (!node_.IsScalar()) fail("true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("true or false");
  }
}

Vector YamlNode::vector(int size, double min, double max, bool allow_scalar) const {
  const std::string expected = "a list of " + std::to_string(size) + " finite numbers" +
                               range_text(min, max) + (allow_scalar ? " (or one number)" : "");
  if (allow_scalar && node_.IsScalar()) return Vector::Constant(size, number(min, max));
  if (!node_.IsSequence() || static_cast<int>(node_.size()) != size) fail(expected);
  Vector v(size);
  const auto list = items();
  for (int i = 0; i < size; ++i) v[i] = list[i].number(min, max);
  return v;
}

}  // namespace trustalloc::config
