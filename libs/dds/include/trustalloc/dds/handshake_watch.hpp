#pragma once
/// A secured team's way past a Fast DDS 2.9 limitation: when several participants start at once
/// on a busy machine, a DDS Security handshake whose messages were lost is never completed, and
/// that pair of processes never hears each other (measured: 10-agent teams, docs/security.md).
/// While a process (a service, a bench, a rogue) has not started its work, it checks its
/// handshakes on every tick; one that has stalled makes it leave the domain and join again as a
/// new participant (Bus::rejoin), which restarts every handshake. Of two participants that both
/// see their handshake stalled, the one with the larger GUID prefix acts after `patience`, the
/// other after twice that.

#include "trustalloc/dds/bus.hpp"

#include <spdlog/logger.h>

namespace trustalloc::dds {

class HandshakeWatch {
 public:
  /// `patience`: seconds a handshake may take (on this machine every one that completes does
  /// so within ~3 s of discovery); `max_rejoins`: how often at most.
  explicit HandshakeWatch(double patience = 6.0, int max_rejoins = 3)
      : patience_(patience), max_rejoins_(max_rejoins) {}
  /// Call from the process's event thread (not a DDS handler) while it has not started its
  /// work; `now` in seconds (monotonic). True when it rejoined.
  bool check(Bus& bus, double now, spdlog::logger& log);
  /// True when no handshake is open, or `wait` seconds after the first check() (in a team of
  /// 10, Fast DDS leaves some open for good). Always true without DDS Security.
  bool settled(const Bus& bus, double now, double wait = 10.0) const {
    return bus.stalled_handshakes(0.0) == 0 || (first_ >= 0 && now - first_ > wait);
  }

 private:
  double patience_;
  int max_rejoins_;
  double since_ = -1.0;  // the last rejoin, or the first check
  double first_ = -1.0;  // the first check
};

}  // namespace trustalloc::dds
