// The direct topics route each decision to its assignee only and each negotiation round to its
// parties only; and the raw round trip that `bench e2e` compares against times a real answer.
//
// Private domains: 169 (direct assignments), 170 (ping-pong), 174 (direct calls), 228 (agents
// reached).

#include "builders.hpp"
#include "bus_fixture.hpp"

#include "trustalloc/dds/ping.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>

namespace trustalloc::test {
namespace {

TEST(BusDirect, ADecisionSentDirectlyReachesItsAssigneeAndNoOtherAgent) {
  constexpr int kDomain = 169;
  const Scenario& team = default_team();
  const AgentIndex arm = team.agent_index("arm"), bob = team.agent_index("bob");
  RejectionLog rejections;
  Inbox<Assignment> to_arm, to_bob;
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), rejections.rejection_handler());
  dds::Bus arm_bus(team, bus_options(kDomain, "arm"), rejections.rejection_handler());
  dds::Bus bob_bus(team, bus_options(kDomain, "bob"), rejections.rejection_handler());
  arm_bus.on_direct_assignment(arm, to_arm.handler());
  bob_bus.on_direct_assignment(bob, to_bob.handler());
  coordinator.advertise(
      dds::Topic::DirectAssignments);  // a writer per agent, each in its partition
  ASSERT_TRUE(eventually([&] {
    return arm_bus.matched_writers(dds::Topic::DirectAssignments) >= 1 &&
           bob_bus.matched_writers(dds::Topic::DirectAssignments) >= 1;
  }));
  // Each agent's reader matches the writer to it and no other: one match per reader in all.
  std::this_thread::sleep_for(kSilence);
  EXPECT_EQ(coordinator.matched_readers(dds::Topic::DirectAssignments), 2);
  EXPECT_EQ(arm_bus.matched_writers(dds::Topic::DirectAssignments), 1);

  const Assignment mine{41, arm, make_task({0.2, 0.7}), true, 9};
  ASSERT_TRUE(coordinator.publish_direct(arm, {mine}));
  const auto got = to_arm.pop();
  ASSERT_TRUE(got.has_value()) << "the assignee did not receive its decision";
  expect_same(mine, *got);
  EXPECT_FALSE(to_bob.pop(kSilence).has_value()) << "another agent received arm's decision";
  EXPECT_EQ(rejections.size(), 0u);
}

// What the coordinator's assembly counts: agents reached, not readers. A second reader in arm's
// partition (a tool, or an impostor in an unsecured team) does not stand in for bob.
TEST(BusDirect, TwoReadersInOneAgentsPartitionCountAsOneAgentReached) {
  constexpr int kDomain = 228;
  const Scenario& team = default_team();
  const AgentIndex arm = team.agent_index("arm");
  Inbox<Assignment> first, second;
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), {});
  dds::Bus arm_bus(team, bus_options(kDomain, "arm"), {});
  dds::Bus other(team, bus_options(kDomain, "not-arm"), {});
  arm_bus.on_direct_assignment(arm, first.handler());
  other.on_direct_assignment(arm, second.handler());
  coordinator.advertise(dds::Topic::DirectAssignments);
  ASSERT_TRUE(
      eventually([&] { return coordinator.matched_readers(dds::Topic::DirectAssignments) == 2; }));
  EXPECT_EQ(coordinator.agents_reached(dds::Topic::DirectAssignments), 1);
}

TEST(BusDirect, ANegotiationRoundReachesItsPartiesAndNoOtherAgent) {
  constexpr int kDomain = 174;
  const Scenario& team = default_team();
  const AgentIndex arm = team.agent_index("arm"), bob = team.agent_index("bob");
  RejectionLog rejections;
  Inbox<negotiation::Call> to_arm, to_bob;
  Inbox<Assignment> decisions;
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), rejections.rejection_handler());
  dds::Bus arm_bus(team, bus_options(kDomain, "arm"), rejections.rejection_handler());
  dds::Bus bob_bus(team, bus_options(kDomain, "bob"), rejections.rejection_handler());
  arm_bus.on_direct_assignment(arm, decisions.handler());  // both direct topics in one subscriber
  arm_bus.on_direct_call(arm, to_arm.handler());
  bob_bus.on_direct_call(bob, to_bob.handler());
  coordinator.advertise(dds::Topic::DirectCalls);
  ASSERT_TRUE(eventually([&] {
    return arm_bus.matched_writers(dds::Topic::DirectCalls) >= 1 &&
           bob_bus.matched_writers(dds::Topic::DirectCalls) >= 1;
  }));
  std::this_thread::sleep_for(kSilence);
  EXPECT_EQ(coordinator.matched_readers(dds::Topic::DirectCalls), 2);

  negotiation::Call call;  // arm is a party, bob is counted as agreeing
  call.task_id = 8;
  call.requirements = make_task({0.4, 0.2});
  call.parties = {0, arm};
  call.available = {true, true, true, true};
  ASSERT_TRUE(coordinator.publish_direct(arm, call));
  const auto got = to_arm.pop();
  ASSERT_TRUE(got.has_value()) << "the party did not receive its round";
  expect_same(call, *got);
  EXPECT_FALSE(to_bob.pop(kSilence).has_value()) << "an agent that is no party received the round";
  EXPECT_EQ(rejections.size(), 0u);
}

TEST(PingEndpoint, EveryRoundTripWaitsForItsOwnAnswer) {
  constexpr int kDomain = 170;
  dds::PingEndpoint ping(dds::PingEndpoint::Role::Ping, bus_options(kDomain, "ping"));
  auto pong = std::make_unique<dds::PingEndpoint>(dds::PingEndpoint::Role::Pong,
                                                  bus_options(kDomain, "pong"));
  // Both sides: the ping's reader can match the pong's writer before that writer matches the
  // reader, and a volatile answer written meanwhile goes to nobody (seen once on a loaded CI).
  ASSERT_TRUE(ping.wait_matched(10));
  ASSERT_TRUE(pong->wait_matched(10));
  for (int call = 0; call < 3; ++call) {  // one sample per call, as `bench e2e` measures
    const auto rtt = ping.measure(1, 5.0);
    ASSERT_EQ(rtt.size(), 1u) << "call " << call;
    EXPECT_GT(rtt.front(), 0.0);
  }
  // Nobody answers any more: no round trip, whatever earlier calls were answered.
  pong.reset();
  EXPECT_TRUE(ping.measure(1, 0.3).empty()) << "a ping without an answer was timed as a round trip";
}

}  // namespace
}  // namespace trustalloc::test
