#pragma once
/// `trustalloc rogue`: a hostile participant on a team's domain, to show what DDS Security stops
/// (docs/security.md); the DDS Security tests and `team run`'s adversaries start it. Without
/// credentials (an intruder), or with a team member's (an impostor), it tries to read the team
/// and to publish forged task requests, assignments, coordinator status and outcomes in another
/// agent's name (from its own partition, and from the victim's), and reports what it could do.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace trustalloc::bench {

/// Who the rogue is and how long it tries.
struct RogueOptions {
  std::string scenario;         ///< the team's scenario file
  std::string as;               ///< a participant whose credentials it holds (an impostor)
  bool no_credentials = false;  ///< join without any (an intruder); exactly one of this and `as`
  std::string credentials;      ///< the credentials directory instead of the scenario's
  std::string victim;           ///< whose outcomes it forges (default: an agent that is not `as`)
  int domain = 0;               ///< DDS domain id
  std::string transport = "default";  ///< default | udp
  double seconds = 4.0;               ///< how long it keeps forging
  std::uint64_t first_task = 900000;  ///< task id of its first forged task
};

/// Joins, listens, waits (at most 10 s) to be heard when it holds an agent's credentials,
/// forges every 100 ms for `seconds`, and returns its report: who it was (identity, victim,
/// its participants' GUID prefixes), what the middleware let it create, match and publish per
/// topic, the readers it got and what they received. Throws std::runtime_error when the
/// options contradict each other or the victim is not an agent.
nlohmann::json run_rogue(const RogueOptions& options);

}  // namespace trustalloc::bench
