// Every topic through real DDS: two buses (two participants) in this process, one publishes, the
// other receives every field unchanged; and a bus never hears itself.
//
// Private domains: 150–157 (one per topic, in Topic order), 158 (own samples), 159 (UDP only),
// 171–173 (the negotiation topics). TaskResult: 179. A missed task's outcome and result: 181.

#include "builders.hpp"
#include "bus_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace trustalloc::test {
namespace {

// Per message type: its private domain, a readable name, and a sample whose every field differs
// from the default (agent indices are not 0, flags are not false, ...), so that a field dropped or
// mixed up on the way shows.
template <typename T>
struct RoundTrip;

template <>
struct RoundTrip<TaskRequest> {
  static constexpr int domain = 150;
  static constexpr const char* name = "TaskRequest";
  static TaskRequest sample() { return {4242, make_task({0.25, 0.875}), 12.5}; }
};

template <>
struct RoundTrip<TaskAnnouncement> {
  static constexpr int domain = 151;
  static constexpr const char* name = "TaskAnnouncement";
  static TaskAnnouncement sample() { return {7, make_task({0.125, 0.9}), 0.75, -0.5, 123, true}; }
};

template <>
struct RoundTrip<Preference> {
  static constexpr int domain = 152;
  static constexpr const char* name = "Preference";
  static Preference sample() {
    Preference p;
    p.task_id = 9;
    p.agent = 2;      // arm
    p.preferred = 1;  // bob
    p.expected_rewards = {0.125, -0.25, 0.375, 0.4375};
    p.belief_version = 17;
    return p;
  }
};

template <>
struct RoundTrip<Assignment> {
  static constexpr int domain = 153;
  static constexpr const char* name = "Assignment";
  static Assignment sample() {
    Assignment a;
    a.task_id = 11;
    a.assignee = 3;  // rover
    a.requirements = make_task({0.3, 0.6});
    a.agreed = false;
    a.sequence_number = 5;
    a.arrival = 3.25;
    return a;
  }
};

template <>
struct RoundTrip<Outcome> {
  static constexpr int domain = 154;
  static constexpr const char* name = "Outcome";
  static Outcome sample() { return {13, 1, true}; }
};

template <>
struct RoundTrip<BeliefUpdate> {
  static constexpr int domain = 155;
  static constexpr const char* name = "BeliefUpdate";
  // A delta: only what changed since version 19 (bob and rover).
  static BeliefUpdate sample() {
    BeliefUpdate b;
    b.agent = 3;  // rover
    b.version = 21;
    b.full = false;
    b.base_version = 19;
    b.beliefs = {{1, make_bounds({0.2, 0.3}, {0.2, 0.9}), 2},
                 {3, make_bounds({0.25, 0.5}, {1.0, 1.0}), 4}};
    return b;
  }
};

template <>
struct RoundTrip<AgentStatus> {
  static constexpr int domain = 156;
  static constexpr const char* name = "AgentStatus";
  static AgentStatus sample() {
    AgentStatus s;
    s.agent = 2;  // arm
    s.incarnation = 0x1234'5678'9abc'def0ULL;
    s.load = 3;
    s.executed = 10;
    s.successes = 7;
    s.rejected = 2;
    s.capacity = true;
    s.workload = 0.625;
    s.fatigue = 0.375;
    s.fatigue_sd = 0.0625;
    s.clock_reached = 187.25;
    s.outcomes_published = 41;
    return s;
  }
};

template <>
struct RoundTrip<CoordinatorStatus> {
  static constexpr int domain = 157;
  static constexpr const char* name = "CoordinatorStatus";
  static CoordinatorStatus sample() {
    CoordinatorStatus s;
    s.coordinator_id = "coordinator-1";
    s.incarnation = 99;
    s.tasks_published = 300;
    s.tasks_completed = 250;
    s.tasks_pending = 50;
    s.rejected = 4;
    s.finished = true;
    s.clock = 96.5;
    s.latest_task = {3, 0, 7, 1};
    return s;
  }
};

template <>
struct RoundTrip<negotiation::Call> {
  static constexpr int domain = 171;
  static constexpr const char* name = "NegotiationCall";
  static negotiation::Call sample() {
    negotiation::Call c;
    c.task_id = 31;
    c.round = 2;
    c.requirements = make_task({0.4, 0.7});
    c.parties = {0, 2, 3};
    c.available = {true, false, true, true};  // bob refused
    c.positions = {{2, 0, {0.1, 0.4}, {3}},
                   {3, 3, {-0.5, 0.75}, {}}};  // utilities for alice, rover
    c.in_play = {0, 3};
    c.conflict = 3;
    c.silent_gain = {{1, 0, -2.5}, {0, 1, 0.0}};  // bob is no party: counted as agreeing
    c.silent_members = {0, 1};
    c.evidence_round = true;
    c.assigned = {3, 0, 5, 1};
    // Shared evidence reduced to its winners: arm holds the best-founded belief of bob and rover.
    negotiation::Evidence e;
    e.beliefs = {Bounds{}, make_bounds({0.2, 0.3}, {0.2, 0.9}), Bounds{},
                 make_bounds({0.25, 0.5}, {1.0, 1.0})};
    e.observations = {0, 6, 0, 8};
    c.evidence = {{2, e}};
    return c;
  }
};

template <>
struct RoundTrip<negotiation::Reply> {
  static constexpr int domain = 172;
  static constexpr const char* name = "NegotiationReply";
  static negotiation::Reply sample() {
    negotiation::Reply r;
    r.task_id = 32;
    r.round = 1;
    r.party = 1;
    r.proposal = 3;
    r.utilities = {0.5, -0.125, 0.25, 0.875};
    negotiation::Evidence e;
    e.beliefs = {make_bounds({0.1, 0.1}, {0.2, 0.2}), make_bounds({0.3, 0.3}, {0.4, 0.4}),
                 make_bounds({0.5, 0.5}, {0.6, 0.6}), make_bounds({0.7, 0.7}, {0.8, 0.8})};
    e.observations = {1, 0, 3, 2};
    r.evidence = e;
    return r;
  }
};

template <>
struct RoundTrip<negotiation::Transcript> {
  static constexpr int domain = 173;
  static constexpr const char* name = "NegotiationTranscript";
  static negotiation::Transcript sample() {
    negotiation::Transcript t;
    t.task_id = 33;
    t.entries = {{10.0, 0, std::nullopt, negotiation::Event::Started, std::nullopt, "4 parties"},
                 {10.25, 1, 2, negotiation::Event::Proposal, 3, "opening"},
                 {10.5, 2, 1, negotiation::Event::Refusal, 1, "no longer a candidate"},
                 {10.75, 2, std::nullopt, negotiation::Event::Agreement, 3, "after 2 rounds"}};
    t.result = negotiation::Result{33, 3, true, 2, "agreement", 0};
    return t;
  }
};

template <>
struct RoundTrip<TaskResult> {
  static constexpr int domain = 179;
  static constexpr const char* name = "TaskResult";
  static TaskResult sample() {
    return {{21, 2, make_task({0.7, 0.2}), false, 1'000'004, 7.75}, true};
  }
};

using Messages = ::testing::Types<TaskRequest, TaskAnnouncement, Preference, Assignment, Outcome,
                                  BeliefUpdate, AgentStatus, CoordinatorStatus, negotiation::Call,
                                  negotiation::Reply, negotiation::Transcript, TaskResult>;

struct MessageName {
  template <typename T>
  static std::string GetName(int) {
    return RoundTrip<T>::name;
  }
};

template <typename T>
class BusRoundTrip : public ::testing::Test {};
TYPED_TEST_SUITE(BusRoundTrip, Messages, MessageName);

TYPED_TEST(BusRoundTrip, EveryFieldArrivesEqual) {
  using Case = RoundTrip<TypeParam>;
  constexpr dds::Topic topic = BusTopic<TypeParam>::topic;
  Inbox<TypeParam> received;
  RejectionLog rejections;
  dds::Bus receiver(default_team(), bus_options(Case::domain, "receiver"),
                    rejections.rejection_handler());
  dds::Bus sender(default_team(), bus_options(Case::domain, "sender"),
                  rejections.rejection_handler());
  subscribe(receiver, received);
  sender.advertise(topic);
  ASSERT_TRUE(wait_matched(sender, receiver, topic))
      << "no match within 10 s on " << topic_name(topic);

  const TypeParam sent = Case::sample();
  ASSERT_TRUE(sender.publish(sent));
  const auto got = received.pop();
  ASSERT_TRUE(got.has_value()) << "nothing arrived on " << topic_name(topic);
  expect_same(sent, *got);
  EXPECT_EQ(received.size(), 0u) << "delivered more than once";
  EXPECT_EQ(rejections.size(), 0u);
}

// A task that waited past max_wait: the assignee's word and the ledger's both say missed (the
// flags a done task never has); a done one carries its finish and the person's capacity then.
TEST(BusRoundTrip, AMissedTaskArrivesMissed) {
  constexpr int kDomain = 181;
  Inbox<Outcome> outcomes;
  Inbox<TaskResult> results;
  RejectionLog rejections;
  dds::Bus receiver(default_team(), bus_options(kDomain, "receiver"),
                    rejections.rejection_handler());
  dds::Bus sender(default_team(), bus_options(kDomain, "sender"), rejections.rejection_handler());
  subscribe(receiver, outcomes);
  subscribe(receiver, results);
  for (auto t : {dds::Topic::Outcomes, dds::Topic::Results}) {
    sender.advertise(t);
    ASSERT_TRUE(wait_matched(sender, receiver, t)) << topic_name(t);
  }
  Outcome missed{13, 1, false, false, true};
  missed.finished = 7.25;
  ASSERT_TRUE(sender.publish(missed));
  // A person's finished task says when, and what their capacity filter said then.
  Outcome done{14, 0, true};
  done.finished = 9.5;
  done.capacity = CapacityReport{0.625, 0.375, 0.0625};
  ASSERT_TRUE(sender.publish(done));
  const TaskResult result{{13, 1, make_task({0.4, 0.4}), true, 3, 2.5}, false, true};
  ASSERT_TRUE(sender.publish(result));
  const auto o = outcomes.pop();
  ASSERT_TRUE(o.has_value());
  expect_same(missed, *o);
  const auto d = outcomes.pop();
  ASSERT_TRUE(d.has_value());
  expect_same(done, *d);
  const auto r = results.pop();
  ASSERT_TRUE(r.has_value());
  expect_same(result, *r);
  EXPECT_EQ(rejections.size(), 0u);
}

TEST(BusOwnSamples, AreNotDeliveredBackToThePublishingBus) {
  constexpr int kDomain = 158;
  constexpr dds::Topic topic = dds::Topic::Outcomes;
  Inbox<Outcome> heard_by_self;
  Inbox<Outcome> heard_by_peer;
  RejectionLog rejections;
  dds::Bus self(default_team(), bus_options(kDomain, "self"), rejections.rejection_handler());
  dds::Bus peer(default_team(), bus_options(kDomain, "peer"), rejections.rejection_handler());
  subscribe(self, heard_by_self);
  subscribe(peer, heard_by_peer);
  self.advertise(topic);
  // self's writer matches both readers: its own participant's and the peer's.
  ASSERT_TRUE(wait_matched(self, peer, topic, 2));
  ASSERT_TRUE(eventually([&] { return self.matched_writers(topic) >= 1; }));

  const Outcome sent{77, 2, true};
  ASSERT_TRUE(self.publish(sent));
  const auto got = heard_by_peer.pop();
  ASSERT_TRUE(got.has_value()) << "the other bus did not receive the sample";
  expect_same(sent, *got);
  EXPECT_FALSE(heard_by_self.pop(kSilence).has_value()) << "a bus received its own sample";
  EXPECT_EQ(rejections.size(), 0u) << "own samples are skipped, not rejected";
}

TEST(BusTransport, UdpOnlyBusesFindEachOtherAndDeliver) {
  constexpr int kDomain = 159;
  constexpr dds::Topic topic = dds::Topic::Assignments;
  Inbox<Assignment> received;
  RejectionLog rejections;
  auto options = [&](const char* name) {
    auto o = bus_options(kDomain, name);
    o.transport = dds::Transport::Udp;
    return o;
  };
  dds::Bus receiver(default_team(), options("receiver"), rejections.rejection_handler());
  dds::Bus sender(default_team(), options("sender"), rejections.rejection_handler());
  subscribe(receiver, received);
  sender.advertise(topic);
  ASSERT_TRUE(wait_matched(sender, receiver, topic));

  const Assignment sent = RoundTrip<Assignment>::sample();
  ASSERT_TRUE(sender.publish(sent));
  const auto got = received.pop();
  ASSERT_TRUE(got.has_value());
  expect_same(sent, *got);
  EXPECT_EQ(rejections.size(), 0u);
}

}  // namespace
}  // namespace trustalloc::test
