#include "trustalloc/dds/ping.hpp"

#include "security.hpp"

#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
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
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace trustalloc::dds {
namespace {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;
}  // namespace

struct PingEndpoint::Impl : public fdds::DataReaderListener {
  Impl(Role r, const BusOptions& options) : role(r) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    std::string file = options.qos_file;
    if (file.empty()) {
      const char* env = std::getenv("FASTDDS_DEFAULT_PROFILES_FILE");
      file = env ? env : TRUSTALLOC_DEFAULT_QOS_FILE;
    }
    factory->load_XML_profiles_file(file);
    fdds::DomainParticipantQos qos;
    factory->get_participant_qos_from_profile("trustalloc.participant", qos);
    qos.name(role == Role::Ping ? "trustalloc-ping" : "trustalloc-pong");
    BusOptions secured = options;
    if (secured.security.identity.empty())
      secured.security.identity = role == Role::Ping ? kPingIdentity : kPongIdentity;
    security = detail::configure_security(Scenario{}, secured, qos);
    if (options.transport == Transport::Udp) {
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.clear();  // instead of the QoS file's, not beside them
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    }
    participant = factory->create_participant(options.domain, qos);
    if (!participant) throw std::runtime_error("cannot create the ping participant");
    fdds::TypeSupport type(new msg::PingPubSubType());
    type.register_type(participant);
    auto* ping =
        participant->create_topic(kPingTopic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* pong =
        participant->create_topic(kPongTopic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    auto* sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::DataWriterQos wqos;
    fdds::DataReaderQos rqos;
    pub->get_datawriter_qos_from_profile("ping", wqos);
    sub->get_datareader_qos_from_profile("ping", rqos);
    if (options.transport == Transport::Udp) {
      wqos.data_sharing().off();
      rqos.data_sharing().off();
    }
    writer = pub->create_datawriter(role == Role::Ping ? ping : pong, wqos);
    reader = sub->create_datareader(role == Role::Ping ? pong : ping, rqos, this);
    if (!writer || !reader) throw std::runtime_error("cannot create the ping endpoints");
  }

  ~Impl() override {
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }

  void on_data_available(fdds::DataReader* r) override {
    msg::Ping sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (role == Role::Pong) {
        writer->write(&sample);
      } else {
        std::lock_guard<std::mutex> lock(mutex);
        answered = std::max(answered, sample.number());
        cv.notify_one();
      }
    }
  }

  Role role;
  detail::Security security;  // what configure_security checked and set (enabled or not)
  fdds::DomainParticipant* participant = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  std::mutex mutex;
  std::condition_variable cv;
  std::uint64_t answered = 0;  // the highest number answered (guarded by mutex)
  std::uint64_t pinged = 0;    // the last number sent (measure's thread)
};

PingEndpoint::PingEndpoint(Role role, const BusOptions& options)
    : impl_(std::make_unique<Impl>(role, options)) {}
PingEndpoint::~PingEndpoint() = default;

bool PingEndpoint::wait_matched(double timeout_seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_seconds);
  while (Clock::now() < deadline) {
    fdds::PublicationMatchedStatus p;
    fdds::SubscriptionMatchedStatus s;
    impl_->writer->get_publication_matched_status(p);
    impl_->reader->get_subscription_matched_status(s);
    if (p.current_count > 0 && s.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::vector<double> PingEndpoint::measure(int samples, double timeout_seconds) {
  std::vector<double> rtts;
  msg::Ping ping;
  ping.payload(std::vector<double>(2, 0.5));  // a task's worth of data
  for (int k = 1; k <= samples; ++k) {
    // Numbered across calls: the answer awaited is this ping's, never an earlier one's (numbered
    // per call, every call after the first took the first call's answer for its own and timed
    // only the write).
    const std::uint64_t number = ++impl_->pinged;
    ping.number(number);
    const auto sent = Clock::now();
    impl_->writer->write(&ping);
    std::unique_lock<std::mutex> lock(impl_->mutex);
    if (!impl_->cv.wait_for(lock, std::chrono::duration<double>(timeout_seconds),
                            [&] { return impl_->answered >= number; })) {
      break;
    }
    rtts.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
  }
  return rtts;
}

}  // namespace trustalloc::dds
