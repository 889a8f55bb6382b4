#include "trustalloc/dds/bus.hpp"

#include "trustalloc/core/limits.hpp"

#include "convert.hpp"
#include "guarded_type.hpp"
#include "participant_setup.hpp"
#include "security.hpp"
#include "trustallocPubSubTypes.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <shared_mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace trustalloc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using detail::default_qos_file;
using detail::fast_dds_logs_to_stderr;
using detail::load_profiles;
using detail::xcdr1_only;
using eprosima::fastrtps::types::ReturnCode_t;

// IDL type and pub-sub type of each topic.
template <Topic T>
struct Idl;
template <>
struct Idl<Topic::TaskRequests> {
  using Msg = msg::TaskRequest;
  using PubSub = msg::TaskRequestPubSubType;
};
template <>
struct Idl<Topic::Announcements> {
  using Msg = msg::TaskAnnouncement;
  using PubSub = msg::TaskAnnouncementPubSubType;
};
template <>
struct Idl<Topic::Preferences> {
  using Msg = msg::Preference;
  using PubSub = msg::PreferencePubSubType;
};
template <>
struct Idl<Topic::Assignments> {
  using Msg = msg::AssignmentBatch;
  using PubSub = msg::AssignmentBatchPubSubType;
};
template <>
struct Idl<Topic::Outcomes> {
  using Msg = msg::OutcomeBatch;
  using PubSub = msg::OutcomeBatchPubSubType;
};
template <>
struct Idl<Topic::Beliefs> {
  using Msg = msg::BeliefUpdate;
  using PubSub = msg::BeliefUpdatePubSubType;
};
template <>
struct Idl<Topic::AgentStatus> {
  using Msg = msg::AgentStatus;
  using PubSub = msg::AgentStatusPubSubType;
};
template <>
struct Idl<Topic::CoordinatorStatus> {
  using Msg = msg::CoordinatorStatus;
  using PubSub = msg::CoordinatorStatusPubSubType;
};
template <>
struct Idl<Topic::NegotiationCalls> {
  using Msg = msg::NegotiationCall;
  using PubSub = msg::NegotiationCallPubSubType;
};
template <>
struct Idl<Topic::NegotiationReplies> {
  using Msg = msg::NegotiationReply;
  using PubSub = msg::NegotiationReplyPubSubType;
};
template <>
struct Idl<Topic::NegotiationTranscripts> {
  using Msg = msg::NegotiationTranscript;
  using PubSub = msg::NegotiationTranscriptPubSubType;
};
template <>
struct Idl<Topic::Results> {
  using Msg = msg::ResultBatch;
  using PubSub = msg::ResultBatchPubSubType;
};
template <>
struct Idl<Topic::Team> {
  using Msg = msg::TeamDescription;
  using PubSub = msg::TeamDescriptionPubSubType;
};
template <>
struct Idl<Topic::DirectAssignments> {
  using Msg = msg::AssignmentBatch;
  using PubSub = msg::AssignmentBatchPubSubType;
};
template <>
struct Idl<Topic::DirectCalls> {
  using Msg = msg::NegotiationCall;
  using PubSub = msg::NegotiationCallPubSubType;
};

// Topics whose samples go to one agent each: a writer per agent in its partition "to.<id>".
constexpr bool is_direct(Topic t) {
  return topic_info(t).partition == Partition::Direct;
}
constexpr std::size_t direct_slot(Topic t) {
  return static_cast<std::size_t>(index_within(t));
}
constexpr int kDirectCount = count_of(Partition::Direct);

// The partition of what is sent directly to agent `id` (the direct topics).
std::string direct_partition(const std::string& id) {
  return "to." + id;
}

// The QoS profile of a topic is its name without the "trustalloc/" prefix.
std::string profile_of(Topic t) {
  return std::string(topic_name(t)).substr(11);
}

template <typename T>
std::string to_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// A reader listener that validates every sample before the handler sees it.
template <Topic T, typename Core>
class ValidatingListener : public fdds::DataReaderListener {
 public:
  using Handler = std::function<void(const Core&)>;
  /// A writer's liveliness changed: lost (false) or alive again (true).
  using LivelinessHandler = std::function<void(const std::string& writer, bool alive)>;
  using SeenHandler = std::function<void(const std::string& writer, const Core&)>;
  using CountHandler = std::function<void(const eprosima::fastrtps::rtps::GuidPrefix_t& sender)>;
  ValidatingListener(const Converter& converter, Handler handler, const RejectionHandler& reject,
                     const eprosima::fastrtps::rtps::GuidPrefix_t& own,
                     LivelinessHandler liveliness, SeenHandler seen, CountHandler count,
                     const detail::Security* security)
      : converter_(converter),
        handler_(std::move(handler)),
        reject_(reject),
        own_(own),
        liveliness_(std::move(liveliness)),
        seen_(std::move(seen)),
        count_(std::move(count)),
        security_(security) {}

  void on_data_available(fdds::DataReader* reader) override {
    detail::take_each<typename Idl<T>::Msg>(
        reader, [this](const auto& writer) { undecodable(to_text(writer)); },
        [&](const typename Idl<T>::Msg& sample, const fdds::SampleInfo& info) {
          const auto& writer = info.sample_identity.writer_guid();
          if (writer.guidPrefix != own_) deliver(converter_.from_idl(sample), writer);
        });
  }

  void undecodable(const std::string& writer) {
    if (reject_) reject_(Rejection::Undecodable, T, writer);
  }

  void deliver(const Checked<Core>& checked, const eprosima::fastrtps::rtps::GUID_t& writer) {
    if (auto* value = std::get_if<Core>(&checked)) {
      if (security_ && !detail::authorised<T>(*security_, writer, *value)) {
        if (reject_) reject_(Rejection::Impostor, T, to_text(writer));
        return;
      }
      if (seen_) seen_(to_text(writer), *value);
      count_(writer.guidPrefix);
      handler_(*value);
    } else if (reject_) {
      reject_(std::get<Rejection>(checked), T, to_text(writer));
    }
  }

  // A batch: every entry on its own, in order.
  void deliver(const std::vector<Checked<Core>>& batch,
               const eprosima::fastrtps::rtps::GUID_t& writer) {
    for (const auto& checked : batch) deliver(checked, writer);
  }

  /// Called when a writer of this topic offers what this reader cannot take; set before the
  /// reader exists.
  void set_incompatible(std::function<void(fdds::QosPolicyId_t)> f) {
    incompatible_ = std::move(f);
  }

  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus& s) override {
    if (incompatible_) incompatible_(s.last_policy_id);
  }

  void on_liveliness_changed(fdds::DataReader*,
                             const fdds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0 || status.alive_count_change > 0) {
      eprosima::fastrtps::rtps::GUID_t guid;
      eprosima::fastrtps::rtps::iHandle2GUID(guid, status.last_publication_handle);
      liveliness_(to_text(guid), status.alive_count_change > 0);
    }
  }

 private:
  const Converter& converter_;
  Handler handler_;
  const RejectionHandler& reject_;
  const eprosima::fastrtps::rtps::GuidPrefix_t& own_;  // the bus's: a rejoin changes it
  LivelinessHandler liveliness_;
  SeenHandler seen_;
  CountHandler count_;
  const detail::Security* security_;
  std::function<void(fdds::QosPolicyId_t)> incompatible_;
};

// The name a QoS policy has in the DDS specification (what docs/interop.md calls it).
const char* policy_name(fdds::QosPolicyId_t id) {
  switch (id) {
    case fdds::DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case fdds::OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case fdds::LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case fdds::PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    case fdds::RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY_ENFORCEMENT";
    case fdds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "DISABLE_POSITIVE_ACKS";
    default:
      return "another policy";
  }
}

}  // namespace

namespace {

// Every participant hears every other's announcements: N² receptions a period, which in a team
// of 100 on two cores was most of an idle team's CPU. So a big team announces once per 40 ms
// of team size (each participant then hears ~25 announcements a second, whatever N: linear in
// N in all), and keeps a lease of four periods. Up to 12 agents nothing changes (0.5 s, 3 s).
// Agents are declared lost by their status writers' liveliness (2 s, scaled the same way from
// 25 agents: liveliness_scale), not by this lease.
void scale_discovery(fdds::DomainParticipantQos& qos, std::size_t team_size) {
  using eprosima::fastrtps::Duration_t;
  // Each participant of a process tries ports from participant id 0 up, `mutation_tries` of them
  // (Fast DDS: 100): on one host the 101st participant of a domain found no port and was never
  // discovered (a team of 100 with its coordinator and task source). A team's processes, its
  // tools and a discovery server fit in team size + 20; past ~119 on one host the ports reach
  // the next domain's (250 per domain, 2 per participant).
  auto& builtin = qos.wire_protocol().builtin;
  builtin.mutation_tries =
      std::max<std::uint32_t>(builtin.mutation_tries, static_cast<std::uint32_t>(team_size) + 20);
  auto& d = builtin.discovery_config;
  const double period = static_cast<double>(team_size) * 0.04;
  if (period <= d.leaseDuration_announcementperiod.to_ns() * 1e-9) return;
  d.leaseDuration_announcementperiod = Duration_t(period);
  if (d.leaseDuration.to_ns() * 1e-9 < 4 * period) d.leaseDuration = Duration_t(4 * period);
}

// Multicast discovery without listening to the multicast group (BusOptions::hears_multicast):
// metatraffic on unicast only (any interface, the port Fast DDS derives from the participant
// id, as by default), and announcements sent to the group as by default (Fast DDS's
// initial peers default to the metatraffic multicast locators, empty here).
void announce_only(fdds::DomainParticipantQos& qos, int domain) {
  namespace rtps = eprosima::fastrtps::rtps;
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  rtps::Locator_t unicast;  // UDPv4, address any, port 0: Fast DDS fills in the well-known port
  unicast.kind = LOCATOR_KIND_UDPv4;
  builtin.metatrafficUnicastLocatorList.push_back(unicast);
  rtps::Locator_t group;
  group.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(group, "239.255.0.1");
  group.port = qos.wire_protocol().port.getMulticastPort(static_cast<std::uint32_t>(domain));
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(group);
}

// A finite liveliness lease and its assertion period, longer in a big team (liveliness_scale).
template <typename Qos>
void scale_liveliness(Qos& qos, double scale) {
  auto& l = qos.liveliness();
  if (scale <= 1.0 || l.lease_duration == eprosima::fastrtps::c_TimeInfinite) return;
  l.lease_duration = eprosima::fastrtps::Duration_t(l.lease_duration.to_ns() * 1e-9 * scale);
  if (l.announcement_period != eprosima::fastrtps::c_TimeInfinite) {
    l.announcement_period =
        eprosima::fastrtps::Duration_t(l.announcement_period.to_ns() * 1e-9 * scale);
  }
}

// A reliable writer's heartbeat period, longer in a big team by the same factor. Each period in
// which a writer holds unacknowledged samples, it sends a heartbeat to every matched reader and
// every reader answers with an acknowledgement, each a timer on the reader's event thread and a
// datagram back: with the coordinator writing to N agents and N agents writing to it, that is
// ~4N wake-ups per period, most of what a lockstep task cost a 100-agent team (measured,
// docs/benchmarks.md). Scaled, the acknowledgements of a busy team are shared by several
// samples; a lost sample waits up to one period for its repair.
void scale_heartbeat(fdds::DataWriterQos& qos, double scale) {
  if (scale <= 1.0) return;
  auto& period = qos.reliable_writer_qos().times.heartbeatPeriod;
  period = eprosima::fastrtps::Duration_t(period.to_ns() * 1e-9 * scale);
}

}  // namespace

double liveliness_scale(std::size_t team_size) {
  return std::max(1.0, static_cast<double>(team_size) / 25.0);
}

struct Bus::Impl {
  struct Endpoint {
    fdds::Topic* topic = nullptr;
    fdds::DataWriter* writer = nullptr;
    fdds::DataReader* reader = nullptr;
    std::unique_ptr<fdds::DataReaderListener> listener;
    std::unique_ptr<fdds::DataWriterListener> writer_listener;  // matches, incompatible readers
    std::vector<std::unique_ptr<fdds::DataWriterListener>> retired;  // replaced, maybe in use
  };

  // Tells `matched` (when set) that the writer matched one more reader, and `incompatible`
  // that a reader asked for what the writer does not offer.
  struct WriterListener : fdds::DataWriterListener {
    WriterListener(std::function<void()> m, std::function<void(fdds::QosPolicyId_t)> i)
        : matched(std::move(m)), incompatible(std::move(i)) {}
    void on_publication_matched(fdds::DataWriter*,
                                const fdds::PublicationMatchedStatus& s) override {
      if (s.current_count_change > 0 && matched) matched();
    }
    void on_offered_incompatible_qos(fdds::DataWriter*,
                                     const fdds::OfferedIncompatibleQosStatus& s) override {
      incompatible(s.last_policy_id);
    }
    std::function<void()> matched;
    std::function<void(fdds::QosPolicyId_t)> incompatible;
  };
  static fdds::StatusMask writer_status() {
    return fdds::StatusMask::publication_matched() << fdds::StatusMask::offered_incompatible_qos();
  }

  // A remote endpoint of `t` that cannot match ours: counted, and told (a SHARED reader of a
  // coordinator's topic, a volatile task writer: Fast DDS drops the match without a word).
  void incompatible_qos(Topic t, bool ours_writes, fdds::QosPolicyId_t policy) {
    ++incompatible[static_cast<int>(t)];
    std::function<void(Topic, const std::string&)> h;
    {
      std::lock_guard<std::mutex> l(callback_mutex);
      h = on_incompatible;
    }
    const std::string what = fmt::format(
        "a {} of {} asks for QoS this {} does not {} ({}): they do not match and nothing flows "
        "between them (docs/interop.md)",
        ours_writes ? "reader" : "writer", topic_name(t), ours_writes ? "writer" : "reader",
        ours_writes ? "offer" : "accept", policy_name(policy));
    if (h) {
      h(t, what);
    } else {
      spdlog::warn("{}", what);
    }
  }

  std::unique_ptr<WriterListener> writer_listener(Topic t, std::function<void()> matched = {}) {
    return std::make_unique<WriterListener>(
        std::move(matched), [this, t](fdds::QosPolicyId_t p) { incompatible_qos(t, true, p); });
  }

  Impl(const Scenario& t, BusOptions opts, RejectionHandler on_reject)
      : team(t),
        converter(t, opts.incarnation),
        options(std::move(opts)),
        reject(std::move(on_reject)) {
    fast_dds_logs_to_stderr();
    if (options.qos_file.empty()) options.qos_file = default_qos_file();
    load_profiles(options.qos_file);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile("trustalloc.participant", qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile trustalloc.participant missing from " +
                               options.qos_file);
    }
    qos.name(options.participant_name);
    if (options.transport == Transport::Udp) {
      detail::udp_only(qos);
    }
    if (!options.discovery_server.empty()) {
      // A client of one discovery server (`fast-discovery-server -i 0`, whose GUID prefix is
      // the default server prefix with id 0) at IPv4:PORT, instead of multicast discovery.
      namespace rtps = eprosima::fastrtps::rtps;
      const std::string& server = options.discovery_server;
      const auto colon = server.rfind(':');
      int port = 0;
      try {
        port = colon == std::string::npos ? 0 : std::stoi(server.substr(colon + 1));
      } catch (const std::exception&) {
        port = 0;
      }
      if (port < 1 || port > 65535) {
        throw std::runtime_error("discovery server '" + server + "': expected IPv4:PORT");
      }
      rtps::Locator_t locator;
      locator.kind = LOCATOR_KIND_UDPv4;
      if (!rtps::IPLocator::setIPv4(locator, server.substr(0, colon))) {
        throw std::runtime_error("discovery server '" + server + "': not an IPv4 address");
      }
      rtps::IPLocator::setPhysicalPort(locator, static_cast<std::uint16_t>(port));
      eprosima::fastdds::rtps::RemoteServerAttributes remote;
      remote.ReadguidPrefix(eprosima::fastdds::rtps::DEFAULT_ROS2_SERVER_GUIDPREFIX);
      remote.metatrafficUnicastLocatorList.push_back(locator);
      auto& discovery = qos.wire_protocol().builtin.discovery_config;
      discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
      discovery.m_DiscoveryServers.push_back(remote);
    }
    if (options.discovery_server.empty() && !options.hears_multicast)
      announce_only(qos, options.domain);
    scale_discovery(qos, team.agents.size());
    security = detail::configure_security(team, options, qos);  // throws on bad credentials
    participant_qos = qos;
    join();
  }

  // The participant's listener: the secured one also counts participants.
  detail::ParticipantCount* listener() {
    if (security.writers) return security.writers.get();
    return &participants;
  }

  // The participant, its publishers and subscribers (not the topics, writers and readers).
  void join() {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    participant = factory->create_participant(options.domain, participant_qos, listener(),
                                              fdds::StatusMask::none());
    if (!participant) {
      throw std::runtime_error(
          "cannot create a DDS participant on domain " + std::to_string(options.domain) +
          (security.enabled ? " with DDS Security (see Fast DDS's log above)" : ""));
    }
    publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (security.enabled) {  // agent topics in per-agent partitions (security.hpp)
      fdds::PublisherQos pq;
      for (const auto& p : security.writer_partitions(Topic::Outcomes))
        pq.partition().push_back(p.c_str());
      fdds::SubscriberQos sq;
      for (const auto& p : security.reader_partitions(Topic::Outcomes))
        sq.partition().push_back(p.c_str());
      agent_publisher = participant->create_publisher(pq);
      agent_subscriber = participant->create_subscriber(sq);
    }
    if (direct_self) direct_subscriber = create_direct_subscriber();  // this agent's decisions only
    if (!publisher || !subscriber ||
        (security.enabled && (!agent_publisher || !agent_subscriber)) ||
        (direct_self && !direct_subscriber)) {
      participant->delete_contained_entities();
      factory->delete_participant(participant);  // the destructor will not run
      participant = nullptr;
      throw std::runtime_error("cannot create DDS publisher/subscriber");
    }
    own = participant->guid().guidPrefix;
  }

  // The subscriber of the decisions sent to agent `direct_self` alone: its partition "to.<id>".
  fdds::Subscriber* create_direct_subscriber() {
    fdds::SubscriberQos sq;
    sq.partition().push_back(direct_partition(team.agents[*direct_self].id).c_str());
    return participant->create_subscriber(sq);
  }

  // Leaves the domain and joins it again as a new participant, with the same writers and
  // readers (and listeners). What the old writers had not delivered is gone: only for a
  // process that has not started its work (Bus::rejoin).
  void rejoin() {
    std::unique_lock<std::shared_mutex> exclusive(entities);
    std::array<bool, kTopicCount> had_writer{};
    for (int t = 0; t < kTopicCount; ++t) had_writer[t] = endpoints[t].writer != nullptr;
    settle_writers();
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    participant = nullptr;
    publisher = agent_publisher = nullptr;
    subscriber = agent_subscriber = direct_subscriber = nullptr;
    for (auto& e : endpoints) e.topic = nullptr, e.writer = nullptr, e.reader = nullptr;
    const std::vector<DirectWriter> had_direct = direct;
    direct.assign(direct.size(), DirectWriter{});
    listener()->forget();  // the new participant discovers the domain anew
    join();
    recreate(had_writer, std::make_index_sequence<kTopicCount>{});
    for (std::size_t a = 0; a < had_direct.size(); ++a) {
      recreate_direct(static_cast<AgentIndex>(a), had_direct[a],
                      std::make_index_sequence<kTopicCount>{});
    }
    ++rejoins;
  }

  template <typename Had, std::size_t... I>  // Had: DirectWriter, declared below
  void recreate_direct(AgentIndex a, const Had& had, std::index_sequence<I...>) {
    (recreate_direct_writer<static_cast<Topic>(I)>(a, had), ...);
  }
  template <Topic T, typename Had>
  void recreate_direct_writer(AgentIndex a, const Had& had) {
    if constexpr (is_direct(T)) {
      if (had.writers[direct_slot(T)]) direct_writer<T>(a);
    }
  }

  template <std::size_t... I>
  void recreate(const std::array<bool, kTopicCount>& had_writer, std::index_sequence<I...>) {
    (recreate_endpoint<static_cast<Topic>(I)>(had_writer[I]), ...);
  }

  template <Topic T>
  void recreate_endpoint(bool had_writer) {
    if (had_writer) writer<T>();
    if (endpoints[static_cast<int>(T)].listener) create_reader<T>(reader_qos<T>());
  }

  ~Impl() {
    // Entities first (their listeners are members and must outlive them), then the participant:
    // nothing is left behind in /dev/shm.
    if (participant) {
      settle_writers();
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  }

  // Fast DDS 2.9.1 can hang for good deleting a writer: its periodic heartbeat, if it fires
  // while the writer's deinit() releases the history, loops over the released samples' sequence
  // numbers (docs/reliability.md). A writer whose matched readers have all acknowledged
  // everything sends no periodic heartbeat; so before deleting, every writer is given until a
  // common deadline for its readers to acknowledge or leave (a peer that exited is unmatched
  // when its goodbye arrives). Immediate when all is acknowledged.
  void settle_writers() {
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    auto settle = [&](fdds::DataWriter* w) {
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (w && left > 0) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(left));
    };
    for (auto& e : endpoints) settle(e.writer);
    for (auto& d : direct) {
      for (auto* w : d.writers) settle(w);
    }
  }

  template <Topic T>
  fdds::Topic* topic() {
    Endpoint& e = endpoints[static_cast<int>(T)];
    if (!e.topic) {
      fdds::TypeSupport type(new detail::Guarded<typename Idl<T>::PubSub>());
      type.register_type(participant);
      e.topic =
          participant->create_topic(topic_name(T), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
      if (!e.topic) throw std::runtime_error(std::string("cannot create topic ") + topic_name(T));
    }
    return e.topic;
  }

  // The writer QoS of `t`: its profile, data sharing off on UDP, this bus's ownership strength.
  fdds::DataWriterQos writer_qos(Topic t) {
    fdds::DataWriterQos qos;
    if (publisher->get_datawriter_qos_from_profile(profile_of(t), qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile " + profile_of(t) + " missing from " +
                               options.qos_file);
    }
    if (options.transport == Transport::Udp) qos.data_sharing().off();
    xcdr1_only(qos);
    const double scale = liveliness_scale(team.agents.size());
    scale_liveliness(qos, scale);
    scale_heartbeat(qos, scale);
    if (t == Topic::DirectAssignments) {
      // A decision its agent has not acknowledged by the time the agent is lost and the task
      // reallocated (the status lease, 2 s × the scale, then the grace) leaves the writer's
      // history: repaired to an agent cut off and back, it would have the task done twice. A
      // live agent that missed it gets it again with the decisions republished in force.
      qos.lifespan().duration =
          eprosima::fastrtps::Duration_t(2.0 * scale + team.team.reallocation_grace);
    }
    if (t == Topic::Results && team.open_ended()) {
      // An open-ended team's durable results are the latest ones, not all since it started: its
      // writer's memory stays flat. (A late joiner's history is not RxO: KEEP_ALL readers match.)
      qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = kOpenEndedResultsDepth;
      qos.resource_limits().max_samples = kOpenEndedResultsDepth;
      qos.resource_limits().max_samples_per_instance = kOpenEndedResultsDepth;
    }
    if (qos.ownership().kind == fdds::EXCLUSIVE_OWNERSHIP_QOS) {
      qos.ownership_strength().value = static_cast<std::uint32_t>(options.ownership_strength);
    }
    return qos;
  }

  template <Topic T>
  fdds::DataWriter* writer(bool required = true) {
    std::lock_guard<std::mutex> lock(mutex);
    Endpoint& e = endpoints[static_cast<int>(T)];
    if (e.writer) return e.writer;
    const fdds::DataWriterQos qos = writer_qos(T);
    auto* pub = detail::is_agent_topic(T) && agent_publisher ? agent_publisher : publisher;
    if (!e.writer_listener) e.writer_listener = writer_listener(T);
    e.writer = pub->create_datawriter(topic<T>(), qos, e.writer_listener.get(), writer_status());
    if (!e.writer && required)
      throw std::runtime_error(std::string("cannot create a writer of ") + topic_name(T));
    return e.writer;
  }

  template <Topic T, typename Core>
  bool publish(const Core& value) {
    typename Idl<T>::Msg sample;
    converter.to_idl(value, sample);
    std::shared_lock<std::shared_mutex> shared(entities);
    return writer<T>()->write(&sample);
  }

  // The writer of direct topic T to agent `to` only: in that agent's publisher, in the partition
  // only that agent's reader is in.
  template <Topic T>
  fdds::DataWriter* direct_writer(AgentIndex to, bool required = true) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto& agents = team.agents;
    if (to >= agents.size())
      throw std::out_of_range("publish_direct: no agent " + std::to_string(to));
    if (direct.size() < agents.size()) direct.resize(agents.size());
    DirectWriter& d = direct[to];
    fdds::DataWriter*& w = d.writers[direct_slot(T)];
    if (w) return w;
    const fdds::DataWriterQos qos = writer_qos(T);
    if (!d.publisher) {
      fdds::PublisherQos pq;
      pq.partition().push_back(direct_partition(agents[to].id).c_str());
      d.publisher = participant->create_publisher(pq);
      if (!d.publisher && !required) return nullptr;
      if (!d.publisher)
        throw std::runtime_error("cannot create the publisher of what is sent to " + agents[to].id);
    }
    if (!direct_listeners[direct_slot(T)]) direct_listeners[direct_slot(T)] = writer_listener(T);
    w = d.publisher->create_datawriter(topic<T>(), qos, direct_listeners[direct_slot(T)].get(),
                                       writer_status());
    if (!w && required)
      throw std::runtime_error(std::string("cannot create the writer of ") + topic_name(T) +
                               " to " + agents[to].id);
    return w;
  }

  // The key of topic T's instance for `task_id` (and `agent_id`, for Preferences).
  template <Topic T>
  static typename Idl<T>::Msg key_of(std::uint64_t task_id, const std::string& agent_id) {
    typename Idl<T>::Msg key;
    key.task_id(task_id);
    if constexpr (T == Topic::Preferences) key.agent_id(agent_id);
    return key;
  }

  template <Topic T>
  bool unregister(std::uint64_t task_id, const std::string& agent_id = {}) {
    auto key = key_of<T>(task_id, agent_id);
    std::shared_lock<std::shared_mutex> shared(entities);
    return writer<T>()->unregister_instance(&key, fdds::HANDLE_NIL) == ReturnCode_t::RETCODE_OK;
  }

  template <Topic T>
  bool holds(std::uint64_t task_id, const std::string& agent_id) {
    auto key = key_of<T>(task_id, agent_id);
    std::shared_lock<std::shared_mutex> shared(entities);
    std::lock_guard<std::mutex> lock(mutex);
    const auto& e = endpoints[static_cast<int>(T)];
    return e.reader && e.reader->lookup_instance(&key) != fdds::HANDLE_NIL;
  }

  // The writer of topic T: one, or for a direct topic one per agent, so that readers match
  // before the first sample.
  // False when the middleware refused a writer and `required` is false.
  template <Topic T>
  bool advertise_one(bool required) {
    if constexpr (is_direct(T)) {
      for (std::size_t a = 0; a < team.agents.size(); ++a) {
        if (!direct_writer<T>(static_cast<AgentIndex>(a), required)) return false;
      }
      return true;
    } else {
      return writer<T>(required) != nullptr;
    }
  }
  template <std::size_t... I>
  bool advertise(Topic t, bool required, std::index_sequence<I...>) {
    bool ok = true;
    ((t == static_cast<Topic>(I) ? (void)(ok = advertise_one<static_cast<Topic>(I)>(required))
                                 : void()),
     ...);
    return ok;
  }

  template <Topic T, typename Core>
  bool publish_direct(AgentIndex to, const Core& value) {
    typename Idl<T>::Msg sample;
    converter.to_idl(value, sample);
    std::shared_lock<std::shared_mutex> shared(entities);
    return direct_writer<T>(to)->write(&sample);
  }

  // The subscriber of what is sent to agent `self` alone (partition "to.<id>"), made once.
  void direct_subscriber_for(AgentIndex self) {
    if (self >= team.agents.size())
      throw std::out_of_range("direct subscription: no agent " + std::to_string(self));
    std::unique_lock<std::shared_mutex> exclusive(entities);
    if (direct_self && *direct_self != self)
      throw std::logic_error("direct subscriptions for two agents");
    if (direct_subscriber) return;
    direct_self = self;
    direct_subscriber = create_direct_subscriber();
    if (!direct_subscriber) {
      direct_self.reset();
      throw std::runtime_error("cannot create the subscriber of what is sent to " +
                               team.agents[self].id);
    }
  }

  // Subscribes to direct topic T. Refused (DDS Security: credentials whose permissions predate
  // the topic): as if never subscribed, so that a rejoin does not try again; false, or a throw
  // when `required`.
  template <Topic T, typename Handler>
  bool subscribe_direct(AgentIndex self, Handler h, bool required) {
    direct_subscriber_for(self);
    if (endpoints[static_cast<int>(T)].reader)
      throw std::logic_error(std::string("subscribed twice to ") + topic_name(T));
    bool subscribed = false;
    try {
      subscribed = subscribe<T>(std::move(h), required) != nullptr;
    } catch (...) {
      forget_direct<T>();
      throw;
    }
    if (!subscribed) forget_direct<T>();
    return subscribed;
  }

  // A refused direct subscription: its listener, and the direct subscriber if nothing else uses it.
  template <Topic T>
  void forget_direct() {
    std::unique_lock<std::shared_mutex> exclusive(entities);
    endpoints[static_cast<int>(T)].listener.reset();
    bool other = false;
    for (const auto& d : kTopics)
      other = other ||
              (is_direct(d.topic) && d.topic != T && endpoints[static_cast<int>(d.topic)].reader);
    if (!other) {
      participant->delete_subscriber(direct_subscriber);
      direct_subscriber = nullptr;
      direct_self.reset();
    }
  }

  // nullptr when `required` is false and the middleware refuses the reader.
  template <Topic T, typename Core>
  ValidatingListener<T, Core>* subscribe(std::function<void(const Core&)> handler,
                                         bool required = true) {
    std::shared_lock<std::shared_mutex> shared(entities);
    std::lock_guard<std::mutex> lock(mutex);
    Endpoint& e = endpoints[static_cast<int>(T)];
    if (e.reader) throw std::logic_error(std::string("subscribed twice to ") + topic_name(T));
    const fdds::DataReaderQos qos = reader_qos<T>();
    auto listener = std::make_unique<ValidatingListener<T, Core>>(
        converter, std::move(handler), reject, own,
        [this](const std::string& writer, bool alive) {
          if constexpr (T == Topic::CoordinatorStatus) {
            if (alive) return;
            std::function<void(const std::string&)> lost;
            {
              std::lock_guard<std::mutex> l(callback_mutex);
              lost = coordinator_lost;
            }
            if (lost) lost(writer);
            return;
          }
          std::function<void(const std::string&, std::optional<AgentIndex>)> lost;
          std::optional<AgentIndex> agent;
          {
            std::lock_guard<std::mutex> l(callback_mutex);
            lost = alive ? agent_back : agent_lost;
            auto it = status_writers.find(writer);
            if (it != status_writers.end()) agent = it->second;
          }
          if (lost) lost(writer, agent);
        },
        [this](const std::string& writer, const Core& value) { remember_writer(writer, value); },
        [this](const eprosima::fastrtps::rtps::GuidPrefix_t& sender) { count<T>(sender); },
        security.enabled ? &security : nullptr);
    listener->set_incompatible([this](fdds::QosPolicyId_t p) { incompatible_qos(T, false, p); });
    auto* raw = listener.get();
    e.listener = std::move(listener);
    if (!create_reader<T>(qos, required)) {
      e.listener.reset();
      return nullptr;
    }
    return raw;
  }

  template <Topic T>
  fdds::DataReaderQos reader_qos() {
    fdds::DataReaderQos qos;
    if (subscriber->get_datareader_qos_from_profile(profile_of(T), qos) !=
        ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("QoS profile " + profile_of(T) + " missing from " +
                               options.qos_file);
    }
    if (options.transport == Transport::Udp) qos.data_sharing().off();
    xcdr1_only(qos);
    scale_liveliness(qos, liveliness_scale(team.agents.size()));
    return qos;
  }

  // Agent topics go through the per-agent partitions when secured.
  fdds::Subscriber* subscriber_for(Topic t) {
    if (is_direct(t)) return direct_subscriber;
    return detail::is_agent_topic(t) && agent_subscriber ? agent_subscriber : subscriber;
  }

  // `required`: a reader the middleware refuses throws; otherwise it returns false.
  template <Topic T>
  bool create_reader(const fdds::DataReaderQos& qos, bool required = true) {
    Endpoint& e = endpoints[static_cast<int>(T)];
    e.reader = subscriber_for(T)->create_datareader(topic<T>(), qos, e.listener.get());
    if (!e.reader && required)
      throw std::runtime_error(std::string("cannot create a reader of ") + topic_name(T));
    return e.reader != nullptr;
  }

  // One more sample of `T` delivered from `sender` (accepted_by_sender).
  template <Topic T>
  void count(const eprosima::fastrtps::rtps::GuidPrefix_t& sender) {
    std::lock_guard<std::mutex> l(callback_mutex);
    auto [it, fresh] = sender_index.try_emplace(sender, senders.size());
    if (fresh) senders.push_back({to_text(sender), {}});
    ++senders[it->second].accepted[static_cast<int>(T)];
  }

  // Which agent an agent-status writer speaks for (to name the agent whose liveliness is lost).
  template <typename Core>
  void remember_writer(const std::string& writer, const Core& value) {
    if constexpr (std::is_same_v<Core, AgentStatus>) {
      std::lock_guard<std::mutex> l(callback_mutex);
      status_writers[writer] = value.agent;
    } else {
      (void)writer;
      (void)value;
    }
  }

  const Scenario& team;
  Converter converter;
  BusOptions options;
  RejectionHandler reject;
  // Held shared by whoever uses the entities, exclusively by rejoin(); taken before `mutex`.
  std::shared_mutex entities;
  std::mutex mutex;
  fdds::DomainParticipantQos participant_qos;
  eprosima::fastrtps::rtps::GuidPrefix_t own;  // this participant's GUID prefix
  int rejoins = 0;
  detail::Security security;              // outlives the participant, whose listener it holds
  detail::ParticipantCount participants;  // the listener of an unsecured participant
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::Publisher* agent_publisher = nullptr;    // security on: agent topics, own partition
  fdds::Subscriber* agent_subscriber = nullptr;  // security on: agent topics, agent.*
  std::array<Endpoint, kTopicCount> endpoints;
  // The direct topics: a writer per agent (coordinator), by agent index; a reader in a subscriber
  // of partition "to.<self>" (agent), in endpoints[topic].
  struct DirectWriter {
    fdds::Publisher* publisher = nullptr;
    std::array<fdds::DataWriter*, kDirectCount> writers{};  // by direct_slot
  };
  std::vector<DirectWriter> direct;
  std::array<std::unique_ptr<WriterListener>, kDirectCount> direct_listeners;  // one per topic
  std::optional<AgentIndex> direct_self;
  fdds::Subscriber* direct_subscriber = nullptr;
  // Guards what reader callbacks use. Never held while calling into Fast DDS: a callback runs
  // under its reader's lock, and `mutex` is held around calls that take reader locks.
  std::mutex callback_mutex;
  std::function<void(const std::string&, std::optional<AgentIndex>)> agent_lost, agent_back;
  std::function<void(const std::string&)> coordinator_lost;
  std::function<void(Topic, const std::string&)> on_incompatible;
  std::array<std::atomic<int>, kTopicCount> incompatible{};    // remote endpoints, per topic
  std::unordered_map<std::string, AgentIndex> status_writers;  // agent status writer → its agent
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::size_t> sender_index;  // → senders
  std::vector<SenderCounts> senders;  // in the order first heard
};

Bus::Bus(const Scenario& team, BusOptions options, RejectionHandler on_reject)
    : impl_(std::make_unique<Impl>(team, std::move(options), std::move(on_reject))) {}

Bus::~Bus() = default;

void Bus::advertise(Topic t) {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  impl_->advertise(t, true, std::make_index_sequence<kTopicCount>{});
}

bool Bus::try_advertise(Topic t) {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  return impl_->advertise(t, false, std::make_index_sequence<kTopicCount>{});
}

int Bus::incompatible_endpoints(Topic t) const {
  return impl_->incompatible[static_cast<int>(t)].load();
}

void Bus::on_incompatible_qos(std::function<void(Topic, const std::string&)> handler) {
  std::lock_guard<std::mutex> l(impl_->callback_mutex);
  impl_->on_incompatible = std::move(handler);
}

void Bus::on_reader_matched(Topic t, std::function<void()> handler) {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto& e = impl_->endpoints[static_cast<int>(t)];
  if (e.writer_listener) e.writer_listener.swap(e.retired.emplace_back());
  e.writer_listener = impl_->writer_listener(t, std::move(handler));
  if (e.writer) e.writer->set_listener(e.writer_listener.get(), Impl::writer_status());
}

bool Bus::publish(const TaskRequest& m) {
  return impl_->publish<Topic::TaskRequests>(m);
}
bool Bus::unregister_task(std::uint64_t task_id) {
  return impl_->unregister<Topic::TaskRequests>(task_id);
}

bool Bus::unregister_announcement(std::uint64_t task_id) {
  return impl_->unregister<Topic::Announcements>(task_id);
}

bool Bus::unregister_preference(std::uint64_t task_id, const std::string& agent_id) {
  return impl_->unregister<Topic::Preferences>(task_id, agent_id);
}
bool Bus::publish(const TaskAnnouncement& m) {
  return impl_->publish<Topic::Announcements>(m);
}
bool Bus::publish(const Preference& m) {
  return impl_->publish<Topic::Preferences>(m);
}
bool Bus::publish(const Assignment& m) {
  return publish(std::vector<Assignment>{m});
}
bool Bus::publish(const Outcome& m) {
  return publish(std::vector<Outcome>{m});
}

namespace {

// Splits a batch at the IDL bound of its sequence; `publish` sends one part.
template <typename Core, typename Publish>
bool in_parts(const std::vector<Core>& batch, Publish publish) {
  constexpr std::size_t kMax = kMaxBatch;  // sequence<..., 64> in idl/trustalloc.idl
  if (batch.empty()) return true;
  if (batch.size() <= kMax) return publish(batch);  // one part: no copy
  bool ok = true;
  for (std::size_t k = 0; k < batch.size(); k += kMax) {
    const std::vector<Core> part(
        batch.begin() + static_cast<std::ptrdiff_t>(k),
        batch.begin() + static_cast<std::ptrdiff_t>(std::min(batch.size(), k + kMax)));
    ok = publish(part) && ok;
  }
  return ok;
}

}  // namespace

bool Bus::publish(const std::vector<Assignment>& batch) {
  return in_parts(batch,
                  [this](const auto& part) { return impl_->publish<Topic::Assignments>(part); });
}

bool Bus::publish(const std::vector<Outcome>& batch) {
  return in_parts(batch,
                  [this](const auto& part) { return impl_->publish<Topic::Outcomes>(part); });
}

bool Bus::publish_direct(AgentIndex assignee, const std::vector<Assignment>& batch) {
  return in_parts(batch, [this, assignee](const auto& part) {
    return impl_->publish_direct<Topic::DirectAssignments>(assignee, part);
  });
}

bool Bus::publish_direct(AgentIndex party, const negotiation::Call& call) {
  return impl_->publish_direct<Topic::DirectCalls>(party, call);
}
bool Bus::publish(const BeliefUpdate& m) {
  return impl_->publish<Topic::Beliefs>(m);
}
bool Bus::publish(const AgentStatus& m) {
  return impl_->publish<Topic::AgentStatus>(m);
}
bool Bus::publish(const CoordinatorStatus& m) {
  return impl_->publish<Topic::CoordinatorStatus>(m);
}
bool Bus::publish(const negotiation::Call& m) {
  return impl_->publish<Topic::NegotiationCalls>(m);
}
bool Bus::publish(const negotiation::Reply& m) {
  return impl_->publish<Topic::NegotiationReplies>(m);
}
bool Bus::publish(const negotiation::Transcript& m) {
  return impl_->publish<Topic::NegotiationTranscripts>(m);
}
bool Bus::publish(const std::vector<TaskResult>& batch) {
  return in_parts(batch, [this](const auto& part) { return impl_->publish<Topic::Results>(part); });
}
bool Bus::publish_team(const std::string& coordinator_id) {
  return impl_->publish<Topic::Team>(TeamCard{coordinator_id});
}
bool Bus::publish(const TaskResult& m) {
  return publish(std::vector<TaskResult>{m});
}

void Bus::on_task_request(std::function<void(const TaskRequest&)> h) {
  impl_->subscribe<Topic::TaskRequests>(std::move(h));
}
void Bus::on_announcement(std::function<void(const TaskAnnouncement&)> h) {
  impl_->subscribe<Topic::Announcements>(std::move(h));
}
void Bus::on_preference(std::function<void(const Preference&)> h) {
  impl_->subscribe<Topic::Preferences>(std::move(h));
}
void Bus::on_assignment(std::function<void(const Assignment&)> h) {
  impl_->subscribe<Topic::Assignments>(std::move(h));
}
void Bus::on_outcome(std::function<void(const Outcome&)> h) {
  impl_->subscribe<Topic::Outcomes>(std::move(h));
}
void Bus::on_beliefs(std::function<void(const BeliefUpdate&)> h) {
  impl_->subscribe<Topic::Beliefs>(std::move(h));
}
void Bus::on_team(std::function<void(const HeardTeam&)> h) {
  impl_->subscribe<Topic::Team>(std::move(h));
}

void Bus::on_coordinator_status(std::function<void(const CoordinatorStatus&)> h) {
  impl_->subscribe<Topic::CoordinatorStatus>(std::move(h));
}

void Bus::on_negotiation_call(std::function<void(const negotiation::Call&)> h) {
  impl_->subscribe<Topic::NegotiationCalls>(std::move(h));
}
void Bus::on_negotiation_reply(std::function<void(const negotiation::Reply&)> h) {
  impl_->subscribe<Topic::NegotiationReplies>(std::move(h));
}
void Bus::on_negotiation_transcript(std::function<void(const negotiation::Transcript&)> h) {
  impl_->subscribe<Topic::NegotiationTranscripts>(std::move(h));
}
void Bus::on_result(std::function<void(const TaskResult&)> h) {
  impl_->subscribe<Topic::Results>(std::move(h));
}

void Bus::on_direct_assignment(AgentIndex self, std::function<void(const Assignment&)> h) {
  impl_->subscribe_direct<Topic::DirectAssignments>(self, std::move(h), true);
}

void Bus::on_direct_call(AgentIndex self, std::function<void(const negotiation::Call&)> h) {
  impl_->subscribe_direct<Topic::DirectCalls>(self, std::move(h), true);
}

bool Bus::try_on_direct_assignment(AgentIndex self, std::function<void(const Assignment&)> h) {
  return impl_->subscribe_direct<Topic::DirectAssignments>(self, std::move(h), false);
}

bool Bus::try_on_direct_call(AgentIndex self, std::function<void(const negotiation::Call&)> h) {
  return impl_->subscribe_direct<Topic::DirectCalls>(self, std::move(h), false);
}

void Bus::on_agent_status(std::function<void(const AgentStatus&)> h) {
  impl_->subscribe<Topic::AgentStatus>(std::move(h));
}

void Bus::on_agent_lost(
    std::function<void(const std::string&, std::optional<AgentIndex>)> handler) {
  std::lock_guard<std::mutex> lock(impl_->callback_mutex);
  impl_->agent_lost = std::move(handler);
}

void Bus::on_agent_back(
    std::function<void(const std::string&, std::optional<AgentIndex>)> handler) {
  std::lock_guard<std::mutex> lock(impl_->callback_mutex);
  impl_->agent_back = std::move(handler);
}

void Bus::on_coordinator_lost(std::function<void(const std::string&)> handler) {
  std::lock_guard<std::mutex> lock(impl_->callback_mutex);
  impl_->coordinator_lost = std::move(handler);
}

void Bus::assert_liveliness() {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& e : impl_->endpoints) {
    if (e.writer && e.writer->get_qos().liveliness().kind == fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS) {
      e.writer->assert_liveliness();
    }
  }
}

namespace {

// The readers matched with each agent's writer of direct topic `t`, in team order (0 for an
// agent without one). The caller holds the bus's locks.
template <typename Direct>
std::vector<int> direct_matches(const std::vector<Direct>& direct, Topic t) {
  std::vector<int> counts;
  for (const auto& d : direct) {
    fdds::PublicationMatchedStatus status;
    fdds::DataWriter* w = d.writers[direct_slot(t)];
    const bool ok = w && w->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK;
    counts.push_back(ok ? status.current_count : 0);
  }
  return counts;
}

}  // namespace

int Bus::matched_readers(Topic t) const {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (is_direct(t)) {
    const auto counts = direct_matches(impl_->direct, t);
    return std::accumulate(counts.begin(), counts.end(), 0);
  }
  const auto& e = impl_->endpoints[static_cast<int>(t)];
  if (!e.writer) return 0;
  fdds::PublicationMatchedStatus status;
  e.writer->get_publication_matched_status(status);
  return status.current_count;
}

int Bus::agents_reached(Topic t) const {
  if (!is_direct(t)) throw std::logic_error("agents_reached: not a direct topic");
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto counts = direct_matches(impl_->direct, t);
  return static_cast<int>(std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; }));
}

int Bus::matched_writers(Topic t) const {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto& e = impl_->endpoints[static_cast<int>(t)];
  if (!e.reader) return 0;
  fdds::SubscriptionMatchedStatus status;
  e.reader->get_subscription_matched_status(status);
  return status.current_count;
}

bool Bus::holds_instance(Topic t, std::uint64_t task_id, const std::string& agent_id) const {
  switch (t) {
    case Topic::TaskRequests:
      return impl_->holds<Topic::TaskRequests>(task_id, agent_id);
    case Topic::Announcements:
      return impl_->holds<Topic::Announcements>(task_id, agent_id);
    case Topic::Preferences:
      return impl_->holds<Topic::Preferences>(task_id, agent_id);
    default:
      throw std::invalid_argument(std::string("holds_instance: ") + topic_name(t) +
                                  " is not keyed by task");
  }
}

std::string Bus::guid() const {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  return to_text(impl_->own);
}

std::size_t Bus::discovered_participants() const {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  return impl_->listener()->alive();
}

std::size_t Bus::stalled_handshakes(double patience_s, bool only_smaller) const {
  if (!impl_->security.enabled) return 0;
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  return impl_->security.writers->stalled(patience_s, only_smaller ? &impl_->own : nullptr);
}

void Bus::rejoin() {
  impl_->rejoin();
}

void Bus::unsubscribe(Topic t) {
  std::shared_lock<std::shared_mutex> shared(impl_->entities);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto& e = impl_->endpoints[static_cast<int>(t)];
  if (!e.reader) return;
  // Returns once no callback of the reader runs; then its listener can go.
  impl_->subscriber_for(t)->delete_datareader(e.reader);
  e.reader = nullptr;
  e.listener.reset();
}

int Bus::rejoins() const {
  return impl_->rejoins;
}

std::vector<SenderCounts> Bus::accepted_by_sender() const {
  std::lock_guard<std::mutex> lock(impl_->callback_mutex);
  return impl_->senders;
}

}  // namespace trustalloc::dds
