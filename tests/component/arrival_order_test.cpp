// The bus hands a reader's samples on in the order they came (dds::detail::take_each). Fast DDS
// 2.9 takes a keyed reader's samples instance by instance, in the order of the instance handles:
// a coordinator that fell a few task requests behind decided them out of order, and so made
// other assignments than the simulator would.

#include "guarded_type.hpp"
#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

namespace trustalloc::test {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SequenceNumber_t;
using eprosima::fastrtps::rtps::Time_t;

constexpr int kDomain = 210;

fdds::SampleInfo info(std::uint8_t writer, std::int32_t sequence, std::int32_t received_ms) {
  fdds::SampleInfo i;
  GUID_t guid;
  guid.guidPrefix.value[0] = writer;
  i.sample_identity.writer_guid(guid);
  i.sample_identity.sequence_number(SequenceNumber_t(0, static_cast<std::uint32_t>(sequence)));
  i.reception_timestamp = Time_t(0, static_cast<std::uint32_t>(received_ms) * 1'000'000u);
  return i;
}

TEST(ArrivalOrder, KeepsEachWritersSequenceAndInterleavesWritersByReception) {
  // As a keyed reader takes them: by instance, whatever the order they came in. Writer 1's
  // sample 2 is a repair, received after its sample 3.
  const std::vector<fdds::SampleInfo> taken{info(1, 3, 3), info(2, 2, 4), info(1, 1, 1),
                                            info(2, 1, 2), info(1, 2, 5)};
  const std::vector<std::size_t> expected{2, 3, 1, 4, 0};  // 1:1, 2:1, 2:2, 1:2, 1:3
  EXPECT_EQ(dds::detail::arrival_order(taken), expected);
}

TEST(ArrivalOrder, OfNothingOrOneSampleIsTrivial) {
  EXPECT_TRUE(dds::detail::arrival_order({}).empty());
  EXPECT_EQ(dds::detail::arrival_order({info(7, 9, 1)}), std::vector<std::size_t>{0});
}

// Reliable, every sample of `tasks` instances kept.
template <typename Qos>
void keep_every_task(Qos& q, int tasks) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  q.resource_limits().max_instances = tasks;
  q.resource_limits().max_samples = tasks;
  q.resource_limits().max_samples_per_instance = 1;
}

// A backlog of task requests on a real reader, taken at once: in the order written, not in the
// order of their instance handles (a task id's little-endian bytes: 0, 256, 1, 257, …).
TEST(ArrivalOrder, ABackloggedKeyedReaderDeliversTasksInTheOrderWritten) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(kDomain, fdds::PARTICIPANT_QOS_DEFAULT);
  ASSERT_NE(p, nullptr);
  fdds::TypeSupport type(new dds::detail::Guarded<msg::TaskRequestPubSubType>());
  type.register_type(p);
  fdds::Topic* topic =
      p->create_topic("arrival_order", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  constexpr int kTasks = 300;
  fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  keep_every_task(wq, kTasks);
  keep_every_task(rq, kTasks);
  fdds::DataReader* reader =
      p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, rq);
  fdds::DataWriter* writer =
      p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(topic, wq);
  ASSERT_NE(reader, nullptr);
  ASSERT_NE(writer, nullptr);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  fdds::PublicationMatchedStatus matched;
  while (writer->get_publication_matched_status(matched), matched.current_count < 1) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the reader never matched";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (int t = 0; t < kTasks; ++t) {
    msg::TaskRequest r;
    r.task_id(static_cast<std::uint64_t>(t));
    r.source_id("task-source");
    r.requirements({0.5, 0.5});
    ASSERT_TRUE(writer->write(&r)) << "task " << t;
  }
  while (reader->get_unread_count() < static_cast<std::uint64_t>(kTasks)) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << reader->get_unread_count();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::vector<std::uint64_t> taken;
  dds::detail::take_each<msg::TaskRequest>(
      reader, [](const GUID_t&) { ADD_FAILURE() << "every sample decodes"; },
      [&](const msg::TaskRequest& r, const fdds::SampleInfo&) { taken.push_back(r.task_id()); });
  std::vector<std::uint64_t> written(kTasks);
  std::iota(written.begin(), written.end(), 0);
  EXPECT_EQ(taken, written);
  p->delete_contained_entities();
  factory->delete_participant(p);
}

}  // namespace
}  // namespace trustalloc::test
