// Fast DDS's own log entries (security errors, resource warnings) go to standard error once a
// bus exists: standard output carries a command's result (`bench e2e --json`).
//
// Private domain: 206.

#include "bus_fixture.hpp"

#include <gtest/gtest.h>
#include <fastdds/dds/log/Log.hpp>

#include <string>

namespace trustalloc::test {
namespace {

TEST(BusLogging, FastDdsErrorsGoToStandardErrorNotStandardOutput) {
  RejectionLog rejections;
  dds::Bus bus(default_team(), bus_options(206, "logging"), rejections.rejection_handler());
  using eprosima::fastdds::dds::Log;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  Log::QueueLog("a trustalloc test entry", Log::Context{__FILE__, __LINE__, __func__, "TEST"},
                Log::Kind::Error);
  Log::Flush();
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out.find("a trustalloc test entry"), std::string::npos) << out;
  EXPECT_NE(err.find("a trustalloc test entry"), std::string::npos) << err;
}

}  // namespace
}  // namespace trustalloc::test
