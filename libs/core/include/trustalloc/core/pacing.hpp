#pragma once
/// When to send what accumulates between two samples: a coordinator's results, an agent's belief
/// delta. Each sample costs every reader a wake-up and, secured, two decryptions (a submessage
/// and its timestamp), so a busy pipelined team sends several in one; nothing waits when a
/// decision rests on it.
///
/// Usage:
///   Pacing p = pipelined_pacing(scenario, 0.005);
///   if (p.due(now, held)) { send(); p.sent(now); }   // else by p.next_in(now) seconds

#include "trustalloc/core/scenario.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace trustalloc {

struct Pacing {
  /// At most one sample this often (seconds), the first after a quiet spell at once; 0: every
  /// time.
  double period = 0.0;
  /// This many held items go at once, whatever the period.
  std::uint64_t batch = std::numeric_limits<std::uint64_t>::max();
  double last = -std::numeric_limits<double>::infinity();  ///< when the last sample went

  /// Whether `held` items (at least one) go now.
  bool due(double now, std::uint64_t held) const {
    return period <= 0 || held >= batch || now - last >= period;
  }
  /// Seconds until what is held is due.
  double next_in(double now) const { return std::max(0.0, last + period - now); }
  void sent(double now) { last = now; }
};

/// A pipelined team (max_in_flight > 1, a view may lag `staleness` S ≥ 4 outcomes, no time):
/// what the views rest on waits up to `period` or S/4 items, so that the coordinator's results
/// and an agent's delta together keep a view within S/2 of the ledger plus their transit. Any
/// other team: at once (Pacing{}).
inline Pacing pipelined_pacing(const Scenario& s, double period) {
  if (s.team.max_in_flight <= 1 || s.team.staleness < 4 || s.time) return {};
  Pacing p;
  p.period = period;
  p.batch = static_cast<std::uint64_t>(s.team.staleness / 4);
  return p;
}

}  // namespace trustalloc
