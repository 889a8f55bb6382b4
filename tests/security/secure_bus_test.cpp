// Secured buses (DDS Security on): members exchange samples; a participant without credentials
// neither reads nor writes; an agent with valid credentials can publish neither an assignment
// nor in another agent's partition, and an outcome it publishes in another agent's name is
// dropped and counted as `impostor`; a late coordinator gets the whole durable history of tasks;
// the ping-pong pair of `bench e2e --security` is secured as a team is. Domains 193–196, 188 and
// 219.
#include "security_fixture.hpp"

#include "trustalloc/dds/issue_credentials.hpp"
#include "trustalloc/dds/ping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

namespace trustalloc {
namespace {

using namespace test;

class SecureBus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("trustalloc-secure-bus");
    make_credentials(dir_->path() / "team");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path credentials() { return dir_->path() / "team"; }
  static TempDir* dir_;
};
TempDir* SecureBus::dir_ = nullptr;

// A topic added to the bus needs a line in `trustalloc security init`'s permissions, or no one may
// use it in a secured team: the coordinator's grant names every topic.
TEST_F(SecureBus, TheCoordinatorsPermissionsNameEveryTopic) {
  const std::string permissions = slurp(credentials() / "coordinator" / "permissions.xml");
  for (int t = 0; t < dds::kTopicCount; ++t) {
    const std::string name = dds::topic_name(static_cast<dds::Topic>(t));
    EXPECT_NE(permissions.find("<topic>" + name + "</topic>"), std::string::npos) << name;
  }
}

TEST_F(SecureBus, TwoSecuredBusesExchangeSamplesBothWays) {
  constexpr int kDomain = 193;
  Inbox<Assignment> assignments;
  Inbox<Outcome> outcomes;
  RejectionLog rejections;
  dds::Bus coordinator(default_team(), secure_options(kDomain, "coordinator", credentials()),
                       rejections.rejection_handler());
  dds::Bus alice(default_team(), secure_options(kDomain, "alice", credentials()),
                 rejections.rejection_handler());
  subscribe(alice, assignments);
  subscribe(coordinator, outcomes);
  coordinator.advertise(dds::Topic::Assignments);
  alice.advertise(dds::Topic::Outcomes);
  ASSERT_TRUE(wait_matched(coordinator, alice, dds::Topic::Assignments));
  ASSERT_TRUE(wait_matched(alice, coordinator, dds::Topic::Outcomes));

  ASSERT_TRUE(coordinator.publish(make_assignment(7, 0)));
  const auto a = assignments.pop();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->task_id, 7u);
  ASSERT_TRUE(alice.publish(Outcome{7, 0, true}));  // alice is agent 0
  const auto o = outcomes.pop();
  ASSERT_TRUE(o);
  EXPECT_EQ(o->agent, 0u);
  EXPECT_TRUE(o->success);
  EXPECT_EQ(rejections.size(), 0u);
}

TEST_F(SecureBus, ARogueWithoutCredentialsNeitherReceivesNorIsDelivered) {
  constexpr int kDomain = 194;
  Inbox<Assignment> rogue_heard, alice_heard;
  dds::Bus coordinator(default_team(), secure_options(kDomain, "coordinator", credentials()),
                       nullptr);
  dds::Bus alice(default_team(), secure_options(kDomain, "alice", credentials()), nullptr);
  dds::BusOptions plain = bus_options(kDomain, "rogue");
  plain.security.none = true;
  dds::Bus rogue(default_team(), plain, nullptr);
  subscribe(rogue, rogue_heard);
  subscribe(alice, alice_heard);
  coordinator.advertise(dds::Topic::Assignments);
  rogue.advertise(dds::Topic::Assignments);
  ASSERT_TRUE(wait_matched(coordinator, alice, dds::Topic::Assignments));  // the team works
  // The rogue's writer and reader match no one of the team.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  // Only its own reader and writer match each other.
  EXPECT_EQ(rogue.matched_readers(dds::Topic::Assignments), 1);
  EXPECT_EQ(rogue.matched_writers(dds::Topic::Assignments), 1);
  EXPECT_EQ(coordinator.matched_readers(dds::Topic::Assignments), 1);  // alice only
  EXPECT_EQ(alice.matched_writers(dds::Topic::Assignments), 1);        // the coordinator only

  for (std::uint64_t k = 1; k <= 5; ++k) {
    ASSERT_TRUE(coordinator.publish(make_assignment(k, 0)));
    rogue.publish(make_assignment(1000 + k, 1));
  }
  for (std::uint64_t k = 1; k <= 5; ++k) {
    const auto a = alice_heard.pop();
    ASSERT_TRUE(a);
    EXPECT_EQ(a->task_id, k);  // the coordinator's, never the rogue's
  }
  EXPECT_FALSE(alice_heard.pop(kSilence));
  EXPECT_FALSE(rogue_heard.pop(std::chrono::milliseconds(1000)));
}

TEST_F(SecureBus, AnAgentCanPublishNeitherAnAssignmentNorInAnotherAgentsPartition) {
  constexpr int kDomain = 195;
  dds::Bus alice(default_team(), secure_options(kDomain, "alice", credentials()), nullptr);
  EXPECT_THROW(alice.advertise(dds::Topic::Assignments), std::runtime_error);
  EXPECT_THROW(alice.advertise(dds::Topic::TaskRequests), std::runtime_error);
  EXPECT_THROW(alice.advertise(dds::Topic::CoordinatorStatus), std::runtime_error);
  EXPECT_NO_THROW(alice.advertise(dds::Topic::Outcomes));  // in its own partition

  dds::BusOptions as_bob = secure_options(kDomain, "alice", credentials());
  as_bob.security.partition_of = "bob";
  dds::Bus forger(default_team(), as_bob, nullptr);
  EXPECT_THROW(forger.advertise(dds::Topic::Outcomes), std::runtime_error);
  EXPECT_THROW(forger.advertise(dds::Topic::Beliefs), std::runtime_error);

  // The task source publishes tasks only.
  dds::Bus source(default_team(), secure_options(kDomain, "task-source", credentials()), nullptr);
  EXPECT_NO_THROW(source.advertise(dds::Topic::TaskRequests));
  EXPECT_THROW(source.advertise(dds::Topic::Assignments), std::runtime_error);
  EXPECT_THROW(source.advertise(dds::Topic::Outcomes), std::runtime_error);
}

TEST_F(SecureBus, AnOutcomeInAnotherAgentsNameIsDroppedAndCountedAsImpostor) {
  constexpr int kDomain = 196;
  Inbox<Outcome> heard;
  RejectionLog rejections;
  dds::Bus coordinator(default_team(), secure_options(kDomain, "coordinator", credentials()),
                       rejections.rejection_handler());
  dds::Bus alice(default_team(), secure_options(kDomain, "alice", credentials()), nullptr);
  subscribe(coordinator, heard);
  alice.advertise(dds::Topic::Outcomes);
  ASSERT_TRUE(wait_matched(alice, coordinator, dds::Topic::Outcomes));

  ASSERT_TRUE(alice.publish(Outcome{3, 1, false}));  // bob (agent 1) failed task 3, says alice
  ASSERT_TRUE(alice.publish(Outcome{4, 0, true}));   // her own: delivered
  const auto r = rejections.pop();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->why, Rejection::Impostor);
  EXPECT_EQ(r->topic, dds::Topic::Outcomes);
  const auto o = heard.pop();
  ASSERT_TRUE(o);
  EXPECT_EQ(o->task_id, 4u);
  EXPECT_EQ(o->agent, 0u);
  EXPECT_FALSE(heard.pop(kSilence));
  EXPECT_EQ(rejections.size(), 0u);
}

// A coordinator that joins late (or rejoins) gets the task source's whole durable history, which
// Fast DDS packs into large RTPS messages. With whole-message (RTPS) protection Fast DDS 2.9.1
// leaves too little room for the encryption's overhead: it fails to encode full messages
// ("Error encoding rtps message", the history then trickles in) and at the boundary aborts the
// writer's process (an assertion in add_statistics_submessage) — seen as a task source dead of
// SIGABRT after the coordinator healed a handshake, and a team that crawled. The governance
// protects every submessage and payload instead: the history must arrive whole, and the task
// source (a process of its own, so that nothing is delivered within one process) must live.
TEST_F(SecureBus, ALateCoordinatorGetsTheWholeDurableHistoryOfTasks) {
  constexpr int kDomain = 188;
  constexpr int kTasks = 1500;
  TempDir dir("trustalloc-late-coordinator");
  const auto scenario = dir.path() / "team.yaml";
  {
    std::string team = slurp(source_path("config/scenarios/default.yaml"));
    const auto at = team.find("count: 300");
    ASSERT_NE(at, std::string::npos);
    team.replace(at, 10, "count: " + std::to_string(kTasks));
    std::ofstream(scenario) << team << "\nsecurity: {credentials: " << credentials().string()
                            << "}\n";
  }
  // Two readers, as after a coordinator's rejoin (its old participant not yet gone) or beside a
  // standby: the first takes the tasks as they come, the second joins once they are all out.
  Inbox<TaskRequest> live, late;
  RejectionLog rejections;
  dds::Bus coordinator(default_team(), secure_options(kDomain, "coordinator", credentials()),
                       rejections.rejection_handler());
  subscribe(coordinator, live);
  const pid_t source =
      start(binary("task-source"),
            {"--scenario", scenario.string(), "--domain", std::to_string(kDomain), "--rate", "0"},
            (dir.path() / "task-source.log").string());
  ASSERT_GT(source, 0);
  auto drain = [](Inbox<TaskRequest>& inbox) {
    std::set<std::uint64_t> ids;
    while (ids.size() < static_cast<std::size_t>(kTasks)) {
      const auto t = inbox.pop(std::chrono::seconds(10));
      if (!t) break;
      ids.insert(t->task_id);
    }
    return ids.size();
  };
  EXPECT_EQ(drain(live), static_cast<std::size_t>(kTasks));
  dds::Bus standby(default_team(), secure_options(kDomain, "coordinator-standby", credentials()),
                   rejections.rejection_handler());
  subscribe(standby, late);
  EXPECT_EQ(drain(late), static_cast<std::size_t>(kTasks));
  EXPECT_EQ(stop(source), 0) << slurp(dir.path() / "task-source.log");  // not dead of SIGABRT
  EXPECT_EQ(rejections.size(), 0u);
}
// `bench e2e --security` times the ping-pong secured as the team is, to tell what security costs a
// one-sample hop from what it costs the team. The pair's grants name its two topics and nothing
// else; a secured ping is answered; a plain one never matches the secured pong.
TEST(SecurePing, ASecuredPairAnswersAndAPlainPingNeverMatchesIt) {
  constexpr int kDomain = 219;
  TempDir dir("trustalloc-secure-ping");
  dds::CredentialsOptions issue;
  issue.team = source_path("config/scenarios/default.yaml");
  issue.out = (dir.path() / "team").string();
  issue.ping_pair = true;
  const auto issued = dds::issue_credentials(default_team(), issue);
  EXPECT_NE(std::find(issued.participants.begin(), issued.participants.end(), dds::kPongIdentity),
            issued.participants.end());
  const std::string grant = slurp(dir.path() / "team" / dds::kPingIdentity / "permissions.xml");
  EXPECT_NE(grant.find(std::string("<topic>") + dds::kPingTopic + "</topic>"), std::string::npos);
  for (int t = 0; t < dds::kTopicCount; ++t) {
    const std::string name = dds::topic_name(static_cast<dds::Topic>(t));
    EXPECT_EQ(grant.find("<topic>" + name + "</topic>"), std::string::npos) << name;
  }

  dds::PingEndpoint pong(dds::PingEndpoint::Role::Pong,
                         secure_options(kDomain, "pong", dir.path() / "team"));
  dds::PingEndpoint ping(dds::PingEndpoint::Role::Ping,
                         secure_options(kDomain, "ping", dir.path() / "team"));
  ASSERT_TRUE(ping.wait_matched(30));
  const auto rtts = ping.measure(5, 5.0);
  ASSERT_EQ(rtts.size(), 5u);
  for (double us : rtts) EXPECT_GT(us, 0.0);

  dds::PingEndpoint plain(dds::PingEndpoint::Role::Ping, bus_options(kDomain, "plain-ping"));
  EXPECT_FALSE(plain.wait_matched(3));
  EXPECT_TRUE(plain.measure(1, 0.5).empty());
}

}  // namespace

}  // namespace trustalloc
