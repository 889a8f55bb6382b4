// The ROS 2 side of the bridge (dds::RosBridge) against plain Fast DDS endpoints with ROS 2's
// names and default QoS: a hostile writer on rt/trustalloc/task_requests is dropped sample by
// sample, with its sender, and the bridge reads on; a volatile ROS 2 subscriber hears what is
// published after it matched, a transient-local one the results and status written before it
// joined.
//
// Private domains: 224–225, one per test (a domain id above 232 has no valid UDP port in Fast DDS).

#include "bus_fixture.hpp"
#include "raw_bytes.hpp"

#include "trustalloc/dds/ros_bridge.hpp"
#include "trustalloc_msgsPubSubTypes.h"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>

namespace trustalloc::test {
namespace {

namespace rmsg = trustalloc_msgs::msg::dds_;

// ROS 2's default QoS (rmw_qos_profile_default): reliable, volatile, keep last 10; `latched`:
// transient local. Fast DDS's defaults for the rest (SHARED ownership, automatic liveliness).
template <typename Qos>
Qos ros2_qos(Qos qos, bool latched) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      latched ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  return qos;
}

/// A ROS 2 subscriber of one bridge topic, as a plain Fast DDS reader.
template <typename PubSub>
class Ros2Reader {
 public:
  Ros2Reader(int domain, const char* topic, bool latched) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant_with_profile(domain, "trustalloc.participant");
    if (!participant_) throw std::runtime_error("cannot create the ROS 2 participant");
    fdds::TypeSupport type(new PubSub());
    type.register_type(participant_);
    auto* t = participant_->create_topic(topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* subscriber = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    reader_ = subscriber->create_datareader(t, ros2_qos(fdds::DATAREADER_QOS_DEFAULT, latched));
    if (!reader_) throw std::runtime_error(std::string("cannot create a reader of ") + topic);
  }
  ~Ros2Reader() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Ros2Reader(const Ros2Reader&) = delete;
  Ros2Reader& operator=(const Ros2Reader&) = delete;

  /// The next sample, waited for.
  std::optional<typename PubSub::type> take() {
    typename PubSub::type sample;
    fdds::SampleInfo info;
    std::optional<typename PubSub::type> got;
    eventually([&] {
      while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) {
          got = sample;
          return true;
        }
      }
      return false;
    });
    return got;
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

dds::RosBridgeOptions options(int domain) {
  dds::RosBridgeOptions o;
  o.domain = domain;
  o.qos_file = qos_file();
  return o;
}

rmsg::TaskRequest_ request(std::uint64_t id) {
  rmsg::TaskRequest_ r;
  r.client_id("planner");
  r.task_id(id);
  r.requirements({0.3, 0.6});
  r.arrival(2.5);
  return r;
}

}  // namespace

TEST(RosBridge, DropsEveryUndecodableRequestWithItsSenderAndReadsOn) {
  dds::RosBridge bridge(options(224));
  Inbox<std::pair<dds::ros2::TaskRequest, std::string>> requests;
  Inbox<std::string> undecodable;
  bridge.on_request(
      [&](const dds::ros2::TaskRequest& r, const std::string& sender) {
        requests.push({r, sender});
      },
      [&](const std::string& sender) { undecodable.push(sender); });
  const auto qos = ros2_qos(fdds::DATAWRITER_QOS_DEFAULT, false);
  RawBytesWriter raw(224, dds::ros2::kTaskRequests, "trustalloc_msgs::msg::dds_::TaskRequest_",
                     false, &qos);
  ASSERT_TRUE(eventually([&] { return raw.matched() && bridge.matched_request_writers() == 1; }));

  // An encapsulation Fast CDR does not know; a sample cut short; a string longer than its bound.
  ASSERT_TRUE(raw.write({0x7f, 0x7f, 0, 0, 1, 2, 3, 4}));
  Bytes truncated = encoded<rmsg::TaskRequest_PubSubType>(request(1));
  truncated.resize(truncated.size() - 12);
  ASSERT_TRUE(raw.write(truncated));
  ASSERT_TRUE(raw.write({0x00, 0x01, 0, 0, 0xff, 0xff, 0xff, 0x7f, 'a', 'b'}));
  ASSERT_TRUE(raw.write(encoded<rmsg::TaskRequest_PubSubType>(request(2))));

  for (int k = 0; k < 3; ++k) {
    const auto sender = undecodable.pop();
    ASSERT_TRUE(sender) << "undecodable sample " << k << " not reported";
    EXPECT_EQ(*sender, raw.guid());
  }
  const auto valid = requests.pop();
  ASSERT_TRUE(valid) << "the valid request after the hostile ones did not arrive";
  EXPECT_EQ(valid->first.client_id, "planner");
  EXPECT_EQ(valid->first.task_id, 2u);
  EXPECT_EQ(valid->first.requirements, (std::vector<double>{0.3, 0.6}));
  EXPECT_EQ(valid->first.arrival, 2.5);
  EXPECT_EQ(valid->second, raw.guid());
  EXPECT_EQ(requests.size(), 0u);
}

TEST(RosBridge, Ros2SubscribersWithDefaultQosMatchAndLatchedOnesGetTheHistory) {
  dds::RosBridge bridge(options(225));
  dds::ros2::Result result{7, "planner", "arm", true, false, true, 3};
  dds::ros2::Status status;
  status.coordinator_id = "coordinator";
  status.dimensions = 2;
  status.agents = {"alice", "arm"};
  status.tasks_completed = 1;
  ASSERT_TRUE(bridge.publish(result));
  ASSERT_TRUE(bridge.publish(status));

  // Joined after they were written: a transient-local ("latched") subscriber still gets them.
  Ros2Reader<rmsg::Result_PubSubType> results(225, dds::ros2::kResults, true);
  Ros2Reader<rmsg::Status_PubSubType> statuses(225, dds::ros2::kStatus, true);
  const auto r = results.take();
  ASSERT_TRUE(r) << "no result for a late transient-local subscriber";
  EXPECT_EQ(r->task_id(), 7u);
  EXPECT_EQ(r->client_id().to_string(), "planner");
  EXPECT_EQ(r->assignee().to_string(), "arm");
  EXPECT_TRUE(r->success());
  EXPECT_EQ(r->sequence_number(), 3u);
  const auto s = statuses.take();
  ASSERT_TRUE(s) << "no status for a late transient-local subscriber";
  EXPECT_EQ(s->coordinator_id().to_string(), "coordinator");
  EXPECT_EQ(s->dimensions(), 2u);
  ASSERT_EQ(s->agents().size(), 2u);
  EXPECT_EQ(s->agents()[1].to_string(), "arm");

  // ROS 2's default (volatile) subscription of the decisions: what comes after it matched.
  Ros2Reader<rmsg::Assignment_PubSubType> assignments(225, dds::ros2::kAssignments, false);
  ASSERT_TRUE(eventually([&] { return bridge.matched_readers(dds::ros2::kAssignments) == 1; }));
  ASSERT_TRUE(bridge.publish(dds::ros2::Assignment{8, "", "bob", {0.1, 0.2}, false, 4, 0.0}));
  const auto a = assignments.take();
  ASSERT_TRUE(a) << "no assignment for a volatile subscriber";
  EXPECT_EQ(a->task_id(), 8u);
  EXPECT_EQ(a->client_id().to_string(), "");
  EXPECT_EQ(a->assignee().to_string(), "bob");
  EXPECT_EQ(a->requirements(), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(bridge.matched_readers("rt/trustalloc/nothing"), 0);
}

}  // namespace trustalloc::test
