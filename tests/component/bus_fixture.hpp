#pragma once
// Helpers of the component tests: real DDS buses inside one process. Each test uses its own
// private domain id (150–199, listed in bus_round_trip_test.cpp and bus_validation_test.cpp) so
// that parallel ctest runs never see each other.
//
// Declare inboxes before the buses whose handlers push into them: members and locals are
// destroyed in reverse order, so the buses (and their DDS threads) go first.

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/dds/bus.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace trustalloc {

// gtest printers, so that failures name the values instead of dumping bytes.
inline void PrintTo(Rejection r, std::ostream* os) {
  *os << rejection_key(r);
}

namespace dds {
inline void PrintTo(Topic t, std::ostream* os) {
  *os << topic_name(t);
}
}  // namespace dds

namespace test {

/// Discovery and matching of two participants.
inline constexpr std::chrono::milliseconds kMatchTimeout{10000};
/// One sample from write to handler, once matched.
inline constexpr std::chrono::milliseconds kDeliveryTimeout{5000};
/// How long "nothing arrives" is watched for.
inline constexpr std::chrono::milliseconds kSilence{300};

/// A path in the source tree.
inline std::string source_path(const std::string& relative) {
  return std::string(TRUSTALLOC_SOURCE_DIR) + "/" + relative;
}

/// The QoS profiles of the project (not whatever FASTDDS_DEFAULT_PROFILES_FILE names).
inline std::string qos_file() {
  return source_path("config/qos/trustalloc.xml");
}

/// config/scenarios/default.yaml: 2 dimensions; alice, bob (humans), arm, rover (robots).
/// Loaded once; buses keep a reference, so it lives for the whole process.
inline const Scenario& default_team() {
  static const Scenario team = config::load_scenario(source_path("config/scenarios/default.yaml"));
  return team;
}

/// Bus options on a private domain with the project's QoS file.
inline dds::BusOptions bus_options(int domain, std::string participant_name) {
  dds::BusOptions options;
  options.domain = domain;
  options.qos_file = qos_file();
  options.participant_name = std::move(participant_name);
  return options;
}

/// Text of anything with operator<< (GUIDs, GUID prefixes).
template <typename T>
std::string to_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

/// Polls `condition` every 10 ms until it holds or `timeout` has passed.
template <typename Condition>
bool eventually(Condition condition, std::chrono::milliseconds timeout = kMatchTimeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

/// What handlers received, filled on DDS threads and read by the test with timed waits.
template <typename T>
class Inbox {
 public:
  Inbox() = default;
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  void push(T value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(value));
    }
    arrived_.notify_all();
  }

  /// A handler that pushes into this inbox (which must outlive whoever calls it).
  std::function<void(const T&)> handler() {
    return [this](const T& value) { push(value); };
  }

  /// The oldest item, removed; nothing when none arrives within `timeout`.
  std::optional<T> pop(std::chrono::milliseconds timeout = kDeliveryTimeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!arrived_.wait_for(lock, timeout, [this] { return !items_.empty(); })) return std::nullopt;
    T value = std::move(items_.front());
    items_.pop_front();
    return value;
  }

  /// Items waiting.
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<T> items_;
};

/// One call of a bus's RejectionHandler.
struct RejectionEvent {
  Rejection why = Rejection::WrongDimension;
  dds::Topic topic = dds::Topic::TaskRequests;
  std::string sender;
};

/// Records every rejection of a bus.
class RejectionLog : public Inbox<RejectionEvent> {
 public:
  /// The handler to give the bus (the log must outlive it).
  dds::RejectionHandler rejection_handler() {
    return [this](Rejection why, dds::Topic topic, const std::string& sender) {
      push(RejectionEvent{why, topic, sender});
    };
  }
};

/// A core message type's topic and the Bus call that subscribes to it.
template <typename T>
struct BusTopic;

#define TRUSTALLOC_BUS_TOPIC(Type, TopicValue, subscribe_call)                 \
  template <>                                                                  \
  struct BusTopic<Type> {                                                      \
    static constexpr dds::Topic topic = dds::Topic::TopicValue;                \
    static void subscribe(dds::Bus& bus, std::function<void(const Type&)> h) { \
      bus.subscribe_call(std::move(h));                                        \
    }                                                                          \
  };
TRUSTALLOC_BUS_TOPIC(TaskRequest, TaskRequests, on_task_request)
TRUSTALLOC_BUS_TOPIC(TaskAnnouncement, Announcements, on_announcement)
TRUSTALLOC_BUS_TOPIC(Preference, Preferences, on_preference)
TRUSTALLOC_BUS_TOPIC(Assignment, Assignments, on_assignment)
TRUSTALLOC_BUS_TOPIC(Outcome, Outcomes, on_outcome)
TRUSTALLOC_BUS_TOPIC(BeliefUpdate, Beliefs, on_beliefs)
TRUSTALLOC_BUS_TOPIC(AgentStatus, AgentStatus, on_agent_status)
TRUSTALLOC_BUS_TOPIC(CoordinatorStatus, CoordinatorStatus, on_coordinator_status)
TRUSTALLOC_BUS_TOPIC(negotiation::Call, NegotiationCalls, on_negotiation_call)
TRUSTALLOC_BUS_TOPIC(negotiation::Reply, NegotiationReplies, on_negotiation_reply)
TRUSTALLOC_BUS_TOPIC(negotiation::Transcript, NegotiationTranscripts, on_negotiation_transcript)
TRUSTALLOC_BUS_TOPIC(TaskResult, Results, on_result)
#undef TRUSTALLOC_BUS_TOPIC

/// Subscribes `bus` to T's topic, delivering into `inbox`.
template <typename T>
void subscribe(dds::Bus& bus, Inbox<T>& inbox) {
  BusTopic<T>::subscribe(bus, inbox.handler());
}

/// Waits until the writer of `t` on `writer` and the reader of `t` on `reader` have matched each
/// other (both directions: a reliable reader drops data from a writer it has not matched yet).
inline bool wait_matched(const dds::Bus& writer, const dds::Bus& reader, dds::Topic t,
                         int readers = 1) {
  return eventually(
      [&] { return writer.matched_readers(t) >= readers && reader.matched_writers(t) >= 1; });
}

/// A vector's values, so that gtest prints and compares them.
inline std::vector<double> values(const Vector& v) {
  return {v.data(), v.data() + v.size()};
}

// Field-by-field comparisons of the core messages: every field, with its name in the message.
inline void expect_same(const TaskRequest& expected, const TaskRequest& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(values(expected.requirements), values(actual.requirements));
  EXPECT_EQ(expected.arrival, actual.arrival);
  EXPECT_EQ(expected.source, actual.source);
}

inline void expect_same(const TaskAnnouncement& expected, const TaskAnnouncement& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(values(expected.requirements), values(actual.requirements));
  EXPECT_EQ(expected.reward_success, actual.reward_success);
  EXPECT_EQ(expected.reward_failure, actual.reward_failure);
  EXPECT_EQ(expected.outcomes_before, actual.outcomes_before);
  EXPECT_EQ(expected.ask, actual.ask);
}

inline void expect_same(const Preference& expected, const Preference& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(expected.agent, actual.agent);
  EXPECT_EQ(expected.preferred, actual.preferred);
  EXPECT_EQ(expected.expected_rewards, actual.expected_rewards);
  EXPECT_EQ(expected.belief_version, actual.belief_version);
}

inline void expect_same(const Assignment& expected, const Assignment& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(expected.assignee, actual.assignee);
  EXPECT_EQ(values(expected.requirements), values(actual.requirements));
  EXPECT_EQ(expected.agreed, actual.agreed);
  EXPECT_EQ(expected.sequence_number, actual.sequence_number);
  EXPECT_EQ(expected.arrival, actual.arrival);
}

inline void expect_same(const TaskResult& expected, const TaskResult& actual) {
  expect_same(expected.decision, actual.decision);
  EXPECT_EQ(expected.success, actual.success);
  EXPECT_EQ(expected.missed, actual.missed);
}

inline void expect_same(const Outcome& expected, const Outcome& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(expected.agent, actual.agent);
  EXPECT_EQ(expected.success, actual.success);
  EXPECT_EQ(expected.refused, actual.refused);
  EXPECT_EQ(expected.missed, actual.missed);
  EXPECT_EQ(expected.finished, actual.finished);
  ASSERT_EQ(expected.capacity.has_value(), actual.capacity.has_value());
  if (expected.capacity) {
    EXPECT_EQ(expected.capacity->u, actual.capacity->u);
    EXPECT_EQ(expected.capacity->f, actual.capacity->f);
    EXPECT_EQ(expected.capacity->f_sd, actual.capacity->f_sd);
  }
}

inline void expect_same(const negotiation::Evidence& expected,
                        const negotiation::Evidence& actual) {
  ASSERT_EQ(expected.beliefs.size(), actual.beliefs.size());
  for (std::size_t p = 0; p < expected.beliefs.size(); ++p) {
    EXPECT_EQ(values(expected.beliefs[p].lower), values(actual.beliefs[p].lower));
    EXPECT_EQ(values(expected.beliefs[p].upper), values(actual.beliefs[p].upper));
  }
  EXPECT_EQ(expected.observations, actual.observations);
}

inline void expect_same(const BeliefUpdate& expected, const BeliefUpdate& actual) {
  EXPECT_EQ(expected.agent, actual.agent);
  EXPECT_EQ(expected.version, actual.version);
  EXPECT_EQ(expected.full, actual.full);
  EXPECT_EQ(expected.base_version, actual.base_version);
  ASSERT_EQ(expected.beliefs.size(), actual.beliefs.size());
  for (std::size_t k = 0; k < expected.beliefs.size(); ++k) {
    EXPECT_EQ(expected.beliefs[k].peer, actual.beliefs[k].peer);
    EXPECT_EQ(values(expected.beliefs[k].bounds.lower), values(actual.beliefs[k].bounds.lower));
    EXPECT_EQ(values(expected.beliefs[k].bounds.upper), values(actual.beliefs[k].bounds.upper));
    EXPECT_EQ(expected.beliefs[k].observations, actual.beliefs[k].observations);
  }
}

inline void expect_same(const AgentStatus& expected, const AgentStatus& actual) {
  EXPECT_EQ(expected.agent, actual.agent);
  EXPECT_EQ(expected.incarnation, actual.incarnation);
  EXPECT_EQ(expected.load, actual.load);
  EXPECT_EQ(expected.executed, actual.executed);
  EXPECT_EQ(expected.successes, actual.successes);
  EXPECT_EQ(expected.rejected, actual.rejected);
  EXPECT_EQ(expected.capacity, actual.capacity);
  EXPECT_EQ(expected.workload, actual.workload);
  EXPECT_EQ(expected.fatigue, actual.fatigue);
  EXPECT_EQ(expected.fatigue_sd, actual.fatigue_sd);
  EXPECT_EQ(expected.clock_reached, actual.clock_reached);
  EXPECT_EQ(expected.outcomes_published, actual.outcomes_published);
}

inline void expect_same(const CoordinatorStatus& expected, const CoordinatorStatus& actual) {
  EXPECT_EQ(expected.coordinator_id, actual.coordinator_id);
  EXPECT_EQ(expected.incarnation, actual.incarnation);
  EXPECT_EQ(expected.tasks_published, actual.tasks_published);
  EXPECT_EQ(expected.tasks_completed, actual.tasks_completed);
  EXPECT_EQ(expected.tasks_pending, actual.tasks_pending);
  EXPECT_EQ(expected.rejected, actual.rejected);
  EXPECT_EQ(expected.finished, actual.finished);
  EXPECT_EQ(expected.beliefs_wanted, actual.beliefs_wanted);
  EXPECT_EQ(expected.clock, actual.clock);
  EXPECT_EQ(expected.latest_task, actual.latest_task);
}

inline void expect_same(const negotiation::Call& expected, const negotiation::Call& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(expected.round, actual.round);
  EXPECT_EQ(values(expected.requirements), values(actual.requirements));
  EXPECT_EQ(expected.parties, actual.parties);
  EXPECT_EQ(expected.available, actual.available);
  ASSERT_EQ(expected.positions.size(), actual.positions.size());
  for (std::size_t k = 0; k < expected.positions.size(); ++k) {
    EXPECT_EQ(expected.positions[k].party, actual.positions[k].party);
    EXPECT_EQ(expected.positions[k].proposal, actual.positions[k].proposal);
    EXPECT_EQ(expected.positions[k].utilities, actual.positions[k].utilities);
    EXPECT_EQ(expected.positions[k].conceded, actual.positions[k].conceded);
  }
  EXPECT_EQ(expected.in_play, actual.in_play);
  EXPECT_EQ(expected.conflict, actual.conflict);
  EXPECT_EQ(expected.silent_gain, actual.silent_gain);
  EXPECT_EQ(expected.silent_members, actual.silent_members);
  EXPECT_EQ(expected.assigned, actual.assigned);
  EXPECT_EQ(expected.evidence_round, actual.evidence_round);
  ASSERT_EQ(expected.evidence.size(), actual.evidence.size());
  for (std::size_t k = 0; k < expected.evidence.size(); ++k) {
    EXPECT_EQ(expected.evidence[k].first, actual.evidence[k].first);
    expect_same(expected.evidence[k].second, actual.evidence[k].second);
  }
}

inline void expect_same(const negotiation::Reply& expected, const negotiation::Reply& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  EXPECT_EQ(expected.round, actual.round);
  EXPECT_EQ(expected.party, actual.party);
  EXPECT_EQ(expected.kind, actual.kind);
  EXPECT_EQ(expected.proposal, actual.proposal);
  EXPECT_EQ(expected.utilities, actual.utilities);
  ASSERT_EQ(expected.evidence.has_value(), actual.evidence.has_value());
  if (expected.evidence) expect_same(*expected.evidence, *actual.evidence);
}

inline void expect_same(const negotiation::Transcript& expected,
                        const negotiation::Transcript& actual) {
  EXPECT_EQ(expected.task_id, actual.task_id);
  ASSERT_TRUE(actual.result.has_value());
  EXPECT_EQ(expected.result->assignee, actual.result->assignee);
  EXPECT_EQ(expected.result->agreed, actual.result->agreed);
  EXPECT_EQ(expected.result->rounds, actual.result->rounds);
  EXPECT_EQ(expected.result->reason, actual.result->reason);
  EXPECT_EQ(expected.result->conflict, actual.result->conflict);
  ASSERT_EQ(expected.entries.size(), actual.entries.size());
  for (std::size_t k = 0; k < expected.entries.size(); ++k) {
    const auto &e = expected.entries[k], &a = actual.entries[k];
    EXPECT_DOUBLE_EQ(e.time - expected.entries.front().time, a.time);  // relative to the start
    EXPECT_EQ(e.round, a.round);
    EXPECT_EQ(e.party, a.party);
    EXPECT_EQ(e.event, a.event);
    EXPECT_EQ(e.candidate, a.candidate);
    EXPECT_EQ(e.detail, a.detail);
  }
}

}  // namespace test
}  // namespace trustalloc
