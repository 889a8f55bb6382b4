// A participant with bad credentials does not start, and says which file is wrong and how
// (Fast DDS alone says "initialization error"): missing, expired, key not the certificate's,
// certificate not signed by the team's identity CA, permissions not signed by its permissions
// CA, a revocation list of another CA. Also a service process exits 1 with the message. Domain 198.
#include "security_fixture.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace trustalloc
