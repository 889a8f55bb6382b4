// A hostile or buggy peer: a raw Fast DDS writer (generated types, same topic names, same QoS
// profiles) publishes malformed samples. The bus must drop each one, report it to its
// RejectionHandler with the right reason, topic and sender, never hand it to the data handler,
// and carry on: a valid sample sent afterwards still arrives.
//
// Private domains: 160–168, 174, 175, 120 and 220–223, one per test.

#include "builders.hpp"
#include "bus_fixture.hpp"

#include "trustalloc.h"
#include "trustallocPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

// Not `dds`: Fast DDS declares a global ::dds namespace.
namespace fdds = eprosima::fastdds::dds;

namespace trustalloc::test {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The generated type and pub-sub type of a core message's topic.
// clang-format off
template <typename Core> struct Idl;
template <> struct Idl<TaskRequest> { using Msg = msg::TaskRequest; using PubSub = msg::TaskRequestPubSubType; };
template <> struct Idl<TaskAnnouncement> { using Msg = msg::TaskAnnouncement; using PubSub = msg::TaskAnnouncementPubSubType; };
template <> struct Idl<Preference> { using Msg = msg::Preference; using PubSub = msg::PreferencePubSubType; };
template <> struct Idl<Assignment> { using Msg = msg::AssignmentBatch; using PubSub = msg::AssignmentBatchPubSubType; };
template <> struct Idl<Outcome> { using Msg = msg::OutcomeBatch; using PubSub = msg::OutcomeBatchPubSubType; };
template <> struct Idl<BeliefUpdate> { using Msg = msg::BeliefUpdate; using PubSub = msg::BeliefUpdatePubSubType; };
template <> struct Idl<AgentStatus> { using Msg = msg::AgentStatus; using PubSub = msg::AgentStatusPubSubType; };
template <> struct Idl<negotiation::Reply> { using Msg = msg::NegotiationReply; using PubSub = msg::NegotiationReplyPubSubType; };
template <> struct Idl<negotiation::Call> { using Msg = msg::NegotiationCall; using PubSub = msg::NegotiationCallPubSubType; };
template <> struct Idl<TaskResult> { using Msg = msg::ResultBatch; using PubSub = msg::ResultBatchPubSubType; };
struct TeamTopic {};  // the team's description: no core type, written from the scenario
template <> struct Idl<TeamTopic> { using Msg = msg::TeamDescription; using PubSub = msg::TeamDescriptionPubSubType; };
}  // namespace
template <> struct BusTopic<TeamTopic> { static constexpr dds::Topic topic = dds::Topic::Team; };
namespace {
// clang-format on

/// A participant of its own with T's topic, made exactly as an outside program would: generated
/// types, the topic name of the bus, the profiles of the QoS file.
template <typename Core>
class RawParticipant {
 public:
  explicit RawParticipant(int domain) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(qos_file()) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load " + qos_file());
    }
    participant_ = factory->create_participant_with_profile(domain, "trustalloc.participant");
    if (!participant_) throw std::runtime_error("cannot create the raw participant");
    fdds::TypeSupport type(new typename Idl<Core>::PubSub());
    type.register_type(participant_);
    name_ = dds::topic_name(BusTopic<Core>::topic);
    topic_ = participant_->create_topic(name_, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!topic_) throw std::runtime_error("cannot create the raw topic " + name_);
  }

  ~RawParticipant() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

 protected:
  /// The topic's QoS profile: its name without "trustalloc/".
  std::string profile() const { return name_.substr(name_.find('/') + 1); }

  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Topic* topic_ = nullptr;
  std::string name_;
};

/// One writer of T's topic with the writer profile of the QoS file.
template <typename Core>
class RawWriter : RawParticipant<Core> {
 public:
  using Msg = typename Idl<Core>::Msg;

  /// `adjust` changes the profile's QoS first (a client that gets it wrong).
  explicit RawWriter(int domain, std::function<void(fdds::DataWriterQos&)> adjust = {})
      : RawParticipant<Core>(domain) {
    auto* publisher = this->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (!publisher) throw std::runtime_error("cannot create the raw publisher");
    fdds::DataWriterQos qos;
    publisher->get_datawriter_qos_from_profile(this->profile(), qos);
    if (adjust) adjust(qos);
    writer_ = publisher->create_datawriter(this->topic_, qos);
    if (!writer_) throw std::runtime_error("cannot create a raw writer of " + this->name_);
  }

  bool write(Msg sample) { return writer_->write(&sample); }
  int matched_readers() const {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  /// The writer's GUID as the bus prints it.
  std::string guid() const { return to_text(writer_->guid()); }
  /// Its participant's GUID prefix, as Bus::guid() and Bus::accepted_by_sender() print it.
  std::string participant() const { return to_text(writer_->guid().guidPrefix); }

 private:
  fdds::DataWriter* writer_ = nullptr;
};

/// One reader of T's topic with the reader profile of the QoS file: what an outside program
/// sees on the wire.
template <typename Core>
class RawReader : RawParticipant<Core> {
 public:
  using Msg = typename Idl<Core>::Msg;

  /// `adjust` changes the profile's QoS first (a client that gets it wrong).
  explicit RawReader(int domain, std::function<void(fdds::DataReaderQos&)> adjust = {})
      : RawParticipant<Core>(domain) {
    auto* subscriber = this->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!subscriber) throw std::runtime_error("cannot create the raw subscriber");
    fdds::DataReaderQos qos;
    subscriber->get_datareader_qos_from_profile(this->profile(), qos);
    if (adjust) adjust(qos);
    reader_ = subscriber->create_datareader(this->topic_, qos);
    if (!reader_) throw std::runtime_error("cannot create a raw reader of " + this->name_);
  }

  int matched_writers() const {
    fdds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }
  /// The next sample, waiting up to `timeout`.
  std::optional<Msg> take(std::chrono::milliseconds timeout = kDeliveryTimeout) {
    Msg sample;
    fdds::SampleInfo info;
    const bool got = eventually(
        [&] {
          return reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK &&
                 info.valid_data;
        },
        timeout);
    if (!got) return std::nullopt;
    return sample;
  }

 private:
  fdds::DataReader* reader_ = nullptr;
};

/// A bus subscribed to Core's topic and a raw writer of that topic on the same private domain.
template <typename Core>
class Tampering {
 public:
  using Msg = typename Idl<Core>::Msg;
  static constexpr dds::Topic topic = BusTopic<Core>::topic;

  explicit Tampering(int domain, bool with_rejection_handler = true)
      : raw_(domain),
        bus_(default_team(), bus_options(domain, "victim"),
             with_rejection_handler ? rejections_.rejection_handler() : dds::RejectionHandler{}) {
    subscribe(bus_, delivered_);
  }

  /// Both sides matched (call first, under ASSERT_TRUE).
  bool connected() {
    return eventually(
        [&] { return raw_.matched_readers() >= 1 && bus_.matched_writers(topic) >= 1; });
  }

  /// Writes a sample without looking at what happens to it.
  bool send(const Msg& sample) { return raw_.write(sample); }

  /// Whether writing `sample` gives exactly one rejection for `why`, on the topic, naming the
  /// raw writer, and nothing for the data handler.
  ::testing::AssertionResult rejects(const Msg& sample, Rejection why) {
    if (!raw_.write(sample)) return ::testing::AssertionFailure() << "the raw writer refused it";
    const auto r = rejections_.pop();
    if (!r) return ::testing::AssertionFailure() << "no rejection within 5 s";
    auto result = ::testing::AssertionSuccess();
    bool ok = true;
    auto fail = [&]() -> ::testing::AssertionResult& {
      if (ok) result = ::testing::AssertionFailure();
      ok = false;
      return result;
    };
    if (r->why != why) {
      fail() << "rejected as " << rejection_key(r->why) << ", not " << rejection_key(why) << "; ";
    }
    if (r->topic != topic) fail() << "reported on " << dds::topic_name(r->topic) << "; ";
    if (r->sender.empty()) fail() << "no sender; ";
    if (r->sender != raw_.guid())
      fail() << "sender " << r->sender << ", not " << raw_.guid() << "; ";
    if (delivered_.size() != 0) fail() << "the data handler received it too; ";
    return result;
  }

  /// Writes `sample` and returns what the data handler received for it (checking that nothing
  /// else arrived and nothing was rejected).
  std::optional<Core> expect_delivered(const Msg& sample) {
    if (!raw_.write(sample)) {
      ADD_FAILURE() << "the raw writer refused the sample";
      return std::nullopt;
    }
    auto got = delivered_.pop();
    EXPECT_TRUE(got.has_value()) << "the bus stopped delivering after malformed samples";
    EXPECT_EQ(delivered_.size(), 0u);
    EXPECT_EQ(rejections_.size(), 0u) << "a valid sample was rejected";
    return got;
  }

  const dds::Bus& bus() const { return bus_; }
  const RawWriter<Core>& raw() const { return raw_; }

 private:
  Inbox<Core> delivered_;
  RejectionLog rejections_;
  RawWriter<Core> raw_;
  dds::Bus bus_;  // last: destroyed first, before the inboxes its handlers push into
};

// --- sample builders (generated types) --------------------------------------------------------

msg::TaskRequest task_request(std::uint64_t id, std::vector<double> requirements) {
  msg::TaskRequest m;
  m.task_id(id);
  m.source_id("task-source");  // the team's own source, declared by default
  m.requirements(std::move(requirements));
  return m;
}

msg::TaskAnnouncement announcement(std::uint64_t id, std::vector<double> requirements,
                                   double reward_success) {
  msg::TaskAnnouncement m;
  m.task_id(id);
  m.requirements(std::move(requirements));
  m.reward_success(reward_success);
  m.reward_failure(-0.25);
  m.outcomes_before(3);
  m.ask(true);
  return m;
}

msg::Preference preference(std::uint64_t task, const std::string& agent,
                           const std::string& preferred, std::vector<double> rewards) {
  msg::Preference m;
  m.task_id(task);
  m.agent_id(agent);
  m.preferred(preferred);
  m.expected_rewards(std::move(rewards));
  m.belief_version(12);
  return m;
}

// A batch of one decision.
msg::AssignmentBatch assignment(std::uint64_t task, const std::string& assignee,
                                std::vector<double> requirements) {
  msg::AssignmentEntry e;
  e.task_id(task);
  e.assignee(assignee);
  e.requirements(std::move(requirements));
  e.agreed(true);
  e.sequence_number(task);
  msg::AssignmentBatch m;
  m.entries({e});
  return m;
}

// One result of a batch: `assignee` did `task` and succeeded.
msg::ResultEntry result_entry(std::uint64_t task, const std::string& assignee,
                              std::vector<double> requirements) {
  msg::ResultEntry e;
  e.task_id(task);
  e.assignee(assignee);
  e.requirements(std::move(requirements));
  e.agreed(true);
  e.sequence_number(task);
  e.success(true);
  return e;
}

// A batch of results.
msg::ResultBatch results(std::vector<msg::ResultEntry> entries) {
  msg::ResultBatch m;
  m.entries(std::move(entries));
  return m;
}

// A batch of one outcome.
msg::OutcomeBatch outcome(std::uint64_t task, const std::string& agent, bool success = true) {
  msg::OutcomeEntry e;
  e.task_id(task);
  e.success(success);
  msg::OutcomeBatch m;
  m.agent_id(agent);
  m.entries({e});
  return m;
}

msg::PeerBelief peer(const std::string& id, std::vector<double> lower, std::vector<double> upper,
                     std::uint64_t observations) {
  msg::PeerBelief p;
  p.peer_id(id);
  p.lower(std::move(lower));
  p.upper(std::move(upper));
  p.observations(observations);
  return p;
}

/// A valid belief of every team member, in team order (alice, bob, arm, rover).
std::vector<msg::PeerBelief> team_beliefs() {
  return {peer("alice", {0.1, 0.2}, {0.5, 0.6}, 1), peer("bob", {0.3, 0.1}, {0.9, 0.4}, 2),
          peer("arm", {0.55, 0.25}, {0.65, 0.35}, 3), peer("rover", {0.25, 0.5}, {0.35, 0.6}, 4)};
}

/// Every belief of `agent` at version 8; `full` false: a delta from version 6.
msg::BeliefUpdate beliefs(const std::string& agent, std::vector<msg::PeerBelief> peers,
                          bool full = true) {
  msg::BeliefUpdate m;
  m.agent_id(agent);
  m.version(8);
  m.full(full);
  m.base_version(full ? 0 : 6);
  m.beliefs(std::move(peers));
  return m;
}

msg::AgentStatus agent_status(const std::string& agent) {
  msg::AgentStatus m;
  m.agent_id(agent);
  m.kind("robot");
  m.agent_incarnation(5);
  m.load(2);
  m.executed(9);
  m.successes(6);
  m.rejected_samples(1);
  m.clock_reached(-1);  // not in virtual time
  return m;
}

// --- the tests --------------------------------------------------------------------------------

TEST(BusValidation, TaskRequestsWithBadRequirementsAreRejected) {
  Tampering<TaskRequest> t(160);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(task_request(1, {0.1, 0.2, 0.3}), Rejection::WrongDimension));
  EXPECT_TRUE(t.rejects(task_request(2, {}), Rejection::WrongDimension));
  EXPECT_TRUE(t.rejects(task_request(3, {kNaN, 0.2}), Rejection::NotFinite));
  EXPECT_TRUE(t.rejects(task_request(4, {0.2, kInf}), Rejection::NotFinite));
  EXPECT_TRUE(t.rejects(task_request(5, {0.5, 1.5}), Rejection::OutOfRange));
  EXPECT_TRUE(t.rejects(task_request(6, {-0.01, 0.5}), Rejection::OutOfRange));

  // An arrival outside the shift (scenarios with time).
  auto arriving = [](std::uint64_t id, double minute) {
    msg::TaskRequest m = task_request(id, {0.5, 0.5});
    m.arrival(minute);
    return m;
  };
  EXPECT_TRUE(t.rejects(arriving(8, kNaN), Rejection::NotFinite));
  EXPECT_TRUE(t.rejects(arriving(9, -1.0), Rejection::OutOfRange));

  // A source the scenario does not declare (Scenario::task_sources): rejected, named.
  msg::TaskRequest undeclared = task_request(10, {0.5, 0.5});
  undeclared.source_id("raw-writer");
  EXPECT_TRUE(t.rejects(undeclared, Rejection::UnknownSource));

  const auto got = t.expect_delivered(task_request(7, {0.0, 1.0}));
  ASSERT_TRUE(got.has_value());
  expect_same(TaskRequest{7, make_task({0.0, 1.0})}, *got);
}

TEST(BusValidation, AnnouncementsWithBadRequirementsOrRewardsAreRejected) {
  Tampering<TaskAnnouncement> t(161);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(announcement(1, {0.5}, 1.0), Rejection::WrongDimension));
  EXPECT_TRUE(t.rejects(announcement(2, {0.5, 0.5}, kInf), Rejection::NotFinite));
  EXPECT_TRUE(t.rejects(announcement(3, {0.5, 2.0}, 1.0), Rejection::OutOfRange));

  const auto got = t.expect_delivered(announcement(4, {0.25, 0.5}, 0.75));
  ASSERT_TRUE(got.has_value());
  expect_same(TaskAnnouncement{4, make_task({0.25, 0.5}), 0.75, -0.25, 3, true}, *got);
}

TEST(BusValidation, PreferencesWithBadRewardsOrUnknownAgentsAreRejected) {
  Tampering<Preference> t(162);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(preference(1, "alice", "bob", {0.1, 0.2, 0.3}), Rejection::WrongDimension));
  EXPECT_TRUE(
      t.rejects(preference(2, "alice", "bob", {0.1, kNaN, 0.3, 0.4}), Rejection::NotFinite));
  EXPECT_TRUE(
      t.rejects(preference(3, "mallory", "bob", {0.1, 0.2, 0.3, 0.4}), Rejection::UnknownAgent));
  EXPECT_TRUE(
      t.rejects(preference(4, "alice", "mallory", {0.1, 0.2, 0.3, 0.4}), Rejection::UnknownAgent));

  const auto got = t.expect_delivered(preference(5, "rover", "arm", {0.1, -0.2, 0.3, 0.4}));
  ASSERT_TRUE(got.has_value());
  expect_same(Preference{5, 3, 2, {0.1, -0.2, 0.3, 0.4}, 12}, *got);
}

TEST(BusValidation, AssignmentsToUnknownAgentsAreRejected) {
  Tampering<Assignment> t(163);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(assignment(1, "mallory", {0.2, 0.3}), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(assignment(2, "", {0.2, 0.3}), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(assignment(3, "arm", {0.2, 1.5}), Rejection::OutOfRange));

  const auto got = t.expect_delivered(assignment(4, "bob", {0.2, 0.3}));
  ASSERT_TRUE(got.has_value());
  expect_same(Assignment{4, 1, make_task({0.2, 0.3}), true, 4}, *got);
}

// Each result of a batch is checked on its own: a bad one is rejected and counted, the good ones
// of the same sample are delivered, in order.
TEST(BusValidation, ResultsOfUnknownAgentsOrOutOfRangeAreRejectedEachOnItsOwn) {
  Tampering<TaskResult> t(214);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(
      t.rejects(results({result_entry(1, "mallory", {0.2, 0.3})}), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(results({result_entry(2, "arm", {0.2, 1.5})}), Rejection::OutOfRange));
  msg::ResultEntry done_and_missed = result_entry(3, "arm", {0.2, 0.3});
  done_and_missed.missed(true);  // a missed task was never executed: it cannot have succeeded
  EXPECT_TRUE(t.rejects(results({done_and_missed}), Rejection::OutOfRange));

  const auto got = t.expect_delivered(results({result_entry(4, "bob", {0.2, 0.3})}));
  ASSERT_TRUE(got.has_value());
  expect_same(TaskResult{{4, 1, make_task({0.2, 0.3}), true, 4}, true}, *got);
}

TEST(BusValidation, OutcomesFromUnknownAgentsAreRejected) {
  Tampering<Outcome> t(164);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(outcome(1, "mallory"), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(outcome(2, "Alice"), Rejection::UnknownAgent));

  // A missed task was never executed: it cannot have succeeded or been refused.
  msg::OutcomeBatch done_and_missed = outcome(4, "alice");
  done_and_missed.entries()[0].missed(true);
  EXPECT_TRUE(t.rejects(done_and_missed, Rejection::OutOfRange));
  // A finish before the shift, a capacity outside [0, 1] or not a number.
  msg::OutcomeBatch early = outcome(5, "alice");
  early.entries()[0].finished(-1.0);
  EXPECT_TRUE(t.rejects(early, Rejection::OutOfRange));
  msg::OutcomeBatch overloaded = outcome(6, "alice");
  overloaded.entries()[0].capacity_known(true);
  overloaded.entries()[0].workload(1.5);
  EXPECT_TRUE(t.rejects(overloaded, Rejection::OutOfRange));
  msg::OutcomeBatch unknown = outcome(7, "alice");
  unknown.entries()[0].capacity_known(true);
  unknown.entries()[0].fatigue(std::nan(""));
  EXPECT_TRUE(t.rejects(unknown, Rejection::NotFinite));

  const auto got = t.expect_delivered(outcome(3, "alice"));
  ASSERT_TRUE(got.has_value());
  expect_same(Outcome{3, 0, true}, *got);
}

// What `team run` adds up into `rogue_accepted`: per sending participant, only what reached
// the handlers.
TEST(BusValidation, CountsWhatItAcceptedFromEachSenderAndNothingItRejected) {
  Tampering<Outcome> t(120);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.bus().accepted_by_sender().empty());
  EXPECT_TRUE(t.rejects(outcome(1, "mallory"), Rejection::UnknownAgent));
  EXPECT_TRUE(t.bus().accepted_by_sender().empty());
  ASSERT_TRUE(t.expect_delivered(outcome(2, "alice")).has_value());
  ASSERT_TRUE(t.expect_delivered(outcome(3, "bob")).has_value());
  const auto senders = t.bus().accepted_by_sender();
  ASSERT_EQ(senders.size(), 1u);
  EXPECT_EQ(senders[0].participant, t.raw().participant());
  EXPECT_NE(senders[0].participant, t.bus().guid());
  for (int topic = 0; topic < dds::kTopicCount; ++topic) {
    EXPECT_EQ(senders[0].accepted[topic], topic == static_cast<int>(dds::Topic::Outcomes) ? 2u : 0u)
        << dds::topic_name(static_cast<dds::Topic>(topic));
  }
}

TEST(BusValidation, BeliefUpdatesWithBadBoundsOrUnknownPeersAreRejected) {
  Tampering<BeliefUpdate> t(165);
  ASSERT_TRUE(t.connected());
  auto inverted = team_beliefs();
  inverted[1] = peer("bob", {0.6, 0.1}, {0.5, 0.4}, 2);  // lower > upper in dimension 0
  EXPECT_TRUE(t.rejects(beliefs("arm", inverted), Rejection::OutOfRange));
  auto stranger = team_beliefs();
  stranger[2] = peer("mallory", {0.55, 0.25}, {0.65, 0.35}, 3);
  EXPECT_TRUE(t.rejects(beliefs("arm", stranger), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(beliefs("mallory", team_beliefs()), Rejection::UnknownAgent));
  auto short_list = team_beliefs();
  short_list.pop_back();
  EXPECT_TRUE(t.rejects(beliefs("arm", short_list), Rejection::WrongDimension));
  auto nan_bound = team_beliefs();
  nan_bound[0] = peer("alice", {0.1, kNaN}, {0.5, 0.6}, 1);
  EXPECT_TRUE(t.rejects(beliefs("arm", nan_bound), Rejection::NotFinite));
  auto twice = team_beliefs();
  twice[3] = peer("arm", {0.55, 0.25}, {0.65, 0.35}, 3);  // arm listed twice, rover missing
  EXPECT_TRUE(t.rejects(beliefs("arm", twice), Rejection::Duplicate));

  // Valid, with the peers out of team order: they are placed by id, not by position.
  auto shuffled = team_beliefs();
  std::swap(shuffled[0], shuffled[3]);
  const auto got = t.expect_delivered(beliefs("arm", shuffled));
  ASSERT_TRUE(got.has_value());
  BeliefUpdate expected;
  expected.agent = 2;
  expected.version = 8;
  expected.beliefs = {{0, make_bounds({0.1, 0.2}, {0.5, 0.6}), 1},
                      {1, make_bounds({0.3, 0.1}, {0.9, 0.4}), 2},
                      {2, make_bounds({0.55, 0.25}, {0.65, 0.35}), 3},
                      {3, make_bounds({0.25, 0.5}, {0.35, 0.6}), 4}};
  expect_same(expected, *got);

  // A delta carries only what changed, each member at most once, and follows an older version.
  const auto delta =
      t.expect_delivered(beliefs("arm", {peer("bob", {0.3, 0.1}, {0.9, 0.4}, 2)}, false));
  ASSERT_TRUE(delta.has_value());
  EXPECT_FALSE(delta->full);
  EXPECT_EQ(delta->base_version, 6u);
  ASSERT_EQ(delta->beliefs.size(), 1u);
  EXPECT_EQ(delta->beliefs[0].peer, 1u);
  auto repeated = beliefs(
      "arm", {peer("bob", {0.3, 0.1}, {0.9, 0.4}, 2), peer("bob", {0.3, 0.1}, {0.9, 0.4}, 2)},
      false);
  EXPECT_TRUE(t.rejects(repeated, Rejection::Duplicate));
  auto ahead = beliefs("arm", {peer("bob", {0.3, 0.1}, {0.9, 0.4}, 2)}, false);
  ahead.base_version(9);  // follows a version after its own
  EXPECT_TRUE(t.rejects(ahead, Rejection::OutOfRange));
}

TEST(BusValidation, AgentStatusFromUnknownAgentsIsRejected) {
  Tampering<AgentStatus> t(166);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(agent_status("mallory"), Rejection::UnknownAgent));
  // A person's capacity is a state in [0, 1].
  auto tired = [](double fatigue) {
    msg::AgentStatus m = agent_status("alice");
    m.capacity_known(true);
    m.workload(0.5);
    m.fatigue(fatigue);
    m.fatigue_sd(0.1);
    return m;
  };
  EXPECT_TRUE(t.rejects(tired(1.5), Rejection::OutOfRange));
  EXPECT_TRUE(t.rejects(tired(kNaN), Rejection::NotFinite));
  msg::AgentStatus timeless = agent_status("alice");
  timeless.clock_reached(kNaN);
  EXPECT_TRUE(t.rejects(timeless, Rejection::NotFinite));

  const auto got = t.expect_delivered(agent_status("rover"));
  ASSERT_TRUE(got.has_value());
  expect_same(AgentStatus{3, 5, 2, 9, 6, 1}, *got);
}

TEST(BusValidation, WithoutARejectionHandlerBadSamplesAreDroppedSilently) {
  Tampering<Outcome> t(167, /*with_rejection_handler=*/false);
  ASSERT_TRUE(t.connected());
  ASSERT_TRUE(t.send(outcome(1, "mallory")));
  // Delivery is in order: had the bad sample reached the handler, it would come out first.
  const auto got = t.expect_delivered(outcome(2, "bob", false));
  ASSERT_TRUE(got.has_value());
  expect_same(Outcome{2, 1, false}, *got);
}

msg::NegotiationReply reply(const std::string& party, const std::string& proposal,
                            std::vector<double> utilities,
                            std::vector<msg::PeerBelief> evidence = {}) {
  msg::NegotiationReply m;
  m.task_id(40);
  m.round(1);
  m.party_id(party);
  m.proposal(proposal);
  m.utilities(std::move(utilities));
  m.has_evidence(!evidence.empty());
  m.evidence(std::move(evidence));
  return m;
}

TEST(BusValidation, NegotiationRepliesWithBadUtilitiesIdsOrEvidenceAreRejected) {
  Tampering<negotiation::Reply> t(174);
  ASSERT_TRUE(t.connected());
  EXPECT_TRUE(t.rejects(reply("alice", "bob", {0.1, 0.2, 0.3}), Rejection::WrongDimension));
  EXPECT_TRUE(t.rejects(reply("alice", "bob", {0.1, kNaN, 0.3, 0.4}), Rejection::NotFinite));
  EXPECT_TRUE(t.rejects(reply("mallory", "bob", {0.1, 0.2, 0.3, 0.4}), Rejection::UnknownAgent));
  EXPECT_TRUE(t.rejects(reply("alice", "", {0.1, 0.2, 0.3, 0.4}), Rejection::UnknownAgent));
  auto bad = team_beliefs();
  bad[1] = peer("bob", {0.5, 0.1}, {0.4, 0.4}, 2);  // lower above upper
  EXPECT_TRUE(t.rejects(reply("alice", "bob", {0.1, 0.2, 0.3, 0.4}, bad), Rejection::OutOfRange));

  const auto got = t.expect_delivered(reply("rover", "arm", {0.1, -0.2, 0.3, 0.4}, team_beliefs()));
  ASSERT_TRUE(got.has_value());
  negotiation::Reply expected;
  expected.task_id = 40;
  expected.round = 1;
  expected.party = 3;
  expected.proposal = 2;
  expected.utilities = {0.1, -0.2, 0.3, 0.4};
  expected.evidence = negotiation::Evidence{
      {make_bounds({0.1, 0.2}, {0.5, 0.6}), make_bounds({0.3, 0.1}, {0.9, 0.4}),
       make_bounds({0.55, 0.25}, {0.65, 0.35}), make_bounds({0.25, 0.5}, {0.35, 0.6})},
      {1, 2, 3, 4}};
  expect_same(expected, *got);
}

// Found by fuzzing: a call in which every candidate has refused left a party nothing to propose.
TEST(BusValidation, NegotiationCallsWithoutACandidateOrWithUnknownIdsAreRejected) {
  Tampering<negotiation::Call> t(175);
  ASSERT_TRUE(t.connected());
  auto call = [](std::vector<std::string> refused, std::vector<std::string> parties) {
    msg::NegotiationCall m;
    m.task_id(41);
    m.round(2);
    m.requirements({0.5, 0.5});
    m.parties(parties);
    m.refused(refused);
    return m;
  };
  EXPECT_TRUE(t.rejects(call({"alice", "bob", "arm", "rover"}, {"arm"}), Rejection::OutOfRange));
  EXPECT_TRUE(t.rejects(call({}, {"mallory"}), Rejection::UnknownAgent));
  const auto got = t.expect_delivered(call({"bob"}, {"arm", "rover"}));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->parties, (std::vector<AgentIndex>{2, 3}));
  EXPECT_EQ(got->available, (std::vector<bool>{true, false, true, true}));
}

// What an outside reader sees: every sample whose type has an incarnation field carries the
// incarnation of the process that wrote it (BusOptions::incarnation), so that a restart shows.
TEST(BusIncarnation, EverySampleWithAnIncarnationFieldCarriesTheWritersIncarnation) {
  constexpr int kDomain = 220;
  constexpr std::uint64_t kIncarnation = 0x0123'4567'89ab'cdefULL;
  RawReader<TaskAnnouncement> announcements(kDomain);
  RawReader<Assignment> decisions(kDomain);
  RawReader<Outcome> outcomes(kDomain);
  RawReader<BeliefUpdate> beliefs(kDomain);
  RawReader<negotiation::Reply> replies(kDomain);
  RawReader<TaskResult> results(kDomain);
  dds::BusOptions options = bus_options(kDomain, "writer");
  options.incarnation = kIncarnation;
  dds::Bus bus(default_team(), options, {});
  const dds::Topic topics[] = {dds::Topic::Announcements,      dds::Topic::Assignments,
                               dds::Topic::Outcomes,           dds::Topic::Beliefs,
                               dds::Topic::NegotiationReplies, dds::Topic::Results};
  for (auto t : topics) bus.advertise(t);
  ASSERT_TRUE(eventually([&] {
    bool matched = announcements.matched_writers() && decisions.matched_writers() &&
                   outcomes.matched_writers() && beliefs.matched_writers() &&
                   replies.matched_writers() && results.matched_writers();
    for (auto t : topics) matched = matched && bus.matched_readers(t) >= 1;
    return matched;
  }));
  ASSERT_TRUE(bus.publish(TaskAnnouncement{3, make_task({0.5, 0.5}), 1.0, 0.0, 0, false}));
  Assignment a;
  a.task_id = 3;
  a.assignee = 2;
  a.requirements = make_task({0.5, 0.5});
  a.sequence_number = 1;
  ASSERT_TRUE(bus.publish(std::vector<Assignment>{a}));
  ASSERT_TRUE(bus.publish(std::vector<Outcome>{{3, 2, true}}));
  BeliefUpdate b;
  b.agent = 2;
  b.version = 1;
  b.full = false;
  b.base_version = 0;
  b.beliefs = {{2, make_bounds({0.2, 0.3}, {0.6, 0.9}), 1}};
  ASSERT_TRUE(bus.publish(b));
  negotiation::Reply r;
  r.task_id = 3;
  r.round = 1;
  r.party = 1;
  r.proposal = 2;
  r.utilities = {0.1, 0.2, 0.3, 0.4};
  ASSERT_TRUE(bus.publish(r));
  ASSERT_TRUE(bus.publish(std::vector<TaskResult>{{a, true}}));

  const auto announcement = announcements.take();
  ASSERT_TRUE(announcement.has_value()) << "announcement";
  EXPECT_EQ(announcement->coordinator_incarnation(), kIncarnation);
  const auto decision = decisions.take();
  ASSERT_TRUE(decision.has_value()) << "decision";
  EXPECT_EQ(decision->coordinator_incarnation(), kIncarnation);
  const auto outcome = outcomes.take();
  ASSERT_TRUE(outcome.has_value()) << "outcome";
  EXPECT_EQ(outcome->agent_incarnation(), kIncarnation);
  const auto belief = beliefs.take();
  ASSERT_TRUE(belief.has_value()) << "belief";
  EXPECT_EQ(belief->agent_incarnation(), kIncarnation);
  const auto reply = replies.take();
  ASSERT_TRUE(reply.has_value()) << "reply";
  EXPECT_EQ(reply->agent_incarnation(), kIncarnation);
  const auto result = results.take();
  ASSERT_TRUE(result.has_value()) << "result";
  EXPECT_EQ(result->coordinator_incarnation(), kIncarnation);
}

// What a bus told of remote endpoints whose QoS cannot match its own (Bus::on_incompatible_qos).
class Told {
 public:
  std::function<void(dds::Topic, const std::string&)> handler() {
    return [this](dds::Topic, const std::string& what) {
      std::lock_guard<std::mutex> l(mutex_);
      told_.push_back(what);
    };
  }
  std::vector<std::string> all() const {
    std::lock_guard<std::mutex> l(mutex_);
    return told_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> told_;
};

// A burst of results goes out in samples of at most 64, in the ledger's order, and stays in the
// writer's durable history: a reader that joins later receives every one.
TEST(BusBatches, ABurstOfResultsGoesInSamplesOf64InOrderAndALateReaderGetsThemAll) {
  constexpr int kDomain = 215;
  RawReader<TaskResult> early(kDomain);
  dds::Bus bus(default_team(), bus_options(kDomain, "coordinator"), {});
  bus.advertise(dds::Topic::Results);
  ASSERT_TRUE(eventually([&] {
    return early.matched_writers() == 1 && bus.matched_readers(dds::Topic::Results) == 1;
  }));
  std::vector<TaskResult> burst;
  for (std::uint64_t k = 1; k <= 70; ++k)
    burst.push_back(
        {{k, static_cast<AgentIndex>(k % 4), make_task({0.5, 0.5}), true, k}, k % 2 == 0});
  ASSERT_TRUE(bus.publish(burst));
  RawReader<TaskResult> late(kDomain);
  for (auto* reader : {&early, &late}) {
    std::vector<std::uint64_t> ids;
    std::vector<std::size_t> sizes;
    while (ids.size() < burst.size()) {
      const auto got = reader->take();
      if (!got) break;
      sizes.push_back(got->entries().size());
      for (const auto& e : got->entries()) ids.push_back(e.task_id());
    }
    EXPECT_EQ(sizes, (std::vector<std::size_t>{64, 6})) << (reader == &late ? "late" : "early");
    std::vector<std::uint64_t> expected(burst.size());
    std::iota(expected.begin(), expected.end(), 1);
    EXPECT_EQ(ids, expected);
    EXPECT_FALSE(reader->take(kSilence).has_value()) << "more than the burst";
  }
}

// The resident memory of this process, in bytes (VmRSS).
std::size_t resident_bytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoul(line.substr(6)) * 1024;
  }
  return 0;
}

// The durable history of results holds each sample at its own size: 5,000 one-result samples
// (what a coordinator deciding one task at a time writes) take a few megabytes, not the 200 MB
// of Fast DDS's default pool, which gives every sample the type's largest size (~40 KB).
TEST(BusBatches, TheDurableHistoryOfResultsKeepsEachSampleAtItsOwnSize) {
  constexpr int kDomain = 230;
  dds::Bus bus(default_team(), bus_options(kDomain, "coordinator"), {});
  bus.advertise(dds::Topic::Results);
  ASSERT_TRUE(bus.publish(TaskResult{{1, 0, make_task({0.5, 0.5}), true, 1}, true}));
  const std::size_t before = resident_bytes();
  for (std::uint64_t k = 2; k <= 5000; ++k)
    ASSERT_TRUE(bus.publish(TaskResult{{k, 0, make_task({0.5, 0.5}), true, k}, true}));
  const std::size_t grown = resident_bytes() - before;
  EXPECT_LT(grown, 40u << 20) << "grew by " << (grown >> 20) << " MiB";
  RawReader<TaskResult> late(kDomain);  // and every one is still there for a late reader
  std::size_t results = 0;
  while (results < 5000) {
    const auto got = late.take();
    if (!got) break;
    results += got->entries().size();
  }
  EXPECT_EQ(results, 5000u);
}

// docs/interop.md: a reader with DDS's default ownership (SHARED) of a topic the coordinator
// writes (EXCLUSIVE) matches nothing and receives nothing; the writer's side counts and tells it.
TEST(BusInterop, ASharedReaderOfAnExclusiveTopicReceivesNothingAndTheWriterSaysSo) {
  constexpr int kDomain = 221;
  RawReader<TaskResult> shared(
      kDomain, [](fdds::DataReaderQos& q) { q.ownership().kind = fdds::SHARED_OWNERSHIP_QOS; });
  RawReader<TaskResult> exclusive(kDomain);  // the profile's: EXCLUSIVE
  Told told;
  dds::Bus bus(default_team(), bus_options(kDomain, "coordinator"), {});
  bus.on_incompatible_qos(told.handler());
  bus.advertise(dds::Topic::Results);
  ASSERT_TRUE(eventually([&] {
    return exclusive.matched_writers() == 1 && bus.incompatible_endpoints(dds::Topic::Results) == 1;
  }));
  TaskResult r;
  r.decision.task_id = 5;
  r.decision.assignee = 2;
  r.decision.requirements = make_task({0.5, 0.5});
  r.decision.sequence_number = 1;
  r.success = true;
  ASSERT_TRUE(bus.publish(r));
  const auto got = exclusive.take();
  ASSERT_TRUE(got.has_value());
  ASSERT_EQ(got->entries().size(), 1u);
  EXPECT_EQ(got->entries()[0].task_id(), 5u);
  EXPECT_FALSE(shared.take(kSilence).has_value());
  EXPECT_EQ(shared.matched_writers(), 0);
  EXPECT_EQ(bus.matched_readers(dds::Topic::Results), 1);
  const auto what = told.all();
  ASSERT_EQ(what.size(), 1u);
  EXPECT_NE(what[0].find("trustalloc/results"), std::string::npos) << what[0];
  EXPECT_NE(what[0].find("OWNERSHIP"), std::string::npos) << what[0];
}

// docs/interop.md: a client needs nothing but the domain id. The team's description tells it the
// dimensions, the members, the rewards and costs and the sources; a reader with DDS's default
// ownership (SHARED) that joins after it was written gets it.
TEST(BusInterop, TheTeamsDescriptionTellsALateDefaultReaderWhatItNeeds) {
  constexpr int kDomain = 217;
  const Scenario& team = default_team();
  dds::Bus bus(team, bus_options(kDomain, "coordinator"), {});
  ASSERT_TRUE(bus.publish_team("coordinator"));
  RawReader<TeamTopic> late(
      kDomain, [](fdds::DataReaderQos& q) { q.ownership().kind = fdds::SHARED_OWNERSHIP_QOS; });
  const auto got = late.take();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->coordinator_id().to_string(), "coordinator");
  EXPECT_EQ(got->protocol_version(), dds::kProtocolVersion);
  EXPECT_EQ(got->dimensions(), static_cast<std::uint32_t>(team.dimensions));
  EXPECT_EQ(got->tasks_expected(), static_cast<std::uint64_t>(team.tasks_per_run));
  ASSERT_EQ(got->agents().size(), team.agents.size());
  for (std::size_t k = 0; k < team.agents.size(); ++k) {
    const auto& m = got->agents()[k];
    EXPECT_EQ(m.agent_id().to_string(), team.agents[k].id);
    EXPECT_EQ(m.kind().to_string(), to_string(team.agents[k].kind));
    ASSERT_EQ(m.cost().weights().size(), static_cast<std::size_t>(team.dimensions));
    for (int d = 0; d < team.dimensions; ++d)
      EXPECT_DOUBLE_EQ(m.cost().weights()[d], team.agents[k].cost.weights[d]);
    EXPECT_DOUBLE_EQ(m.cost().bias(), team.agents[k].cost.bias);
  }
  ASSERT_EQ(got->reward_success().weights().size(), static_cast<std::size_t>(team.dimensions));
  EXPECT_DOUBLE_EQ(got->reward_success().weights()[0], team.reward.success.weights[0]);
  EXPECT_DOUBLE_EQ(got->reward_failure().bias(), team.reward.failure.bias);
  ASSERT_EQ(got->task_sources().size(), team.task_sources.size());
  EXPECT_EQ(got->task_sources()[0].to_string(), team.task_sources[0]);
}

// `team status --domain D`: a bus of any team (a stand-in) hears a team's description, and what
// it hears is that team, enough for a bus of its own (an open-ended one: tasks_per_run 0).
TEST(BusInterop, ABusOfAnyTeamHearsATeamsDescriptionAsThatTeam) {
  constexpr int kDomain = 231;
  Scenario team = default_team();
  team.tasks_per_run = 0;
  team.task_sources = {"task-source", "cyclone-client"};
  dds::Bus coordinator(team, bus_options(kDomain, "coordinator"), {});
  ASSERT_TRUE(coordinator.publish_team("coordinator"));
  Scenario stand_in;
  stand_in.dimensions = 1;
  stand_in.agents.resize(1);
  stand_in.agents[0].id = "stand-in";
  dds::Bus listener(stand_in, bus_options(kDomain, "status"), {});
  Inbox<dds::HeardTeam> inbox;
  listener.on_team(inbox.handler());
  const std::optional<dds::HeardTeam> heard = inbox.pop();
  ASSERT_TRUE(heard.has_value());
  EXPECT_EQ(heard->coordinator_id, "coordinator");
  EXPECT_EQ(heard->protocol_version, dds::kProtocolVersion);
  const Scenario& got = heard->team;
  EXPECT_TRUE(got.open_ended());
  EXPECT_EQ(got.dimensions, team.dimensions);
  EXPECT_EQ(got.task_sources, team.task_sources);
  ASSERT_EQ(got.agents.size(), team.agents.size());
  for (std::size_t k = 0; k < team.agents.size(); ++k) {
    EXPECT_EQ(got.agents[k].id, team.agents[k].id);
    EXPECT_EQ(got.agents[k].kind, team.agents[k].kind);
    EXPECT_EQ(got.agents[k].cost.weights, team.agents[k].cost.weights);
  }
  EXPECT_EQ(got.reward.success.weights, team.reward.success.weights);
  dds::Bus of_it(got, bus_options(kDomain, "status-of-it"), {});  // a bus of the team heard
}

// docs/interop.md: a task source whose writer is VOLATILE or BEST_EFFORT is refused by the
// coordinator's reader (TRANSIENT_LOCAL, RELIABLE), which counts and tells it.
TEST(BusInterop, AVolatileOrBestEffortTaskWriterIsRefusedAndTheReaderSaysSo) {
  constexpr int kDomain = 223;
  RawWriter<TaskRequest> volatile_writer(
      kDomain, [](fdds::DataWriterQos& q) { q.durability().kind = fdds::VOLATILE_DURABILITY_QOS; });
  RawWriter<TaskRequest> best_effort(kDomain, [](fdds::DataWriterQos& q) {
    q.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  });
  RawWriter<TaskRequest> proper(kDomain);
  Inbox<TaskRequest> requests;
  Told told;
  dds::Bus bus(default_team(), bus_options(kDomain, "coordinator"), {});
  bus.on_incompatible_qos(told.handler());
  subscribe(bus, requests);
  ASSERT_TRUE(eventually([&] {
    return bus.matched_writers(dds::Topic::TaskRequests) == 1 &&
           bus.incompatible_endpoints(dds::Topic::TaskRequests) == 2;
  })) << bus.matched_writers(dds::Topic::TaskRequests)
      << " matched, " << bus.incompatible_endpoints(dds::Topic::TaskRequests) << " incompatible";
  EXPECT_EQ(proper.matched_readers(), 1);
  EXPECT_EQ(volatile_writer.matched_readers(), 0);
  EXPECT_EQ(best_effort.matched_readers(), 0);
  std::string all;
  for (const auto& t : told.all()) all += t + "\n";
  EXPECT_NE(all.find("DURABILITY"), std::string::npos) << all;
  EXPECT_NE(all.find("RELIABILITY"), std::string::npos) << all;
  EXPECT_NE(all.find("a writer of trustalloc/task_requests"), std::string::npos) << all;
}

}  // namespace
}  // namespace trustalloc::test
