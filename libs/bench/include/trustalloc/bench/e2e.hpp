#pragma once
/// `trustalloc bench e2e`: in one run on one transport, a raw Fast DDS ping-pong between two
/// processes interleaved with the team's allocation latency (task published → assignment
/// received) with N agent processes, then sustained throughput with 10 agents.

#include <nlohmann/json.hpp>

#include <string>

namespace trustalloc::bench {

/// What `bench e2e` measures.
struct E2eOptions {
  int agents = 10;                    ///< agents in the latency team
  int samples = 500;                  ///< round trips and allocations measured
  int throughput_tasks = 5000;        ///< tasks of the throughput run
  int throughput_agents = 10;         ///< agents of the throughput team
  int domain = 140;                   ///< the first of the DDS domain ids used: three, four
                                      ///< with `security` (the secured round trip's)
  std::string transport = "default";  ///< default | udp
  bool security = false;              ///< measure a plain and a secured team, one after the other
};

/// Runs the bench with its processes (the pong, the teams: binaries beside this executable) in
/// a temporary directory, removed afterwards unless TRUSTALLOC_BENCH_KEEP is set. SIGINT and
/// SIGTERM stop it (an exception) with every process it started. With `security`, the plain
/// and the secured measurement under "plain" and "secure", and their ratios; the secured half
/// also times the ping-pong secured as the team is (`rtt_secured_*`).
nlohmann::ordered_json run_e2e(const E2eOptions& options);

/// The result as the text `bench e2e` prints.
std::string e2e_text(const E2eOptions& options, const nlohmann::ordered_json& result);

/// The echoing end of the round-trip measurement, `bench pong`, which `run_e2e` starts.
struct PongOptions {
  int domain = 140;
  std::string transport = "default";
  std::string credentials;  ///< secured as kPongIdentity of these credentials; empty: plain
};

/// Echoes pings on the domain until SIGINT or SIGTERM.
void run_pong(const PongOptions& options);

}  // namespace trustalloc::bench
