#include "security.hpp"

#include "credentials.hpp"

#include <chrono>

#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <filesystem>
#include <stdexcept>

namespace trustalloc::dds::detail {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

// The credentials of the `team status` tool are `status`'s.
std::string identity_of(const BusOptions& o) {
  if (!o.security.identity.empty()) return o.security.identity;
  if (o.participant_name == "trustalloc-status") return "status";
  return o.participant_name;
}

}  // namespace

bool is_agent_topic(Topic t) {
  return topic_info(t).partition == Partition::Agent;
}

std::string agent_partition(const std::string& id) {
  return "agent." + id;
}

void WriterPartitions::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                              rtps::WriterDiscoveryInfo&& info) {
  // Kept after the writer is removed: a sample of it may still be in a reader's history. A
  // team has few writers.
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) return;
  std::lock_guard<std::mutex> lock(mutex_);
  partitions_[info.info.guid()] = info.info.m_qos.m_partition.getNames();
}

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void WriterPartitions::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                rtps::ParticipantDiscoveryInfo&& info) {
  const auto prefix = info.info.m_guid.guidPrefix;
  const auto status = info.status;
  ParticipantCount::on_participant_discovery(nullptr, std::move(info));
  std::lock_guard<std::mutex> lock(mutex_);
  if (status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
    if (!settled_.count(prefix)) pending_.emplace(prefix, steady_seconds());
  } else if (status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
             status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    pending_.erase(prefix);
    settled_.erase(prefix);
  }
}

void WriterPartitions::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                                   rtps::ParticipantAuthenticationInfo&& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.erase(info.guid.guidPrefix);
  settled_.insert(info.guid.guidPrefix);
}

std::size_t WriterPartitions::stalled(double patience_s, const rtps::GuidPrefix_t* below) const {
  const double now = steady_seconds();
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& [prefix, since] : pending_) {
    if (now - since >= patience_s && (!below || prefix < *below)) ++n;
  }
  return n;
}

std::optional<std::vector<std::string>> WriterPartitions::of(const rtps::GUID_t& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = partitions_.find(writer);
  if (it == partitions_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Security::writer_partitions(Topic t) const {
  if (!enabled || !is_agent_topic(t)) return {};
  return {writer_partition};
}

std::vector<std::string> Security::reader_partitions(Topic t) const {
  if (!enabled || !is_agent_topic(t)) return {};
  return {"agent.*"};
}

bool Security::speaks_for(const rtps::GUID_t& writer, AgentIndex speaker) const {
  if (!enabled) return true;
  if (speaker >= agents.size() || !writers) return false;
  const auto partitions = writers->of(writer);
  // An undiscovered writer proves nothing: refused.
  return partitions && partitions->size() == 1 &&
         partitions->front() == agent_partition(agents[speaker]);
}

Security configure_security(const Scenario& team, const BusOptions& options,
                            eprosima::fastdds::dds::DomainParticipantQos& qos) {
  Security s;
  if (options.security.none) return s;
  std::string dir = options.security.credentials;
  if (dir.empty()) return s;
  s.enabled = true;
  s.identity = identity_of(options);
  s.writer_partition = agent_partition(
      options.security.partition_of.empty() ? s.identity : options.security.partition_of);
  for (const auto& a : team.agents) s.agents.push_back(a.id);
  s.writers = std::make_unique<WriterPartitions>();

  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(
        "DDS Security: " + dir +
        ": not a directory of credentials (make one with `trustalloc security init`)");
  }
  if (!std::filesystem::is_directory(dir + "/" + s.identity)) {
    throw std::runtime_error("DDS Security: " + dir + "/" + s.identity +
                             ": missing (no credentials for '" + s.identity + "')");
  }
  const CredentialFiles f = credential_files(dir, s.identity);
  check_credentials(f);

  auto absolute = [](const std::string& p) {
    return "file://" +
           std::filesystem::absolute(p).lexically_normal().string();  // file:///abs/path
  };
  auto& props = qos.properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", absolute(f.identity_ca));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", absolute(f.certificate));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", absolute(f.private_key));
  // Revoked members (`trustalloc security revoke`): their handshakes fail against us.
  if (!f.crl.empty())
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", absolute(f.crl));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                     absolute(f.permissions_ca));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                     absolute(f.governance));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                     absolute(f.permissions));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return s;
}

}  // namespace trustalloc::dds::detail
