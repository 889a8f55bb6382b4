// `trustalloc bench e2e` end to end on a small run: the allocation latency is taken at the
// assignee (the agents' receipts, `trust-agent --receipts`), one sample per measured task, beside
// the bench's own reader; the throughput run loses nothing. Not a speed test: the figures are
// only checked to be there and positive. Domains 145–147 (the bench uses three).
#include "team_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace {

TEST(BenchE2e, ASmallRunTimesTheAssignmentAtTheAssigneeAndLosesNothing) {
  const std::string command =
      std::string(TRUSTALLOC_BIN_DIR) +
      "/trustalloc bench e2e --agents 2 --samples 10 --throughput-tasks 50 --domain 145 "
      "--json 2>/dev/null";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  ASSERT_EQ(pclose(pipe), 0) << output;
  const auto j = nlohmann::json::parse(output);
  EXPECT_EQ(j["agents"], 2);
  EXPECT_EQ(j["alloc_samples"], 10);
  EXPECT_EQ(j["rtt_samples"], 10);
  for (const char* key : {"rtt_p50_us", "alloc_p50_us", "alloc_p99_us", "alloc_observer_p50_us",
                          "alloc_observer_p99_us", "throughput_tasks_per_s"}) {
    ASSERT_TRUE(j[key].is_number()) << key << " in " << output;
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_LE(j["alloc_p50_us"].get<double>(), j["alloc_p99_us"].get<double>());
  EXPECT_EQ(j["tasks_lost"], 0);
}

}  // namespace
