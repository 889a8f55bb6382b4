// `trustalloc bench e2e` end to end on a small run: the allocation latency is taken at the
// assignee (the agents' receipts, `trust-agent --receipts`), one sample per measured task, beside
// the bench's own reader; the throughput run loses nothing. Not a speed test: the figures are
// only checked to be there and positive. Domains 145–147 (the bench uses three); secured, 80–83
// (a fourth: the secured round trip's).
#include "team_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace {

// The JSON `command` prints (its exit status must be 0).
nlohmann::json run_json(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (!pipe) return {};
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  EXPECT_EQ(pclose(pipe), 0) << output;
  return nlohmann::json::parse(output, nullptr, false);
}

TEST(BenchE2e, ASmallRunTimesTheAssignmentAtTheAssigneeAndLosesNothing) {
  const auto j = run_json(std::string(TRUSTALLOC_BIN_DIR) +
                          "/trustalloc bench e2e --agents 2 --samples 10 --throughput-tasks 50 "
                          "--domain 145 --json 2>/dev/null");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["agents"], 2);
  EXPECT_EQ(j["alloc_samples"], 10);
  EXPECT_EQ(j["rtt_samples"], 10);
  for (const char* key : {"rtt_p50_us", "alloc_p50_us", "alloc_p99_us", "alloc_observer_p50_us",
                          "alloc_observer_p99_us", "throughput_tasks_per_s"}) {
    ASSERT_TRUE(j[key].is_number()) << key;
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_LE(j["alloc_p50_us"].get<double>(), j["alloc_p99_us"].get<double>());
  EXPECT_EQ(j["tasks_lost"], 0);
}

// Secured: both halves, the secured one with the ping-pong secured as the team is, and the ratios.
TEST(BenchE2e, SecuredItTimesTheSecuredRoundTripBesideThePlainOne) {
  const auto j = run_json(std::string(TRUSTALLOC_BIN_DIR) +
                          "/trustalloc bench e2e --security --agents 2 --samples 10 "
                          "--throughput-tasks 50 --domain 80 --json 2>/dev/null");
  ASSERT_TRUE(j.is_object());
  EXPECT_FALSE(j["plain"].contains("rtt_secured_p50_us"));
  EXPECT_EQ(j["secure"]["rtt_secured_samples"], 10);
  EXPECT_EQ(j["secure"]["tasks_lost"], 0);
  for (const char* key : {"alloc_p50", "rtt_p50", "alloc_p50_transport_floor", "throughput"}) {
    ASSERT_TRUE(j["secure_over_plain"][key].is_number()) << key;
    EXPECT_GT(j["secure_over_plain"][key].get<double>(), 0.0) << key;
  }
}

}  // namespace
