// What a process that sniffs the loopback sees of a secured team: the same run of task requests
// whose ids spell a marker, over UDP between two processes, captured with tcpdump on the
// domain's own ports. Without security the marker is in the capture (so the test can fail);
// with security it is not. Domain 197.
#include "security_fixture.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace trustalloc {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr int kDomain = 197;
// Task ids whose little-endian bytes are [k, 'Q','Z','X','J','V','K', 0].
constexpr std::uint64_t kMarkerTask = (std::uint64_t{'Q'} << 8) | (std::uint64_t{'Z'} << 16) |
                                      (std::uint64_t{'X'} << 24) | (std::uint64_t{'J'} << 32) |
                                      (std::uint64_t{'V'} << 40) | (std::uint64_t{'K'} << 48);
const std::string kMarker = "QZXJVK";

// The UDP ports of a domain: 7400 + 250 × domain, then up to 250 more (RTPS port mapping).
std::string port_range(int domain) {
  const int base = 7400 + 250 * domain;
  return std::to_string(base) + "-" + std::to_string(base + 249);
}

struct CaptureRun {
  int received = 0;     // marker tasks the reader heard
  std::string capture;  // the bytes tcpdump wrote
  std::string log;      // for failure messages
};

// One run: tcpdump on lo, a reader here, `trustalloc rogue` publishing marker tasks in a child.
CaptureRun capture_run(const fs::path& dir, const std::string& name, dds::BusOptions reader_options,
                       const std::vector<std::string>& rogue_args) {
  CaptureRun r;
  const fs::path pcap = dir / (name + ".pcap");
  const std::string tcpdump_log = (dir / (name + ".tcpdump.log")).string();
  const pid_t tcpdump =
      start("tcpdump",
            {"-i", "lo", "-U", "-n", "-w", pcap.string(), "udp", "portrange", port_range(kDomain)},
            tcpdump_log);
  if (tcpdump <= 0 ||
      !eventually([&] { return slurp(tcpdump_log).find("listening on") != std::string::npos; },
                  std::chrono::seconds(10))) {
    r.log = "tcpdump did not start: " + slurp(tcpdump_log);
    if (tcpdump > 0) stop(tcpdump);
    return r;
  }
  std::atomic<int> received{0};
  {
    reader_options.transport = dds::Transport::Udp;
    dds::Bus reader(default_team(), reader_options, nullptr);
    reader.on_task_request([&](const TaskRequest& t) {
      if ((t.task_id & ~std::uint64_t{0xff}) == kMarkerTask) ++received;
    });
    std::vector<std::string> args = {"rogue",
                                     "--scenario",
                                     source_path("config/scenarios/default.yaml"),
                                     "--domain",
                                     std::to_string(kDomain),
                                     "--transport",
                                     "udp",
                                     "--first-task",
                                     std::to_string(kMarkerTask),
                                     "--seconds",
                                     "4",
                                     "--json"};
    args.insert(args.end(), rogue_args.begin(), rogue_args.end());
    const std::string rogue_log = (dir / (name + ".rogue.log")).string();
    const int rc = run(binary("trustalloc"), args, rogue_log);
    r.log = "rogue exit " + std::to_string(rc) + ": " + slurp(rogue_log).substr(0, 3000);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  stop(tcpdump, SIGINT);
  r.received = received.load();
  r.capture = slurp(pcap);
  return r;
}

TEST(SecureCapture, TheLoopbackTrafficOfASecuredRunHoldsNoPlaintextTaskId) {
  TempDir dir("trustalloc-secure-capture");
  make_credentials(dir.path() / "team");
  ASSERT_FALSE(HasFatalFailure());

  dds::BusOptions plain_reader = bus_options(kDomain, "reader");
  const CaptureRun plain = capture_run(dir.path(), "plain", plain_reader, {"--no-credentials"});
  ASSERT_GT(plain.received, 0) << plain.log;
  ASSERT_GT(plain.capture.size(), 24u) << plain.log;
  EXPECT_NE(plain.capture.find(kMarker), std::string::npos)
      << "the plain run's capture must show the task ids (else this test proves nothing)";

  const fs::path credentials = dir.path() / "team";
  const CaptureRun secure =
      capture_run(dir.path(), "secure", secure_options(kDomain, "coordinator-standby", credentials),
                  {"--as", "coordinator", "--credentials", credentials.string()});
  ASSERT_GT(secure.received, 0) << secure.log;  // the tasks did travel, encrypted
  ASSERT_GT(secure.capture.size(), plain.capture.size() / 4) << secure.log;
  EXPECT_EQ(secure.capture.find(kMarker), std::string::npos)
      << "a task id in plaintext on the wire";
  RecordProperty("plain_capture_bytes", std::to_string(plain.capture.size()));
  RecordProperty("secure_capture_bytes", std::to_string(secure.capture.size()));
}

}  // namespace
}  // namespace trustalloc
