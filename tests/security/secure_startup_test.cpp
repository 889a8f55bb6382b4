// A participant with bad credentials does not start, and says which file is wrong and how
// (Fast DDS alone says "initialization error"): missing, expired, key not the certificate's,
// certificate not signed by the team's identity CA, permissions not signed by its permissions
// CA, a revocation list of another CA. Also a service process exits 1 with the message, and a
// coordinator whose permissions predate a topic it may do without runs without it. Domain 198.
#include "security_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace trustalloc {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr int kDomain = 198;

// The message of the exception the bus of `name` throws, or "" when it starts.
std::string startup_error(const fs::path& credentials, const std::string& name) {
  try {
    dds::Bus bus(default_team(), secure_options(kDomain, name, credentials), nullptr);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

class SecureStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    make_credentials(dir_.path() / "good");
    ASSERT_FALSE(HasFatalFailure());
    fs::copy(dir_.path() / "good", bad(), fs::copy_options::recursive);
  }
  fs::path bad() const { return dir_.path() / "bad"; }
  TempDir dir_{"trustalloc-secure-startup"};
};

TEST_F(SecureStartup, GoodCredentialsStart) {
  EXPECT_EQ(startup_error(dir_.path() / "good", "alice"), "");
}

TEST_F(SecureStartup, AMissingCertificateIsNamed) {
  fs::remove(bad() / "alice" / "cert.pem");
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find((bad() / "alice" / "cert.pem").string()), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST_F(SecureStartup, AParticipantWithoutCredentialsIsNamed) {
  const std::string e = startup_error(bad(), "mallory");
  EXPECT_NE(e.find("mallory"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

// A key path that cannot be read as a file (a directory: unreadable even for root, who runs CI).
TEST_F(SecureStartup, AnUnreadableKeyIsNamed) {
  fs::remove(bad() / "alice" / "key.pem");
  fs::create_directory(bad() / "alice" / "key.pem");
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find((bad() / "alice" / "key.pem").string()), std::string::npos) << e;
}

TEST_F(SecureStartup, AnExpiredCertificateIsNamed) {
  make_credentials(bad(),
                   {"--only", "alice", "--days", "-1"});  // issued with the same CAs, expired
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find((bad() / "alice" / "cert.pem").string()), std::string::npos) << e;
  EXPECT_NE(e.find("expired"), std::string::npos) << e;
  EXPECT_EQ(startup_error(bad(), "bob"), "");  // the others are untouched
}

TEST_F(SecureStartup, AKeyThatIsNotTheCertificatesIsNamed) {
  fs::copy_file(bad() / "bob" / "key.pem", bad() / "alice" / "key.pem",
                fs::copy_options::overwrite_existing);
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find((bad() / "alice" / "key.pem").string()), std::string::npos) << e;
  EXPECT_NE(e.find("does not match the certificate"), std::string::npos) << e;
}

TEST_F(SecureStartup, ARevocationListOfAnotherTeamIsNamed) {
  make_credentials(dir_.path() / "other");
  ASSERT_EQ(
      run(binary("trustalloc"),
          {"security", "revoke", "--credentials", (dir_.path() / "other").string(), "--id", "bob"},
          (dir_.path() / "revoke.log").string()),
      0)
      << slurp(dir_.path() / "revoke.log");
  fs::copy_file(dir_.path() / "other" / "identity_crl.pem", bad() / "identity_crl.pem");
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find("identity_crl.pem: not signed by the identity CA"), std::string::npos) << e;
  std::ofstream(bad() / "identity_crl.pem") << "not a list\n";
  const std::string g = startup_error(bad(), "alice");
  EXPECT_NE(g.find("identity_crl.pem: not a PEM certificate revocation list"), std::string::npos)
      << g;
}

TEST_F(SecureStartup, ACertificateOfAnotherTeamIsNamed) {
  make_credentials(dir_.path() / "other");
  fs::copy_file(dir_.path() / "other" / "alice" / "cert.pem", bad() / "alice" / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(dir_.path() / "other" / "alice" / "key.pem", bad() / "alice" / "key.pem",
                fs::copy_options::overwrite_existing);
  const std::string e = startup_error(bad(), "alice");
  EXPECT_NE(e.find("not signed by the identity CA"), std::string::npos) << e;
  // Permissions signed by another team's permissions CA.
  fs::copy_file(dir_.path() / "good" / "alice" / "cert.pem", bad() / "alice" / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(dir_.path() / "good" / "alice" / "key.pem", bad() / "alice" / "key.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(dir_.path() / "other" / "alice" / "permissions.p7s",
                bad() / "alice" / "permissions.p7s", fs::copy_options::overwrite_existing);
  const std::string p = startup_error(bad(), "alice");
  EXPECT_NE(p.find("permissions.p7s: not signed by the permissions CA"), std::string::npos) << p;
}

TEST_F(SecureStartup, AServiceWithBadCredentialsExitsWithTheReason) {
  fs::remove(bad() / "task-source" / "key.pem");
  const std::string log = (dir_.path() / "task-source.log").string();
  const int rc = run(binary("task-source"),
                     {"--scenario", source_path("config/scenarios/default.yaml"), "--domain",
                      std::to_string(kDomain), "--security", bad().string()},
                     log);
  EXPECT_EQ(rc, 1);
  const std::string text = slurp(log);
  EXPECT_NE(text.find((bad() / "task-source" / "key.pem").string() + ": missing"),
            std::string::npos)
      << text;
}

// Credentials made before trustalloc/team existed (an upgrade): the coordinator's permissions
// do not grant it. The writer is refused, the coordinator says so and what to run, and goes on.
TEST_F(SecureStartup, ACoordinatorWhosePermissionsPredateTheTeamTopicRunsWithoutIt) {
  const fs::path dir = bad() / "coordinator";
  std::string xml = slurp(dir / "permissions.xml");
  const std::string grant = "<topic>trustalloc/team</topic>";
  for (auto at = xml.find(grant); at != std::string::npos; at = xml.find(grant))
    xml.erase(at, grant.size());
  std::ofstream(dir / "permissions.xml") << xml;
  ASSERT_EQ(
      run("/usr/bin/openssl",
          {"smime", "-sign", "-text", "-in", (dir / "permissions.xml").string(), "-out",
           (dir / "permissions.p7s").string(), "-signer", (bad() / "permissions_ca.pem").string(),
           "-inkey", (bad() / "ca" / "permissions_ca_key.pem").string()},
          (dir_.path() / "openssl.log").string()),
      0);
  {
    dds::Bus bus(default_team(), secure_options(kDomain, "coordinator", bad()), nullptr);
    EXPECT_FALSE(bus.try_advertise(dds::Topic::Team));
    EXPECT_TRUE(bus.try_advertise(dds::Topic::Results));
  }
  // The whole team, secured with these credentials, does all its tasks.
  const fs::path scenario = dir_.path() / "team.yaml", logs = dir_.path() / "logs";
  {
    std::string team = slurp(source_path("config/scenarios/default.yaml"));
    const auto at = team.find("count: 300");
    ASSERT_NE(at, std::string::npos);
    team.replace(at, 10, "count: 20");
    std::ofstream(scenario) << team << "security:\n  credentials: " << bad().string() << "\n";
  }
  const fs::path summary = dir_.path() / "summary.json";
  const int rc =
      run(binary("trustalloc"),
          {"team", "run", "--scenario", scenario.string(), "--summary", summary.string(), "--logs",
           logs.string(), "--domain", std::to_string(kDomain), "--timeout", "120"},
          (dir_.path() / "team.log").string());
  const std::string log = slurp(logs / "coordinator.log");
  EXPECT_EQ(rc, 0) << slurp(dir_.path() / "team.log") << log;
  ASSERT_TRUE(fs::exists(summary)) << log;
  EXPECT_EQ(nlohmann::json::parse(slurp(summary))["tasks_completed"], 20) << log;
  EXPECT_NE(log.find("the team's description is not published"), std::string::npos) << log;
}

}  // namespace
}  // namespace trustalloc
