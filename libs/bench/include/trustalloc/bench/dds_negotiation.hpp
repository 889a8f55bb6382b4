#pragma once
/// The DDS transport of `trustalloc negotiate` (and the rig of `bench negotiation`): the mediator
/// and every party on their own DDS participants in this process, on a private domain, in real
/// time.

#include "trustalloc/core/negotiation_script.hpp"

#include <memory>

namespace trustalloc::bench {

/// The mediator and one participant per party of a script, discovered once; each run() is one
/// negotiation of the script's task from fresh parties.
class DdsNegotiation {
 public:
  /// Joins `domain` and waits until every participant hears every other (30 s at most).
  DdsNegotiation(const negotiation::Script& script, int domain);
  ~DdsNegotiation();
  /// Negotiates task `task_id`; returns the mediator's transcript (times in seconds from the
  /// start of this negotiation), including replies that arrived after the decision.
  negotiation::Transcript run(std::uint64_t task_id);
  /// Seconds to wait after a decision for late replies (default 0.3; 0 for benchmarks).
  void set_late_grace(double seconds);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `script` over DDS on `domain` and returns the mediator's transcript.
negotiation::Transcript run_script_over_dds(const negotiation::Script& script, int domain);

}  // namespace trustalloc::bench
