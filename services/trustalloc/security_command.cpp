// `trustalloc security init` and `security revoke`: the options of dds::issue_credentials and
// dds::revoke_credentials (libs/dds, docs/security.md), and what they print.
#include "commands.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/issue_credentials.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace trustalloc::cli {
namespace {

int run_init(const dds::CredentialsOptions& o) {
  const dds::IssuedCredentials issued = dds::issue_credentials(config::load_scenario(o.team), o);
  std::cout << fmt::format("security init: {} participant(s) in {}: {}\n",
                           issued.participants.size(), o.out, fmt::join(issued.participants, ", "));
  if (o.only.empty()) {
    std::cout
        << "the CA keys are in " << issued.ca_dir.string()
        << "/: keep them off the team's machines (they are needed only to issue credentials)\n";
  }
  return kOk;
}

int run_revoke(const dds::RevocationOptions& o) {
  const auto crl = dds::revoke_credentials(o);
  std::cout << fmt::format(
      "security revoke: {} revoked; {} now lists every certificate revoked so far.\n"
      "Copy it into the credentials directory of every member and restart them: from then "
      "on they refuse the revoked ones. Issue a replacement with `security init --only ID`.\n",
      fmt::join(o.ids, ", "), crl.string());
  return kOk;
}

}  // namespace

Action add_security(CLI::App& app) {
  CLI::App* security =
      app.add_subcommand("security", "DDS Security credentials of a team (docs/security.md)");
  security->require_subcommand(1);
  auto o = std::make_shared<dds::CredentialsOptions>();
  CLI::App* init =
      security->add_subcommand("init",
                               "Create the identity and permissions CAs, a key and certificate per "
                               "participant (every agent, "
                               "coordinator, coordinator-standby, task-source, status), the signed "
                               "governance and the signed "
                               "least-privilege permissions of each, with the openssl command");
  init->add_option("--team", o->team, "Team scenario file")->required()->check(CLI::ExistingFile);
  init->add_option("--out", o->out, "Directory to write (created)")->required();
  init->add_option(
          "--days", o->days,
          "Validity of the certificates and grants in days (negative: already expired, for tests)")
      ->capture_default_str()
      ->check(CLI::Range(-3650, 36500));
  init->add_option(
      "--only", o->only,
      "Reissue only these participants' key, certificate and permissions with the existing CAs "
      "(repeatable)");
  auto r = std::make_shared<dds::RevocationOptions>();
  CLI::App* revoke = security->add_subcommand(
      "revoke",
      "Revoke members' certificates with the identity CA of `security init` and write the signed "
      "revocation list DIR/identity_crl.pem, which every service loads at start");
  revoke
      ->add_option("--credentials", r->credentials,
                   "Credentials directory of `security init` (with its ca/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  revoke->add_option("--id", r->ids, "Member to revoke (repeatable)")->required();
  revoke->add_option("--days", r->days, "Validity of the revocation list in days")
      ->capture_default_str()
      ->check(CLI::Range(1, 36500));
  return [o, r, revoke] { return revoke->parsed() ? run_revoke(*r) : run_init(*o); };
}

}  // namespace trustalloc::cli
