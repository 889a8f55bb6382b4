#pragma once
/// How a team is deployed, beside what it is: the faults `team run` injects, the hostile
/// processes it starts, the DDS Security credentials. Read from the same scenario file as the
/// scenario (docs/scenarios.md), but no concern of the core: `config::load_scenario_file`.

#include <optional>
#include <string>
#include <vector>

namespace trustalloc {

/// A fault that `team run` injects: kill -9 a process (and perhaps restart it), or cut the
/// network link of the host an agent runs on. Times are seconds after `team run` started the
/// team's processes.
struct FaultSpec {
  enum class Kind {
    KillAgent,        ///< SIGKILL the agent `target`; restart it after `restart_after` if set
    KillCoordinator,  ///< SIGKILL the primary coordinator (a standby takes over)
    CutLink,          ///< take the link of `target`'s host down for `duration` seconds
  };
  Kind kind = Kind::KillAgent;          ///< what happens
  std::string target;                   ///< an agent id; "coordinator" for KillCoordinator
  double at = 0.0;                      ///< when, in seconds
  std::optional<double> restart_after;  ///< KillAgent: seconds until the restart; unset: never
  double duration = 0.0;                ///< CutLink: seconds until the link is restored
  int line = 0;                         ///< where it was written (1-based; 0 when unknown)
};

/// A hostile process that `team run` starts beside the team (`trustalloc rogue`): it tries to
/// read the team and to forge task requests, assignments, coordinator status and outcomes in
/// `victim`'s name; the summary reports what the team accepted from it (`rogue_accepted`).
struct AdversarySpec {
  enum class Kind {
    Intruder,  ///< joins without credentials
    Impostor,  ///< joins with the credentials of agent `as` and speaks in `victim`'s name
  };
  Kind kind = Kind::Intruder;  ///< who it is
  std::string as;              ///< Impostor: whose credentials it holds (an agent id)
  std::string victim;          ///< the agent it speaks for; empty: the first agent that is not `as`
  double at = 1.0;             ///< when it starts, seconds after the team's processes
  double duration = 4.0;       ///< how long it keeps trying, in seconds
  int line = 0;                ///< where it was written (1-based; 0 when unknown)
};

/// DDS Security of a team (docs/security.md): every service joins with its own credentials.
struct SecuritySpec {
  /// What `trustalloc security init` wrote: identity_ca.pem, permissions_ca.pem,
  /// governance.p7s and one directory per participant (cert.pem, key.pem, permissions.p7s).
  std::string credentials;
};

/// Everything of a scenario file that is about running it, not about the team.
struct Deployment {
  std::vector<FaultSpec> faults;           ///< what `team run` injects, in file order
  std::vector<AdversarySpec> adversaries;  ///< hostile processes `team run` starts beside the team
  std::optional<SecuritySpec> security;    ///< DDS Security; unset: a plain (unprotected) team

  /// The credentials directory; empty for a plain team.
  std::string credentials() const { return security ? security->credentials : std::string(); }
};

}  // namespace trustalloc
