// `trustalloc security init` and `security revoke`: a team's DDS Security credentials, made with
// the openssl command (docs/security.md). Two CAs (identity, permissions), a key and certificate
// per participant, the signed governance document and signed least-privilege permissions per
// participant; the identity CA's revocation list.
#include "trustalloc/dds/issue_credentials.hpp"

#include "trustalloc/dds/ping.hpp"
#include "trustalloc/dds/topics.hpp"
#include "trustalloc/launch/process.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace trustalloc::dds {
namespace {

namespace fs = std::filesystem;

// The participants that are not agents, with what they publish.
const char* const kCoordinator = "coordinator";
const char* const kStandby = "coordinator-standby";
const char* const kTaskSource = "task-source";
const char* const kStatus = "status";

// The topics of each partition kind (dds::kTopics): the default partition's (the coordinator's
// and the task source's), those sent to one agent each in to.<id> (only that agent may read
// them), and those an agent publishes in its own partition agent.<id>.
std::vector<std::string> topics_of(Partition p, std::optional<Publisher> publisher = std::nullopt) {
  std::vector<std::string> names;
  for (const auto& t : kTopics) {
    if (t.partition == p && (!publisher || t.publisher == *publisher)) names.push_back(t.name);
  }
  return names;
}
const std::vector<std::string> kCoordinatorTopics = topics_of(Partition::Shared);
const std::vector<std::string> kDirectTopics = topics_of(Partition::Direct);
const std::vector<std::string> kAgentTopics = topics_of(Partition::Agent);
const std::string kStatusTopic = topic_name(Topic::CoordinatorStatus);

// Runs openssl with `args` (no shell), its output appended to `log`; throws on failure.
void openssl(const std::vector<std::string>& args, const fs::path& log) {
  launch::Child c = launch::spawn("openssl", "openssl", args, log, true);
  launch::reap(c, true);
  if (!WIFEXITED(c.status) || WEXITSTATUS(c.status) != 0) {
    std::string line = "openssl";
    for (const auto& a : args) line += " " + a;
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::string tail = text.str();
    if (tail.size() > 600) tail = tail.substr(tail.size() - 600);
    throw std::runtime_error("security init: `" + line + "` failed:\n" + tail);
  }
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("security init: cannot write " + file.string());
}

// "/C=ES/O=trustalloc/CN=alice" for openssl -subj, "CN=alice, O=trustalloc, C=ES" (RFC 2253
// order: Fast DDS fails with only "initialization error" on any other) for permissions.
std::string subj(const CredentialsOptions& o, const std::string& cn) {
  return "/C=" + o.country + "/O=" + o.organisation + "/CN=" + cn;
}
std::string rfc2253(const CredentialsOptions& o, const std::string& cn) {
  return "CN=" + cn + ", O=" + o.organisation + ", C=" + o.country;
}

std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t time = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&time, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

std::string topics(const std::vector<std::string>& names, const char* indent) {
  std::string x;
  for (const auto& n : names) x += fmt::format("{}  <topic>{}</topic>\n", indent, n);
  return x;
}

// One <publish> or <subscribe> criteria: topics, in the default partition or in `partition`.
std::string criteria(const char* kind, const std::vector<std::string>& names,
                     const std::string& partition = {}) {
  if (names.empty()) return "";
  const char* in = "          ";
  std::string x =
      fmt::format("        <{}>\n{}<topics>\n{}{}</topics>\n", kind, in, topics(names, in), in);
  if (!partition.empty()) {
    x += fmt::format("{}<partitions>\n{}  <partition>{}</partition>\n{}</partitions>\n", in, in,
                     partition, in);
  }
  return x + fmt::format("        </{}>\n", kind);
}

std::string governance_xml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- trustalloc: written by `trustalloc security init` (docs/security.md). Every domain, every
     topic: only authenticated participants join, discovery, liveliness and data are encrypted,
     reading and writing need a grant in the participant's permissions. Every submessage is
     encrypted and authenticated, a DATA submessage with its payload (metadata_protection_kind
     ENCRYPT); the payload is not encrypted a second time on its own (data_protection_kind NONE:
     that only matters where a payload outlives its submessage, through a relay or a store,
     and it cost a fifth of the secured throughput). The RTPS message as a whole is not
     (rtps_protection_kind NONE): Fast DDS 2.9.1 leaves too little room for that encryption in
     a full message, fails to send it and at the boundary aborts the process (docs/security.md,
     known limits). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

// Least privilege (docs/security.md): what `name` may publish and read.
std::string permissions_xml(const CredentialsOptions& o, const std::string& name, bool is_agent) {
  std::string rules;
  if (name == kCoordinator || name == kStandby) {
    rules = criteria("publish", kCoordinatorTopics) + criteria("subscribe", kCoordinatorTopics) +
            criteria("publish", kDirectTopics, "to.*") +
            criteria("subscribe", kAgentTopics, "agent.*");
  } else if (name == kTaskSource) {
    // The results too: an open-ended team's source unregisters each task once its result is out.
    rules = criteria("publish", topics_of(Partition::Shared, Publisher::TaskSource)) +
            criteria("subscribe", {kStatusTopic, topic_name(Topic::Results)});
  } else if (name == kStatus) {
    rules = criteria("subscribe", {kStatusTopic}) +
            criteria("subscribe", {topic_name(Topic::AgentStatus), topic_name(Topic::Beliefs)},
                     "agent.*");
  } else if (name == kPingIdentity || name == kPongIdentity) {
    const bool ping = name == kPingIdentity;
    rules = criteria("publish", {ping ? kPingTopic : kPongTopic}) +
            criteria("subscribe", {ping ? kPongTopic : kPingTopic});
  } else if (is_agent) {
    const auto heard = topics_of(Partition::Shared, Publisher::Coordinator);
    rules = criteria("publish", kAgentTopics, "agent." + name) + criteria("subscribe", heard) +
            criteria("subscribe", kDirectTopics, "to." + name) +
            criteria("subscribe", kAgentTopics, "agent.*");
  }
  const auto now = std::chrono::system_clock::now();
  const auto day = std::chrono::hours(24);
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- trustalloc: the permissions of {name}, written by `trustalloc security init`. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{name}">
      <subject_name>{subject}</subject_name>
      <validity>
        <not_before>{from}</not_before>
        <not_after>{until}</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
{rules}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     fmt::arg("name", name), fmt::arg("subject", rfc2253(o, name)),
                     fmt::arg("from", utc(now - day)), fmt::arg("until", utc(now + o.days * day)),
                     fmt::arg("rules", rules));
}

void new_key(const fs::path& key, const fs::path& log) {
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out",
           key.string()},
          log);
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

void sign(const fs::path& xml, const fs::path& p7s, const fs::path& ca, const fs::path& ca_key,
          const fs::path& log) {
  openssl({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer",
           ca.string(), "-inkey", ca_key.string()},
          log);
}

// The team's agents, checked: no agent takes a service's name, every id can be a common name.
std::vector<std::string> checked_agents(const Scenario& team) {
  std::vector<std::string> agents;
  for (const auto& a : team.agents) {
    for (const char* reserved :
         {kCoordinator, kStandby, kTaskSource, kStatus, kPingIdentity, kPongIdentity}) {
      if (a.id == reserved)
        throw std::runtime_error("security init: an agent is called '" + a.id +
                                 "', a name the services use");
    }
    if (a.id.find_first_of(",=+<>#;\"\\/ ") != std::string::npos) {
      throw std::runtime_error("security init: agent id '" + a.id +
                               "' cannot be a certificate's common name");
    }
    agents.push_back(a.id);
  }
  return agents;
}

// The two CAs and the files of the team's authorities.
struct Authorities {
  fs::path identity_ca, identity_key, permissions_ca, permissions_key;
};

// New CAs and the signed governance; with --only, the CAs already there.
Authorities authorities(const CredentialsOptions& o, const fs::path& out, const fs::path& ca_dir,
                        const fs::path& log) {
  const Authorities a{out / "identity_ca.pem", ca_dir / "identity_ca_key.pem",
                      out / "permissions_ca.pem", ca_dir / "permissions_ca_key.pem"};
  if (!o.only.empty()) {
    for (const auto& f : {a.identity_ca, a.identity_key, a.permissions_ca, a.permissions_key}) {
      if (!fs::exists(f))
        throw std::runtime_error("security init --only: " + f.string() +
                                 " missing (run init without --only first)");
    }
    return a;
  }
  const int ca_days = std::max(o.days, 1);
  for (const auto& [cert, key, cn] :
       {std::tuple{a.identity_ca, a.identity_key, "trustalloc identity CA"},
        std::tuple{a.permissions_ca, a.permissions_key, "trustalloc permissions CA"}}) {
    new_key(key, log);
    openssl({"req", "-x509", "-new", "-sha256", "-key", key.string(), "-out", cert.string(),
             "-days", std::to_string(ca_days), "-subj", subj(o, cn)},
            log);
  }
  write(out / "governance.xml", governance_xml());
  sign(out / "governance.xml", out / "governance.p7s", a.permissions_ca, a.permissions_key, log);
  return a;
}

// A participant's key, certificate (serial `serial`) and signed permissions in out/<name>/.
void issue_participant(const CredentialsOptions& o, const fs::path& out, const Authorities& a,
                       const std::string& name, bool is_agent, std::uint64_t serial,
                       const fs::path& log) {
  const fs::path dir = out / name;
  fs::create_directories(dir);
  new_key(dir / "key.pem", log);
  openssl({"req", "-new", "-sha256", "-key", (dir / "key.pem").string(), "-out",
           (dir / "cert.csr").string(), "-subj", subj(o, name)},
          log);
  openssl(
      {"x509", "-req", "-sha256", "-in", (dir / "cert.csr").string(), "-CA", a.identity_ca.string(),
       "-CAkey", a.identity_key.string(), "-set_serial", std::to_string(serial), "-days",
       std::to_string(o.days), "-out", (dir / "cert.pem").string()},
      log);
  fs::remove(dir / "cert.csr");
  write(dir / "permissions.xml", permissions_xml(o, name, is_agent));
  sign(dir / "permissions.xml", dir / "permissions.p7s", a.permissions_ca, a.permissions_key, log);
}

}  // namespace

IssuedCredentials issue_credentials(const Scenario& team, const CredentialsOptions& o) {
  const std::vector<std::string> agents = checked_agents(team);
  std::vector<std::string> everyone = agents;
  for (const char* p : {kCoordinator, kStandby, kTaskSource, kStatus}) everyone.push_back(p);
  if (o.ping_pair) {
    everyone.push_back(kPingIdentity);
    everyone.push_back(kPongIdentity);
  }
  for (const auto& id : o.only) {
    if (std::find(everyone.begin(), everyone.end(), id) == everyone.end()) {
      throw std::runtime_error("security init: --only " + id + ": not a participant of " + o.team);
    }
  }
  const fs::path out(o.out);
  const fs::path ca_dir = out / "ca";
  fs::create_directories(ca_dir);
  fs::permissions(ca_dir, fs::perms::owner_all);
  const fs::path log = out / "openssl.log";
  write(log, "");
  const Authorities a = authorities(o, out, ca_dir, log);
  const auto& issue = o.only.empty() ? everyone : o.only;
  std::uint64_t serial = static_cast<std::uint64_t>(
      std::chrono::system_clock::now().time_since_epoch().count() / 1000);
  for (const auto& name : issue) {
    const bool is_agent = std::find(agents.begin(), agents.end(), name) != agents.end();
    issue_participant(o, out, a, name, is_agent, ++serial, log);
  }
  return {issue, ca_dir};
}

// A revoked member's own service fails at startup too (the checks of credentials.cpp).
fs::path revoke_credentials(const RevocationOptions& o) {
  const fs::path dir(o.credentials);
  const fs::path ca_dir = dir / "ca";
  const fs::path identity_ca = dir / "identity_ca.pem",
                 identity_key = ca_dir / "identity_ca_key.pem";
  for (const auto& f : {identity_ca, identity_key}) {
    if (!fs::exists(f))
      throw std::runtime_error("security revoke: " + f.string() +
                               " missing (the CA of `security init`)");
  }
  for (const auto& id : o.ids) {
    if (!fs::exists(dir / id / "cert.pem")) {
      throw std::runtime_error("security revoke: " + (dir / id / "cert.pem").string() +
                               " missing: no member '" + id + "'");
    }
  }
  const fs::path log = dir / "openssl.log";
  const fs::path index = ca_dir / "index.txt", crlnumber = ca_dir / "crlnumber",
                 config = ca_dir / "revoke.cnf";
  if (!fs::exists(index)) write(index, "");
  if (!fs::exists(crlnumber)) write(crlnumber, "01\n");
  write(config, "[ ca ]\ndefault_ca = trustalloc\n[ trustalloc ]\ndatabase = " + index.string() +
                    "\ncrlnumber = " + crlnumber.string() +
                    "\ndefault_md = sha256\nunique_subject = no\n");
  for (const auto& id : o.ids) {
    openssl({"ca", "-batch", "-config", config.string(), "-keyfile", identity_key.string(), "-cert",
             identity_ca.string(), "-revoke", (dir / id / "cert.pem").string()},
            log);
  }
  const fs::path crl = dir / "identity_crl.pem";
  openssl({"ca", "-batch", "-config", config.string(), "-keyfile", identity_key.string(), "-cert",
           identity_ca.string(), "-gencrl", "-crldays", std::to_string(std::max(o.days, 1)), "-out",
           crl.string()},
          log);
  return crl;
}

}  // namespace trustalloc::dds
