#pragma once
/// The team's topics, in one table: what the bus creates, what `trustalloc security init`
/// permits to whom, and what the tests check against idl/trustalloc.idl. Adding a topic means an
/// IDL type, a row here (and an enumerator), its converter (libs/dds/src/convert*.cpp and the
/// bus's Idl<> trait), a QoS profile — docs/architecture.md, "Adding a topic".

#include <cstdint>

namespace trustalloc::dds {

/// The protocol's version, in `TeamDescription`: raised when a topic's type or meaning changes
/// (2: results in batches, `ResultBatch`).
inline constexpr std::uint32_t kProtocolVersion = 2;

/// The topics, in the order of kTopics.
enum class Topic {
  TaskRequests,
  Announcements,
  Preferences,
  Assignments,
  Outcomes,
  Beliefs,
  AgentStatus,
  CoordinatorStatus,
  NegotiationCalls,
  NegotiationReplies,
  NegotiationTranscripts,
  Results,
  /// What a client needs to know of the team (dimensions, members, rewards and costs, sources).
  Team,
  /// The coordinator's decisions again, each sent only to its assignee: the assignee hears its
  /// task after one send instead of behind every teammate's copy of the broadcast
  /// (docs/architecture.md, "Direct delivery"). The broadcast stays authoritative.
  DirectAssignments,
  /// A negotiation round, sent to each of its parties alone: an agent that is not a party hears
  /// nothing of it (docs/negotiation.md, "Who takes part").
  DirectCalls,
};

/// Who publishes a topic (DDS Security grants it to them alone).
enum class Publisher { TaskSource, Coordinator, Agent };

/// How a topic's samples are partitioned.
enum class Partition {
  Shared,  ///< the default partition
  Agent,   ///< secured teams: each agent writes in its own "agent.<id>", so none speaks for another
  Direct,  ///< the coordinator writes to each agent in "to.<id>", which only that agent may read
};

struct TopicInfo {
  Topic topic;
  const char* name;      ///< the DDS topic name; its QoS profile is the name after "trustalloc/"
  const char* idl_type;  ///< the struct in idl/trustalloc.idl
  const char* key;       ///< its @key fields, comma-separated; "" when unkeyed
  Publisher publisher;
  Partition partition;
};

inline constexpr TopicInfo kTopics[] = {
    {Topic::TaskRequests, "trustalloc/task_requests", "TaskRequest", "task_id",
     Publisher::TaskSource, Partition::Shared},
    {Topic::Announcements, "trustalloc/announcements", "TaskAnnouncement", "task_id",
     Publisher::Coordinator, Partition::Shared},
    {Topic::Preferences, "trustalloc/preferences", "Preference", "task_id,agent_id",
     Publisher::Agent, Partition::Agent},
    {Topic::Assignments, "trustalloc/assignments", "AssignmentBatch", "", Publisher::Coordinator,
     Partition::Shared},
    {Topic::Outcomes, "trustalloc/outcomes", "OutcomeBatch", "", Publisher::Agent,
     Partition::Agent},
    {Topic::Beliefs, "trustalloc/beliefs", "BeliefUpdate", "agent_id", Publisher::Agent,
     Partition::Agent},
    {Topic::AgentStatus, "trustalloc/agent_status", "AgentStatus", "agent_id", Publisher::Agent,
     Partition::Agent},
    {Topic::CoordinatorStatus, "trustalloc/coordinator_status", "CoordinatorStatus",
     "coordinator_id", Publisher::Coordinator, Partition::Shared},
    {Topic::NegotiationCalls, "trustalloc/negotiation_calls", "NegotiationCall", "",
     Publisher::Coordinator, Partition::Shared},
    {Topic::NegotiationReplies, "trustalloc/negotiation_replies", "NegotiationReply", "",
     Publisher::Agent, Partition::Agent},
    {Topic::NegotiationTranscripts, "trustalloc/negotiation_transcripts", "NegotiationTranscript",
     "", Publisher::Coordinator, Partition::Shared},
    {Topic::Results, "trustalloc/results", "ResultBatch", "", Publisher::Coordinator,
     Partition::Shared},
    {Topic::Team, "trustalloc/team", "TeamDescription", "coordinator_id", Publisher::Coordinator,
     Partition::Shared},
    {Topic::DirectAssignments, "trustalloc/direct_assignments", "AssignmentBatch", "",
     Publisher::Coordinator, Partition::Direct},
    {Topic::DirectCalls, "trustalloc/direct_negotiation_calls", "NegotiationCall", "",
     Publisher::Coordinator, Partition::Direct},
};

/// How many topics there are.
inline constexpr int kTopicCount = static_cast<int>(sizeof(kTopics) / sizeof(kTopics[0]));

constexpr bool topics_in_order() {
  for (int i = 0; i < kTopicCount; ++i) {
    if (static_cast<int>(kTopics[i].topic) != i) return false;
  }
  return true;
}
static_assert(topics_in_order(), "kTopics lists the topics in the order of enum Topic");

constexpr const TopicInfo& topic_info(Topic t) {
  return kTopics[static_cast<int>(t)];
}
/// The DDS topic name of `t` ("trustalloc/assignments", ...).
constexpr const char* topic_name(Topic t) {
  return topic_info(t).name;
}
/// Its position among the topics of the same partition kind (the direct topics' writers per agent).
constexpr int index_within(Topic t) {
  int i = 0;
  for (int k = 0; k < static_cast<int>(t); ++k)
    i += kTopics[k].partition == topic_info(t).partition;
  return i;
}
/// How many topics have partition kind `p`.
constexpr int count_of(Partition p) {
  int n = 0;
  for (const auto& t : kTopics) n += t.partition == p;
  return n;
}

}  // namespace trustalloc::dds
