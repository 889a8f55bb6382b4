#pragma once
// The one place where IDL types meet core types. to_idl fills a sample from a core value;
// from_idl validates a received sample and returns the core value or why it was rejected.

#include "trustalloc.h"
#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <unordered_map>
#include <variant>

namespace trustalloc::dds {

template <typename T>
using Checked = std::variant<T, Rejection>;

/// What the team description says beyond the scenario: who writes it.
struct TeamCard {
  std::string coordinator_id;
};

/// Converts with the team's ids and dimensions.
class Converter {
 public:
  /// `incarnation`: this process's, stamped on every sample it writes whose type has an
  /// incarnation field (announcements, decisions, outcomes, beliefs, negotiation rounds and
  /// replies; the two statuses carry their node's own).
  explicit Converter(const Scenario& team, std::uint64_t incarnation = 0);

  void to_idl(const TaskRequest& in, msg::TaskRequest& out) const;
  void to_idl(const TaskAnnouncement& in, msg::TaskAnnouncement& out) const;
  void to_idl(const Preference& in, msg::Preference& out) const;
  void to_idl(const std::vector<Assignment>& in, msg::AssignmentBatch& out) const;
  /// All of `in` must be outcomes of the same agent.
  void to_idl(const std::vector<Outcome>& in, msg::OutcomeBatch& out) const;
  void to_idl(const BeliefUpdate& in, msg::BeliefUpdate& out) const;
  void to_idl(const AgentStatus& in, msg::AgentStatus& out) const;
  void to_idl(const CoordinatorStatus& in, msg::CoordinatorStatus& out) const;
  void to_idl(const std::vector<TaskResult>& in, msg::ResultBatch& out) const;
  /// The scenario's public part: dimensions, members, rewards and costs, sources.
  void to_idl(const TeamCard& in, msg::TeamDescription& out) const;

  Checked<TaskRequest> from_idl(const msg::TaskRequest& in) const;
  Checked<TaskAnnouncement> from_idl(const msg::TaskAnnouncement& in) const;
  Checked<Preference> from_idl(const msg::Preference& in) const;
  /// Each entry checked on its own: one bad decision does not hide the good ones.
  std::vector<Checked<Assignment>> from_idl(const msg::AssignmentBatch& in) const;
  /// An unknown sender rejects the whole batch, once.
  std::vector<Checked<Outcome>> from_idl(const msg::OutcomeBatch& in) const;
  Checked<BeliefUpdate> from_idl(const msg::BeliefUpdate& in) const;
  Checked<AgentStatus> from_idl(const msg::AgentStatus& in) const;
  Checked<CoordinatorStatus> from_idl(const msg::CoordinatorStatus& in) const;
  /// Checked on its own, not against this converter's team.
  Checked<HeardTeam> from_idl(const msg::TeamDescription& in) const;
  /// Each entry checked on its own, as decisions are.
  std::vector<Checked<TaskResult>> from_idl(const msg::ResultBatch& in) const;

  // Negotiation (convert_negotiation.cpp). A reply may name an out-of-team candidate on purpose
  // (scripted garbage): it goes out as an empty id and is rejected on arrival.
  void to_idl(const negotiation::Call& in, msg::NegotiationCall& out) const;
  void to_idl(const negotiation::Reply& in, msg::NegotiationReply& out) const;
  void to_idl(const negotiation::Transcript& in, msg::NegotiationTranscript& out) const;
  Checked<negotiation::Call> from_idl(const msg::NegotiationCall& in) const;
  Checked<negotiation::Reply> from_idl(const msg::NegotiationReply& in) const;
  Checked<negotiation::Transcript> from_idl(const msg::NegotiationTranscript& in) const;

 private:
  std::optional<Rejection> check_point(const std::vector<double>& v, Vector& out) const;
  std::optional<AgentIndex> index(const std::string& id) const;
  std::string id_of(AgentIndex a) const;
  Checked<TaskResult> result(const msg::ResultEntry& in) const;
  std::optional<Rejection> check_utilities(const std::vector<double>& u, std::size_t size) const;
  void to_idl(const std::vector<Bounds>& beliefs, const std::vector<std::uint64_t>& observations,
              std::vector<msg::PeerBelief>& out) const;
  /// Every member once; `partial`: each at most once (the others: empty bounds, 0 observations).
  std::optional<Rejection> from_idl(const std::vector<msg::PeerBelief>& in,
                                    negotiation::Evidence& out, bool partial = false) const;

  const Scenario& team_;
  std::uint64_t incarnation_;
  std::unordered_map<std::string, AgentIndex> ids_;
};

}  // namespace trustalloc::dds
