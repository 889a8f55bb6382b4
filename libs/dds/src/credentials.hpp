#pragma once
// Checks of a participant's DDS Security files with OpenSSL, before Fast DDS sees them: Fast
// DDS reports any problem with them as "initialization error" and nothing else.

#include <string>

namespace trustalloc::dds::detail {

/// The files of one participant (docs/security.md).
struct CredentialFiles {
  std::string identity_ca;     ///< DIR/identity_ca.pem
  std::string permissions_ca;  ///< DIR/permissions_ca.pem
  std::string governance;      ///< DIR/governance.p7s
  std::string certificate;     ///< DIR/<name>/cert.pem
  std::string private_key;     ///< DIR/<name>/key.pem
  std::string permissions;     ///< DIR/<name>/permissions.p7s
  std::string crl;  ///< DIR/identity_crl.pem, when present (`trustalloc security revoke`)
};

/// The files of participant `identity` under `dir`.
CredentialFiles credential_files(const std::string& dir, const std::string& identity);

/// Throws std::runtime_error "FILE: what is wrong" at the first problem: a file missing or
/// unreadable, not PEM / S-MIME, a certificate expired or not yet valid, the key not the
/// certificate's, the certificate not signed by the identity CA, a document not signed by the
/// permissions CA, the permissions granted to another subject than the certificate's, a
/// revocation list not signed by the identity CA, or this participant's certificate revoked.
void check_credentials(const CredentialFiles& files);

}  // namespace trustalloc::dds::detail
