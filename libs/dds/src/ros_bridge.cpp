#include "trustalloc/dds/ros_bridge.hpp"

#include "guarded_type.hpp"
#include "participant_setup.hpp"
#include "trustalloc_msgsPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace trustalloc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rmsg = trustalloc_msgs::msg::dds_;
using eprosima::fastrtps::types::ReturnCode_t;

// How many samples each ROS 2 endpoint keeps (KEEP_LAST): ROS 2's default depth is 10, but depth
// is no matching criterion, and a burst of a team's results (64 a batch) must reach a reliable
// subscriber whole. The status keeps only its latest.
constexpr int kDepth = 1000;

// A lost sample is repaired on the next heartbeat: 50 ms, as the team's writers (Fast DDS's
// default is 3 s).
constexpr double kHeartbeatSeconds = 0.05;

template <typename Qos>
void ros2_defaults(Qos& qos, bool transient_local, int depth) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.resource_limits().max_instances = 1;  // ROS 2 topics have no keys
  qos.resource_limits().max_samples = depth;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().allocated_samples = std::min(depth, 64);
  qos.ownership().kind = fdds::SHARED_OWNERSHIP_QOS;
  qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  qos.data_sharing().off();  // no shared memory (config/qos/trustalloc.xml says why)
  detail::xcdr1_only(qos);
}

template <typename T>
std::string to_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::vector<eprosima::fastrtps::fixed_string<64>> names(const std::vector<std::string>& in) {
  std::vector<eprosima::fastrtps::fixed_string<64>> out;
  for (std::size_t k = 0; k < std::min<std::size_t>(in.size(), 128); ++k) out.emplace_back(in[k]);
  return out;
}

}  // namespace

struct RosBridge::Impl : public fdds::DataReaderListener {
  explicit Impl(const RosBridgeOptions& options) {
    detail::fast_dds_logs_to_stderr();
    detail::load_profiles(options.qos_file.empty() ? detail::default_qos_file() : options.qos_file);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile("trustalloc.participant", qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile trustalloc.participant missing");
    }
    qos.name(options.participant_name);
    if (options.transport == Transport::Udp) detail::udp_only(qos);
    participant = factory->create_participant(options.domain, qos);
    if (!participant) throw std::runtime_error("cannot create the ROS 2 participant");
    try {
      publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
      subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
      if (!publisher || !subscriber) throw std::runtime_error("cannot create the ROS 2 endpoints");
      request_topic = topic<rmsg::TaskRequest_PubSubType>(ros2::kTaskRequests);
      writer<rmsg::Assignment_PubSubType>(ros2::kAssignments, false, kDepth);
      writer<rmsg::Result_PubSubType>(ros2::kResults, true, kDepth);
      writer<rmsg::Rejection_PubSubType>(ros2::kRejections, false, kDepth);
      writer<rmsg::Status_PubSubType>(ros2::kStatus, true, 1);
    } catch (...) {
      leave();  // no destructor runs for a constructor that throws
      throw;
    }
  }

  ~Impl() override { leave(); }

  void leave() {
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }

  template <typename PubSub>
  fdds::Topic* topic(const char* name) {
    fdds::TypeSupport type(new detail::Guarded<PubSub>());
    type.register_type(participant);
    auto* t = participant->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) throw std::runtime_error(std::string("cannot create topic ") + name);
    return t;
  }

  template <typename PubSub>
  void writer(const char* name, bool transient_local, int depth) {
    fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
    ros2_defaults(qos, transient_local, depth);
    qos.reliable_writer_qos().times.heartbeatPeriod =
        eprosima::fastrtps::Duration_t(kHeartbeatSeconds);
    auto* w = publisher->create_datawriter(topic<PubSub>(name), qos);
    if (!w) throw std::runtime_error(std::string("cannot create the writer of ") + name);
    writers[name] = w;
  }

  bool write(const char* name, void* sample) { return writers.at(name)->write(sample); }

  void on_data_available(fdds::DataReader* r) override {
    detail::take_each<rmsg::TaskRequest_>(
        r,
        [this](const auto& writer) {
          if (undecodable) undecodable(to_text(writer));
        },
        [&](const rmsg::TaskRequest_& sample, const fdds::SampleInfo& info) {
          ros2::TaskRequest request;
          request.client_id = sample.client_id().to_string();
          request.task_id = sample.task_id();
          request.requirements = sample.requirements();
          request.arrival = sample.arrival();
          if (handler) handler(request, to_text(info.sample_identity.writer_guid()));
        });
  }

  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Topic* request_topic = nullptr;
  fdds::DataReader* reader = nullptr;
  std::map<std::string, fdds::DataWriter*> writers;
  // Set before the reader exists; read by the listener only.
  std::function<void(const ros2::TaskRequest&, const std::string&)> handler;
  std::function<void(const std::string&)> undecodable;
};

RosBridge::RosBridge(const RosBridgeOptions& options) : impl_(std::make_unique<Impl>(options)) {}

RosBridge::~RosBridge() = default;

void RosBridge::on_request(
    std::function<void(const ros2::TaskRequest&, const std::string& sender)> request,
    std::function<void(const std::string& sender)> undecodable) {
  if (impl_->reader) throw std::logic_error("RosBridge::on_request: subscribed already");
  impl_->handler = std::move(request);
  impl_->undecodable = std::move(undecodable);
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  ros2_defaults(qos, false, kDepth);
  impl_->reader = impl_->subscriber->create_datareader(impl_->request_topic, qos, impl_.get());
  if (!impl_->reader)
    throw std::runtime_error(std::string("cannot create the reader of ") + ros2::kTaskRequests);
}

bool RosBridge::publish(const ros2::Assignment& m) {
  rmsg::Assignment_ s;
  s.task_id(m.task_id);
  s.client_id(m.client_id);
  s.assignee(m.assignee);
  s.requirements(m.requirements);
  s.agreed(m.agreed);
  s.sequence_number(m.sequence_number);
  s.arrival(m.arrival);
  return impl_->write(ros2::kAssignments, &s);
}

bool RosBridge::publish(const ros2::Result& m) {
  rmsg::Result_ s;
  s.task_id(m.task_id);
  s.client_id(m.client_id);
  s.assignee(m.assignee);
  s.success(m.success);
  s.missed(m.missed);
  s.agreed(m.agreed);
  s.sequence_number(m.sequence_number);
  return impl_->write(ros2::kResults, &s);
}

bool RosBridge::publish(const ros2::Rejection& m) {
  rmsg::Rejection_ s;
  s.task_id(m.task_id);
  s.client_id(m.client_id);
  s.reason(m.reason);
  return impl_->write(ros2::kRejections, &s);
}

bool RosBridge::publish(const ros2::Status& m) {
  rmsg::Status_ s;
  s.coordinator_id(m.coordinator_id);
  s.dimensions(m.dimensions);
  s.agents(names(m.agents));
  s.tasks_published(m.tasks_published);
  s.tasks_completed(m.tasks_completed);
  s.tasks_pending(m.tasks_pending);
  s.finished(m.finished);
  s.requests_bridged(m.requests_bridged);
  s.requests_rejected(m.requests_rejected);
  return impl_->write(ros2::kStatus, &s);
}

bool RosBridge::flush(double seconds) {
  bool all = true;
  for (const auto& [name, writer] : impl_->writers) {
    all = writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) ==
              ReturnCode_t::RETCODE_OK &&
          all;
  }
  return all;
}

int RosBridge::matched_request_writers() const {
  if (!impl_->reader) return 0;
  fdds::SubscriptionMatchedStatus s;
  impl_->reader->get_subscription_matched_status(s);
  return s.current_count;
}

int RosBridge::matched_readers(const std::string& topic) const {
  const auto it = impl_->writers.find(topic);
  if (it == impl_->writers.end()) return 0;
  fdds::PublicationMatchedStatus s;
  it->second->get_publication_matched_status(s);
  return s.current_count;
}

std::string RosBridge::guid() const {
  return to_text(impl_->participant->guid().guidPrefix);
}

}  // namespace trustalloc::dds
