#pragma once
/// Making a team's DDS Security credentials with the openssl command (docs/security.md):
/// `trustalloc security init` (two CAs, a key and certificate per participant, the signed
/// governance, the signed least-privilege permissions of each, from the topic table kTopics) and
/// `trustalloc security revoke` (the identity CA's signed revocation list). openssl runs through
/// libs/launch (no shell), its output into DIR/openssl.log.

#include "trustalloc/core/scenario.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace trustalloc::dds {

/// What `security init` makes.
struct CredentialsOptions {
  std::string team;               ///< the team's scenario file (named in messages)
  std::string out;                ///< the directory to write (created)
  int days = 365;                 ///< validity of certificates and grants (negative: expired)
  std::vector<std::string> only;  ///< reissue only these participants, with the existing CAs
  /// Also the pair that `bench e2e --security` times a secured round trip with (dds::PingEndpoint):
  /// kPingIdentity, which publishes kPingTopic and reads kPongTopic, and kPongIdentity, the
  /// reverse; nothing else. Not part of a team's credentials otherwise.
  bool ping_pair = false;
  std::string organisation = "trustalloc";
  std::string country = "ES";
};

/// What `issue_credentials` wrote.
struct IssuedCredentials {
  std::vector<std::string> participants;  ///< whose key, certificate and permissions, in order
  std::filesystem::path ca_dir;           ///< out/ca/, the CA keys
};

/// Writes the credentials of every participant of `team` (its agents, coordinator,
/// coordinator-standby, task-source, status; with `ping_pair` the bench's pair) into options.out,
/// with new CAs and governance; with `only`, those participants' alone, with the CAs already there.
/// Throws std::runtime_error ("security init: ...") on an agent id that cannot be a participant, an
/// `only` that is not one, a missing CA, or an openssl that failed (with the end of its log).
IssuedCredentials issue_credentials(const Scenario& team, const CredentialsOptions& options);

/// What `security revoke` revokes.
struct RevocationOptions {
  std::string credentials;       ///< the directory of `issue_credentials` (with its ca/)
  std::vector<std::string> ids;  ///< the members to revoke
  int days = 365;                ///< validity of the revocation list
};

/// The identity CA revokes the members' certificates and signs the list of every certificate
/// revoked so far, DIR/identity_crl.pem, which every service loads (a revoked member's
/// handshakes fail against it). openssl's CA database lives in DIR/ca/ beside the CA keys.
/// Returns the list's path; throws std::runtime_error ("security revoke: ...") on a missing CA
/// or member, or an openssl that failed.
std::filesystem::path revoke_credentials(const RevocationOptions& options);

}  // namespace trustalloc::dds
