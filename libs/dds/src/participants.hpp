#pragma once
// The remote participants a participant has discovered: its listener counts them
// (Bus::discovered_participants; Fast DDS 2.9 does not implement get_discovered_participants).

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <mutex>
#include <set>

namespace trustalloc::dds::detail {

class ParticipantCount : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT) {
      alive_.insert(info.info.m_guid.guidPrefix);
    } else if (info.status == Info::REMOVED_PARTICIPANT ||
               info.status == Info::DROPPED_PARTICIPANT) {
      alive_.erase(info.info.m_guid.guidPrefix);
    }
  }
  /// Forgets every participant (before the participant joins the domain again).
  void forget() {
    std::lock_guard<std::mutex> lock(mutex_);
    alive_.clear();
  }
  /// Discovered and neither removed nor dropped since.
  std::size_t alive() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return alive_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> alive_;
};

}  // namespace trustalloc::dds::detail
