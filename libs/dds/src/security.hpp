#pragma once
// DDS Security for the bus (docs/security.md): the participant properties of the builtin
// plugins, the checks of the credentials before the participant is created (Fast DDS itself
// only says "initialization error"), and the per-agent partitions that make an agent publish
// outcomes, preferences, beliefs, status and negotiation replies only as itself.

#include "participants.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace trustalloc::dds::detail {

/// The topics an agent publishes in its own name: in its partition when security is on.
bool is_agent_topic(Topic t);
/// "agent.<id>": the partition only agent `id`'s permissions let it publish in.
std::string agent_partition(const std::string& id);

/// The secured participant's listener. Remembers the partitions of every remote writer as
/// discovery reports it, so that a reader can tell in whose partition a sample was written; and
/// which discovered participants have not finished authentication (Bus::stalled_handshakes).
class WriterPartitions : public ParticipantCount {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  /// The partitions of `writer`, when it was discovered.
  std::optional<std::vector<std::string>> of(const eprosima::fastrtps::rtps::GUID_t& writer) const;
  /// Participants discovered at least `patience_s` ago whose authentication has neither passed
  /// nor failed; with `below`, only those whose GUID prefix is smaller than it.
  std::size_t stalled(double patience_s, const eprosima::fastrtps::rtps::GuidPrefix_t* below) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::vector<std::string>> partitions_;
  // Discovered and not yet authenticated (nor refused): when it was discovered (steady clock).
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, double> pending_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> settled_;  // authenticated or refused
};

/// What a secured bus does differently; `enabled` false: nothing.
struct Security {
  bool enabled = false;
  std::string identity;                       ///< whose credentials
  std::string writer_partition;               ///< where this bus's writers of agent topics go
  std::vector<std::string> agents;            ///< the team's agent ids, by index
  std::unique_ptr<WriterPartitions> writers;  ///< the participant's listener

  /// The partition list of this bus's writers of `t` (empty: the default partition).
  std::vector<std::string> writer_partitions(Topic t) const;
  /// The partition list of this bus's readers of `t`.
  std::vector<std::string> reader_partitions(Topic t) const;
  /// True when a sample in agent `speaker`'s name may come from `writer`: it was written in
  /// that agent's partition (always true when security is off).
  bool speaks_for(const eprosima::fastrtps::rtps::GUID_t& writer, AgentIndex speaker) const;
};

/// Decides whether the bus is secured (options, else the team's setting), checks every file
/// (present, readable, parseable, in its validity period, the key matching the certificate, the
/// certificate signed by the identity CA, the signed documents by the permissions CA) and adds
/// the plugin properties to `qos`. Throws std::runtime_error naming the file and what is wrong.
Security configure_security(const Scenario& team, const BusOptions& options,
                            eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace trustalloc::dds::detail

namespace trustalloc::dds::detail {

/// In whose name a sample of an agent topic speaks.
inline AgentIndex speaker(const Outcome& v) {
  return v.agent;
}
inline AgentIndex speaker(const Preference& v) {
  return v.agent;
}  ///< @copydoc speaker(const Outcome&)
inline AgentIndex speaker(const BeliefUpdate& v) {
  return v.agent;
}  ///< @copydoc speaker(const Outcome&)
inline AgentIndex speaker(const AgentStatus& v) {
  return v.agent;
}  ///< @copydoc speaker(const Outcome&)
inline AgentIndex speaker(const negotiation::Reply& v) {
  return v.party;
}  ///< @copydoc speaker(const Outcome&)

/// True when a received sample of `T` may be delivered: any sample of a topic that is not an
/// agent's, and an agent's only from a writer in that agent's partition.
template <Topic T, typename Core>
bool authorised(const Security& s, const eprosima::fastrtps::rtps::GUID_t& writer,
                const Core& value) {
  if constexpr (T == Topic::Outcomes || T == Topic::Preferences || T == Topic::Beliefs ||
                T == Topic::AgentStatus || T == Topic::NegotiationReplies) {
    return s.speaks_for(writer, speaker(value));
  } else {
    (void)s;
    (void)writer;
    (void)value;
    return true;
  }
}

}  // namespace trustalloc::dds::detail
