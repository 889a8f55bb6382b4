// dds::kTopics, the one table of topics, against what it describes: the IDL types and their
// keys, and a writer and a reader QoS profile for each topic.
#include "trustalloc/dds/topics.hpp"
#include "trustalloc/dds/bus.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The @key fields of `type` in the IDL text, comma-separated in their order; nullopt if no such
// struct.
std::optional<std::string> keys_of(const std::string& idl, const std::string& type) {
  const auto start = idl.find("struct " + type + " {");
  if (start == std::string::npos) return std::nullopt;
  const auto end = idl.find("};", start);
  const std::string body = idl.substr(start, end - start);
  static const std::regex key(R"(@key\s+[^;]*\s(\w+)\s*;)");
  std::string keys;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), key); it != std::sregex_iterator();
       ++it) {
    keys += (keys.empty() ? "" : ",") + (*it)[1].str();
  }
  return keys;
}

TEST(Topics, EveryRowNamesAnIdlTypeWithItsKeys) {
  const std::string idl = slurp(std::string(TRUSTALLOC_SOURCE_DIR) + "/idl/trustalloc.idl");
  ASSERT_FALSE(idl.empty());
  std::set<std::string> names;
  for (const auto& t : trustalloc::dds::kTopics) {
    EXPECT_TRUE(names.insert(t.name).second) << "two topics named " << t.name;
    EXPECT_EQ(std::string(t.name).rfind("trustalloc/", 0), 0u) << t.name;
    const auto keys = keys_of(idl, t.idl_type);
    ASSERT_TRUE(keys) << t.name << ": no struct " << t.idl_type << " in idl/trustalloc.idl";
    EXPECT_EQ(*keys, t.key) << t.name << " (" << t.idl_type << ")";
  }
}

TEST(Topics, EveryTopicHasAWriterAndAReaderQosProfile) {
  const std::string qos = slurp(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/qos/trustalloc.xml");
  ASSERT_FALSE(qos.empty());
  for (const auto& t : trustalloc::dds::kTopics) {
    const std::string profile = std::string(t.name).substr(std::string("trustalloc/").size());
    EXPECT_NE(qos.find("<data_writer profile_name=\"" + profile + "\""), std::string::npos)
        << profile;
    EXPECT_NE(qos.find("<data_reader profile_name=\"" + profile + "\""), std::string::npos)
        << profile;
  }
}

}  // namespace

TEST(Liveliness, LeasesGrowWithTheTeamAbove25Agents) {
  EXPECT_EQ(trustalloc::dds::liveliness_scale(4), 1.0);
  EXPECT_EQ(trustalloc::dds::liveliness_scale(25), 1.0);
  EXPECT_EQ(trustalloc::dds::liveliness_scale(50), 2.0);
  EXPECT_EQ(trustalloc::dds::liveliness_scale(100), 4.0);
}
