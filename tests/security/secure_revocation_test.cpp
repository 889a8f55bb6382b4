// Revoking a member (`trustalloc security revoke`): the identity CA signs a revocation list,
// DIR/identity_crl.pem, that every service loads. A member holding the list refuses the revoked
// member's handshake, so the revoked one — even with its old copy of the credentials, without the
// list — matches nobody and receives nothing; the revoked member cannot start with the list
// (its own certificate is listed); a replacement issued with `init --only` joins again.
// Domain 186 (the security tests run serially).
#include "security_fixture.hpp"

#include <gtest/gtest.h>

namespace trustalloc {
namespace {

using namespace test;
namespace fs = std::filesystem;

constexpr int kDomain = 186;

TEST(SecureRevocation, ARevokedMemberMatchesNobodyCannotStartAndItsReplacementJoins) {
  TempDir dir("trustalloc-secure-revocation");
  const fs::path team = dir.path() / "team", old = dir.path() / "bobs-old-copy";
  make_credentials(team);
  ASSERT_FALSE(HasFatalFailure());
  fs::copy(team, old, fs::copy_options::recursive);  // what bob kept: no revocation list
  ASSERT_EQ(run(binary("trustalloc"),
                {"security", "revoke", "--credentials", team.string(), "--id", "bob"},
                (dir.path() / "revoke.log").string()),
            0)
      << slurp(dir.path() / "revoke.log");
  ASSERT_TRUE(fs::exists(team / "identity_crl.pem"));

  // With the list, bob's own startup check finds his certificate revoked.
  try {
    dds::Bus bob(default_team(), secure_options(kDomain, "bob", team), nullptr);
    ADD_FAILURE() << "bob started with a revoked certificate";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("revoked"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bob/cert.pem"), std::string::npos) << e.what();
  }

  Inbox<Assignment> alice_heard, bob_heard;
  dds::Bus coordinator(default_team(), secure_options(kDomain, "coordinator", team), nullptr);
  dds::Bus alice(default_team(), secure_options(kDomain, "alice", team), nullptr);
  dds::Bus bob(default_team(), secure_options(kDomain, "bob", old), nullptr);  // starts: no list
  subscribe(alice, alice_heard);
  subscribe(bob, bob_heard);
  coordinator.advertise(dds::Topic::Assignments);
  ASSERT_TRUE(wait_matched(coordinator, alice, dds::Topic::Assignments));
  std::this_thread::sleep_for(std::chrono::seconds(3));  // time for bob's handshakes to fail
  EXPECT_EQ(coordinator.matched_readers(dds::Topic::Assignments), 1) << "only alice";
  EXPECT_EQ(bob.matched_writers(dds::Topic::Assignments), 0);
  ASSERT_TRUE(coordinator.publish(make_assignment(7, 0)));
  const auto a = alice_heard.pop();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->task_id, 7u);
  EXPECT_FALSE(bob_heard.pop(kSilence));

  // A replacement for bob, from the same CAs: not on the list, so the team takes it.
  ASSERT_EQ(run(binary("trustalloc"),
                {"security", "init", "--team", source_path("config/scenarios/default.yaml"),
                 "--out", team.string(), "--only", "bob"},
                (dir.path() / "reissue.log").string()),
            0)
      << slurp(dir.path() / "reissue.log");
  Inbox<Assignment> new_bob_heard;
  dds::Bus new_bob(default_team(), secure_options(kDomain, "bob", team), nullptr);
  subscribe(new_bob, new_bob_heard);
  ASSERT_TRUE(wait_matched(coordinator, new_bob, dds::Topic::Assignments, 2));
  ASSERT_TRUE(coordinator.publish(make_assignment(8, 1)));
  const auto b = new_bob_heard.pop();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->task_id, 8u);
  EXPECT_FALSE(bob_heard.pop(kSilence)) << "the revoked participant still hears nothing";
}

}  // namespace
}  // namespace trustalloc
