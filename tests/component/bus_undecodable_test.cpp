// Bytes that do not decode as the topic's type: a peer (buggy, or hostile) whose writer has the
// right type name but sends whatever it likes. Fast CDR throws on such bytes, and the generated
// type support lets some of those exceptions out of take_next_sample() (F1 in
// tests/fuzz/README.md) or allocates what a length field asks for (F2). The bus must drop each
// one, report it as `undecodable` with its sender, and read on: a valid sample sent afterwards
// still arrives, and so do the samples of other writers.
//
// Private domains: 176–178, one per test.

#include "builders.hpp"
#include "bus_fixture.hpp"
#include "raw_bytes.hpp"

#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace trustalloc::test {
namespace {

/// A finding of the fuzzer, without its first byte (the harness's choice of type).
Bytes known_sample(const std::string& name) {
  std::ifstream in(source_path("tests/fuzz/regressions/fuzz_samples/" + name), std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.erase(bytes.begin());
  return bytes;
}

msg::TaskRequest task_request(std::uint64_t id) {
  msg::TaskRequest m;
  m.task_id(id);
  m.source_id("task-source");
  m.requirements({0.3, 0.6});
  return m;
}

// F1: an encapsulation header Fast CDR does not know (BadParamException), and a sample cut short;
// then a valid sample from the same writer.
TEST(BusUndecodable, SamplesWithABadEncapsulationAreDroppedAndTheReaderReadsOn) {
  Inbox<TaskRequest> delivered;
  RejectionLog rejections;
  RawBytesWriter raw(176, dds::Topic::TaskRequests, "trustalloc::msg::TaskRequest", true);
  dds::Bus bus(default_team(), bus_options(176, "victim"), rejections.rejection_handler());
  subscribe(bus, delivered);
  ASSERT_TRUE(eventually(
      [&] { return raw.matched() && bus.matched_writers(dds::Topic::TaskRequests) >= 1; }));

  const auto bad = known_sample("F1-bad-encapsulation-TaskRequest.cdr");
  Bytes truncated = encoded<msg::TaskRequestPubSubType>(task_request(8));
  truncated.resize(truncated.size() - 9);  // ends inside the requirements
  for (const Bytes& sample : {bad, truncated, bad}) {
    ASSERT_TRUE(raw.write(sample));
    const auto r = rejections.pop();
    ASSERT_TRUE(r.has_value()) << "no rejection within 5 s";
    EXPECT_EQ(r->why, Rejection::Undecodable);
    EXPECT_EQ(r->topic, dds::Topic::TaskRequests);
    EXPECT_EQ(r->sender, raw.guid());
  }
  ASSERT_TRUE(raw.write(encoded<msg::TaskRequestPubSubType>(task_request(9))));
  const auto got = delivered.pop();
  ASSERT_TRUE(got.has_value()) << "the reader stopped delivering after undecodable samples";
  EXPECT_EQ(got->task_id, 9u);
  EXPECT_EQ(delivered.size(), 0u);
  EXPECT_EQ(rejections.size(), 0u);
}

// F2: a sequence length of 0xffffffff in 49 bytes. Rejected without allocating what it asks for
// (before the fix: std::bad_alloc out of take_next_sample, or 1.3 GB for 0x01000000).
TEST(BusUndecodable, ASequenceLengthPastTheEndOfTheSampleIsDropped) {
  Inbox<negotiation::Call> delivered;
  RejectionLog rejections;
  RawBytesWriter raw(177, dds::Topic::NegotiationCalls, "trustalloc::msg::NegotiationCall", false);
  dds::Bus bus(default_team(), bus_options(177, "victim"), rejections.rejection_handler());
  subscribe(bus, delivered);
  ASSERT_TRUE(eventually(
      [&] { return raw.matched() && bus.matched_writers(dds::Topic::NegotiationCalls) >= 1; }));

  Bytes huge = known_sample("F2-huge-parties-NegotiationCall.cdr");
  ASSERT_TRUE(raw.write(huge));
  auto r = rejections.pop();
  ASSERT_TRUE(r.has_value()) << "no rejection within 5 s";
  EXPECT_EQ(r->why, Rejection::Undecodable);
  EXPECT_EQ(r->sender, raw.guid());
  // The same with a length that fits in memory but not in the sample.
  huge[huge.size() - 1] = 0x01;
  huge[huge.size() - 2] = huge[huge.size() - 3] = huge[huge.size() - 4] = 0x00;
  ASSERT_TRUE(raw.write(huge));
  r = rejections.pop();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->why, Rejection::Undecodable);

  msg::NegotiationCall valid;
  valid.task_id(41);
  valid.round(1);
  valid.requirements({0.5, 0.5});
  valid.parties({"arm", "rover"});
  ASSERT_TRUE(raw.write(encoded<msg::NegotiationCallPubSubType>(valid)));
  const auto got = delivered.pop();
  ASSERT_TRUE(got.has_value()) << "the reader stopped delivering";
  EXPECT_EQ(got->parties, (std::vector<AgentIndex>{2, 3}));
  EXPECT_EQ(rejections.size(), 0u);
}

}  // namespace
}  // namespace trustalloc::test
