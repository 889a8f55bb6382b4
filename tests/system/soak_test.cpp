// `trustalloc bench soak`, short: one minute of an open-ended team fed by the Fast DDS task-source
// and the Cyclone DDS client at once (examples/cyclone_client, built by the bench), every
// process's memory sampled every 5 s. The hour-long run is the lead's (docs/benchmarks.md).
#include "team_process.hpp"

#include <gtest/gtest.h>

namespace {

const std::string kBin = TRUSTALLOC_BIN_DIR;
constexpr int kDomain = 232;

}  // namespace

TEST(Soak, AMinuteFromTwoSourcesLosesNothingAndDoublesNothing) {
  const auto dir = trustalloc::test::scratch_dir("soak");
  const auto run = trustalloc::test::run_capturing(
      kBin + "/trustalloc bench soak --minutes 1 --rate 20 --sample-seconds 5 --json --domain " +
      std::to_string(kDomain) + " --dir " + dir.string() + " 2>" + (dir / "stderr").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto r = nlohmann::json::parse(run.output);
  EXPECT_EQ(r["tasks_submitted"], 1200);
  EXPECT_EQ(r["tasks_completed"], 1200);
  EXPECT_EQ(r["tasks_lost"], 0);
  EXPECT_EQ(r["tasks_duplicated"], 0);
  EXPECT_EQ(r["rejected"], 0);
  EXPECT_EQ(r["sources"]["task-source"]["exit"], 0);
  EXPECT_EQ(r["sources"]["cyclone-client"]["exit"], 0);
  // Every process of the team and both sources sampled, in the second half too.
  for (const char* p :
       {"coordinator", "alice", "bob", "arm", "rover", "task-source", "cyclone-client"}) {
    ASSERT_TRUE(r["processes"].contains(p)) << p << ": " << r["processes"];
    EXPECT_TRUE(r["processes"][p].contains("growth")) << p;
    EXPECT_GE(r["processes"][p]["rss_kb"].size(), 6u) << p;
  }
}
