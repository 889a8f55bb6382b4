#pragma once
/// Raw round trips on the team's transport and QoS: the baseline that `trustalloc bench e2e`
/// compares the team's allocation latency against. Secured (options.security.credentials set,
/// with the pair's identities: issue_credentials' `ping_pair`), the same two hops under the
/// team's DDS Security protection: what security adds to a one-sample hop by itself.

#include "trustalloc/dds/bus.hpp"

#include <memory>
#include <vector>

namespace trustalloc::dds {

/// The pair's topics.
inline constexpr const char* kPingTopic = "trustalloc/ping";
inline constexpr const char* kPongTopic = "trustalloc/pong";
/// The identities of a secured pair (credentials DIR/bench-ping/, DIR/bench-pong/).
inline constexpr const char* kPingIdentity = "bench-ping";
inline constexpr const char* kPongIdentity = "bench-pong";

/// One end of a ping-pong pair on topics trustalloc/ping and trustalloc/pong.
class PingEndpoint {
 public:
  enum class Role {
    Ping,  ///< sends pings, times the pongs
    Pong,  ///< answers every ping until destroyed
  };
  /// Joins the domain in `role`, secured when options.security.credentials is set (identity
  /// kPingIdentity or kPongIdentity unless options.security.identity says otherwise). Throws
  /// std::runtime_error on failure (for credentials: the file and what is wrong).
  PingEndpoint(Role role, const BusOptions& options);
  ~PingEndpoint();
  PingEndpoint(const PingEndpoint&) = delete;
  PingEndpoint& operator=(const PingEndpoint&) = delete;

  /// Waits until the other end is matched both ways.
  bool wait_matched(double timeout_seconds);
  /// Ping role: `samples` round trips, one at a time; microseconds each. A ping without an
  /// answer within `timeout_seconds` ends the measurement early.
  std::vector<double> measure(int samples, double timeout_seconds);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trustalloc::dds
