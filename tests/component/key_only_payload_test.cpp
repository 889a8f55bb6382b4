// An unregistration or disposal sent without a key hash carries the serialized key alone (what
// Cyclone DDS sends a reader that does not ask for key hashes, as Fast DDS readers do not). Fast
// DDS finds its instance by deserializing that payload as a whole sample and taking the key of
// what it got. The project's type support (dds::detail::Guarded) must leave the key members
// there, or every such unregistration lands on one wrong instance and the reader keeps the real
// instances for good: an open-ended coordinator fed by a Cyclone client grew by an instance per
// task, and would refuse tasks at the reader's max_instances.

#include "guarded_type.hpp"
#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace trustalloc::test {
namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// A sample of each keyed type with its key and some other member set.
void fill(msg::TaskRequest& m) {
  m.task_id(4'000'123);
  m.source_id("cyclone-client");
  m.requirements({0.25, 0.5});
}
void fill(msg::TaskAnnouncement& m) {
  m.task_id(77);
  m.requirements({0.5});
}
void fill(msg::Preference& m) {
  m.task_id(91);
  m.agent_id("rover");
}
void fill(msg::AgentStatus& m) {
  m.agent_id("alice");
}
void fill(msg::CoordinatorStatus& m) {
  m.coordinator_id("coordinator-standby");
  m.tasks_completed(12);
}
void fill(msg::BeliefUpdate& m) {
  m.agent_id("bob");
}
void fill(msg::TeamDescription& m) {
  m.coordinator_id("coordinator");
  m.dimensions(2);
}

// The key-only payload of `m`: encapsulation, then its key members (XCDR1, little endian).
template <typename Msg>
SerializedPayload_t key_payload(const Msg& m) {
  SerializedPayload_t payload(512);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.max_size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  m.serializeKey(cdr);
  payload.length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
  return payload;
}

template <typename PubSub>
class KeyOnlyPayload : public ::testing::Test {};

using Keyed = ::testing::Types<msg::TaskRequestPubSubType, msg::TaskAnnouncementPubSubType,
                               msg::PreferencePubSubType, msg::AgentStatusPubSubType,
                               msg::CoordinatorStatusPubSubType, msg::BeliefUpdatePubSubType,
                               msg::TeamDescriptionPubSubType>;
TYPED_TEST_SUITE(KeyOnlyPayload, Keyed);

TYPED_TEST(KeyOnlyPayload, FindsTheInstanceOfTheSampleItIsTheKeyOf) {
  using Msg = typename TypeParam::type;
  dds::detail::Guarded<TypeParam> type;
  ASSERT_TRUE(type.m_isGetKeyDefined);
  Msg sample;
  fill(sample);
  InstanceHandle_t expected;
  ASSERT_TRUE(type.getKey(&sample, &expected, false));

  SerializedPayload_t payload = key_payload(sample);
  Msg stale;  // the reader's key object: it holds whatever it decoded last
  type.deserialize(&payload, &stale);
  dds::detail::take_undecodable_mark();
  InstanceHandle_t found;
  ASSERT_TRUE(type.getKey(&stale, &found, false));
  EXPECT_EQ(found, expected);
}

TEST(KeyOnlyPayload, OfAnotherTaskFindsThatTasksInstance) {
  dds::detail::Guarded<msg::TaskRequestPubSubType> type;
  msg::TaskRequest a, b;
  fill(a);
  fill(b);
  b.task_id(a.task_id() + 1);
  InstanceHandle_t of_a, of_b, found;
  ASSERT_TRUE(type.getKey(&a, &of_a, false));
  ASSERT_TRUE(type.getKey(&b, &of_b, false));
  ASSERT_NE(of_a, of_b);
  SerializedPayload_t payload = key_payload(b);
  msg::TaskRequest key_object = a;  // left holding the last sample decoded
  EXPECT_FALSE(type.deserialize(&payload, &key_object)) << "a key alone is not a whole sample";
  EXPECT_TRUE(dds::detail::take_undecodable_mark()) << "and is dropped if taken as one";
  ASSERT_TRUE(type.getKey(&key_object, &found, false));
  EXPECT_EQ(found, of_b);
}

// A key-only payload of at most 16 bytes is the instance handle a Fast DDS 2.9.1 reader gives
// the change, as it is (MessageReceiver::proc_Submsg_Data). A task's sample must be on that
// instance too, or a Cyclone client's unregistration never reaches the task's instance.
template <typename Msg, typename PubSub>
void expect_handle_is_key_payload() {
  dds::detail::Guarded<PubSub> type;
  Msg sample;
  fill(sample);
  const SerializedPayload_t payload = key_payload(sample);
  ASSERT_LE(payload.length, 16u);
  InstanceHandle_t as_received;
  std::memcpy(as_received.value, payload.data, payload.length);
  InstanceHandle_t handle;
  ASSERT_TRUE(type.getKey(&sample, &handle, false));
  EXPECT_EQ(handle, as_received);
}

TEST(KeyOnlyPayload, OfATaskIsTheInstanceHandleOfItsSamples) {
  expect_handle_is_key_payload<msg::TaskRequest, msg::TaskRequestPubSubType>();
  expect_handle_is_key_payload<msg::TaskAnnouncement, msg::TaskAnnouncementPubSubType>();
}

TEST(KeyOnlyPayload, OfAStringKeyKeepsTheHashOfTheGeneratedTypeSupport) {
  dds::detail::Guarded<msg::AgentStatusPubSubType> guarded;
  msg::AgentStatusPubSubType generated;
  msg::AgentStatus sample;
  fill(sample);
  InstanceHandle_t a, b;
  ASSERT_TRUE(guarded.getKey(&sample, &a, false));
  ASSERT_TRUE(generated.getKey(&sample, &b, false));
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace trustalloc::test
