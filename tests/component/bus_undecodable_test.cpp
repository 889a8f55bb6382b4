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

#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdds = eprosima::fastdds::dds;

namespace trustalloc::test {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using Bytes = std::vector<std::uint8_t>;

/// A type support that writes the bytes it is given as the serialized payload (encapsulation
/// header included), under another type's name and keyed like it, so that it matches its readers.
class RawBytesType : public fdds::TopicDataType {
 public:
  RawBytesType(const std::string& name, bool keyed) {
    setName(name.c_str());
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = keyed;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<const Bytes*>(data)->size());
    return [size] { return size; };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    if (!m_isGetKeyDefined) return false;
    *handle = eprosima::fastrtps::rtps::InstanceHandle_t{};
    handle->value[0] = 1;  // every raw sample is one instance
    return true;
  }
};

/// One participant with one raw writer on a bus topic.
class RawBytesWriter {
 public:
  RawBytesWriter(int domain, dds::Topic topic, const std::string& type_name, bool keyed) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(qos_file()) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load " + qos_file());
    }
    participant_ = factory->create_participant_with_profile(domain, "trustalloc.participant");
    if (!participant_) throw std::runtime_error("cannot create the raw participant");
    fdds::TypeSupport type(new RawBytesType(type_name, keyed));
    type.register_type(participant_);
    const std::string name = dds::topic_name(topic);
    auto* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
    auto* publisher = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (!t || !publisher) throw std::runtime_error("cannot create the raw topic/publisher");
    writer_ = publisher->create_datawriter_with_profile(t, name.substr(name.find('/') + 1));
    if (!writer_) throw std::runtime_error("cannot create the raw writer");
  }
  ~RawBytesWriter() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawBytesWriter(const RawBytesWriter&) = delete;
  RawBytesWriter& operator=(const RawBytesWriter&) = delete;

  bool write(Bytes bytes) { return writer_->write(&bytes); }
  bool matched() const {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count >= 1;
  }
  std::string guid() const { return to_text(writer_->guid()); }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
};

/// A finding of the fuzzer, without its first byte (the harness's choice of type).
Bytes known_sample(const std::string& name) {
  std::ifstream in(source_path("tests/fuzz/regressions/fuzz_samples/" + name), std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.erase(bytes.begin());
  return bytes;
}

/// The CDR bytes of a generated sample, as its own type support writes them.
template <typename PubSub, typename Msg>
Bytes encoded(Msg sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) throw std::runtime_error("cannot serialize");
  return Bytes(payload.data, payload.data + payload.length);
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
