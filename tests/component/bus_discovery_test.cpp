// Multicast discovery of a team: an agent's bus announces itself on the multicast group without
// listening to it (BusOptions::hears_multicast false), so it discovers the participants that
// hear it (its coordinator, a tool) and never its fellow agents: a team's discovery is linear in
// its size. The counts come from Bus::discovered_participants.
//
// Private domains: 201 (agents that do not listen), 205 (every participant listens).

#include "builders.hpp"
#include "bus_fixture.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

namespace trustalloc::test {
namespace {

// The team's four agents, listening to multicast discovery or not.
std::vector<std::unique_ptr<dds::Bus>> agents(const Scenario& team, int domain, bool hear,
                                              RejectionLog& rejections) {
  std::vector<std::unique_ptr<dds::Bus>> buses;
  for (const auto& a : team.agents) {
    dds::BusOptions options = bus_options(domain, a.id);
    options.hears_multicast = hear;
    buses.push_back(std::make_unique<dds::Bus>(team, options, rejections.rejection_handler()));
  }
  return buses;
}

TEST(BusDiscovery, AgentsFindTheCoordinatorStartedAfterThemAndNeverEachOther) {
  constexpr int kDomain = 201;
  const Scenario& team = default_team();
  const AgentIndex arm = team.agent_index("arm");
  RejectionLog rejections;
  Inbox<Assignment> to_arm;
  const auto quiet = agents(team, kDomain, false, rejections);
  quiet[arm]->on_direct_assignment(arm, to_arm.handler());
  // The agents announced themselves before the coordinator existed: it hears them at their
  // next periodic announcement and answers each directly.
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), rejections.rejection_handler());
  coordinator.advertise(dds::Topic::DirectAssignments);
  ASSERT_TRUE(eventually([&] {
    bool all = coordinator.discovered_participants() == quiet.size();
    for (const auto& a : quiet) all = all && a->discovered_participants() == 1;
    // Both ends of the direct topic matched: a volatile sample reaches only the readers its
    // writer has matched when it is written.
    return all && quiet[arm]->matched_writers(dds::Topic::DirectAssignments) >= 1 &&
           coordinator.matched_readers(dds::Topic::DirectAssignments) >= 1;
  })) << "the coordinator discovered "
      << coordinator.discovered_participants() << " of " << quiet.size() << " agents";

  const Assignment mine{7, arm, make_task({0.4, 0.6}), true, 3};
  ASSERT_TRUE(coordinator.publish_direct(arm, {mine}));
  const auto got = to_arm.pop();
  ASSERT_TRUE(got.has_value()) << "the agent did not receive its decision";
  expect_same(mine, *got);

  // A tool that listens (as `trustalloc team status` does) finds every agent too.
  dds::Bus tool(team, bus_options(kDomain, "tool"), rejections.rejection_handler());
  ASSERT_TRUE(eventually([&] { return tool.discovered_participants() == quiet.size() + 1; }))
      << "the tool discovered " << tool.discovered_participants();
  // Several announcement periods (0.5 s in a team this size) later, still no agent has found
  // another: each knows the coordinator and the tool.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  for (std::size_t a = 0; a < quiet.size(); ++a) {
    EXPECT_EQ(quiet[a]->discovered_participants(), 2u) << team.agents[a].id;
  }
  EXPECT_EQ(rejections.size(), 0u);
}

// The baseline the test above departs from: participants that all listen find one another.
TEST(BusDiscovery, ParticipantsThatListenFindEveryOne) {
  constexpr int kDomain = 205;
  const Scenario& team = default_team();
  RejectionLog rejections;
  const auto listening = agents(team, kDomain, true, rejections);
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), rejections.rejection_handler());
  EXPECT_TRUE(eventually([&] {
    bool all = coordinator.discovered_participants() == listening.size();
    for (const auto& a : listening) all = all && a->discovered_participants() == listening.size();
    return all;
  })) << "the coordinator discovered "
      << coordinator.discovered_participants();
}

}  // namespace
}  // namespace trustalloc::test
