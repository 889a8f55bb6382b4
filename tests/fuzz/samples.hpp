#pragma once
// The IDL sample types fuzz_samples reads, the fixed team it checks them against, and one valid
// sample of each type (make_seeds.cpp writes them as the seed corpus; fuzz_samples may read a
// payload into a sample that holds one already, as a reader that reuses its sample does).
//
// An input of fuzz_samples: byte 0 selects the type ((b & 0x7f) % kTypes, in the order of Type)
// and, with bit 7, a sample holding valid_sample(type) beforehand; the rest is the CDR payload
// exactly as a DataReader would hand it to <Type>PubSubType::deserialize (encapsulation first).

#include "convert.hpp"
#include "trustallocPubSubTypes.h"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/team_beliefs.hpp"

#include <cstdint>

namespace trustalloc::fuzz {

enum class Type : std::uint8_t {
  TaskRequest,
  TaskAnnouncement,
  Preference,
  AssignmentBatch,
  OutcomeBatch,
  BeliefSnapshot,
  AgentStatus,
  CoordinatorStatus,
  NegotiationCall,
  NegotiationReply,
  NegotiationTranscript,
  ResultBatch,
};
inline constexpr int kTypes = 12;

inline const char* name_of(Type t) {
  constexpr const char* names[kTypes] = {
      "TaskRequest",      "TaskAnnouncement",      "Preference",
      "AssignmentBatch",  "OutcomeBatch",          "BeliefSnapshot",
      "AgentStatus",      "CoordinatorStatus",     "NegotiationCall",
      "NegotiationReply", "NegotiationTranscript", "ResultBatch"};
  return names[static_cast<int>(t)];
}

/// The fixed team: config/scenarios/default.yaml (alice, bob: humans; arm, rover: robots; 2
/// dimensions).
inline const Scenario& team() {
  static const Scenario s =
      config::load_scenario(TRUSTALLOC_SOURCE_DIR "/config/scenarios/default.yaml");
  return s;
}

inline const dds::Converter& converter() {
  static const dds::Converter c(team());
  return c;
}

namespace detail {

inline Vector point(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

inline Bounds box(double lower, double upper) {
  return Bounds{Vector::Constant(2, lower), Vector::Constant(2, upper)};
}

inline negotiation::Evidence evidence(double shift) {
  negotiation::Evidence e;
  for (int a = 0; a < 4; ++a) e.beliefs.push_back(box(0.1 * a + shift, 0.5 + 0.1 * a));
  e.observations = {3, 0, 12, 7};
  return e;
}

}  // namespace detail

// One valid sample of each type, built from core values with the Converter (the way the
// services publish them). `variant` picks among a few shapes where a type has several.
inline void valid_sample(msg::TaskRequest& out, int = 0) {
  converter().to_idl(TaskRequest{17, detail::point(0.3, 0.6)}, out);
}
inline void valid_sample(msg::TaskAnnouncement& out, int = 0) {
  converter().to_idl(TaskAnnouncement{17, detail::point(0.3, 0.6), 0.45, 0.0, 12, true}, out);
  out.coordinator_incarnation(99);
}
inline void valid_sample(msg::Preference& out, int = 0) {
  converter().to_idl(Preference{17, 1, 2, {0.2, 0.4, 0.35, 0.1}, 12}, out);
}
inline void valid_sample(msg::AssignmentBatch& out, int = 0) {
  converter().to_idl(std::vector<Assignment>{{17, 2, detail::point(0.3, 0.6), true, 5},
                                             {18, 0, detail::point(0.9, 0.1), false, 6}},
                     out);
  out.coordinator_incarnation(99);
}
inline void valid_sample(msg::ResultBatch& out, int = 0) {
  converter().to_idl(
      std::vector<TaskResult>{{{17, 2, detail::point(0.3, 0.6), true, 5}, true},
                              {{18, 0, detail::point(0.9, 0.1), false, 6}, false, true}},
      out);
  out.coordinator_incarnation(99);
}
inline void valid_sample(msg::OutcomeBatch& out, int = 0) {
  converter().to_idl(std::vector<Outcome>{{17, 2, true}, {21, 2, false}}, out);
  out.agent_incarnation(3);
}
inline void valid_sample(msg::BeliefUpdate& out, int = 0) {
  const auto e = detail::evidence(0.05);
  converter().to_idl(full_update(BeliefSnapshot{1, 40, e.beliefs, e.observations}), out);
  out.agent_incarnation(3);
}
inline void valid_sample(msg::AgentStatus& out, int = 0) {
  converter().to_idl(AgentStatus{3, 2, 1, 30, 21, 0}, out);
}
inline void valid_sample(msg::CoordinatorStatus& out, int = 0) {
  CoordinatorStatus s;
  s.coordinator_id = "coordinator";
  s.incarnation = 99;
  s.tasks_published = 30;
  s.tasks_completed = 28;
  s.tasks_pending = 2;
  s.rejected = 1;
  converter().to_idl(s, out);
}
inline void valid_sample(msg::NegotiationCall& out, int variant = 0) {
  negotiation::Call c;
  c.task_id = 17;
  c.requirements = detail::point(0.3, 0.6);
  c.parties = {0, 1, 2, 3};
  c.available = {true, true, true, true};
  if (variant == 1) {  // round 3: positions, a refusal, shared evidence
    c.round = 3;
    c.parties = {0, 2, 3};
    c.available = {true, false, true, true};
    c.positions = {{0, 2, {0.5, 0.2}, {0}}, {2, 3, {0.3, 0.4}, {}}};  // utilities for arm, rover
    c.in_play = {2, 3};
    c.conflict = 3;
    c.silent_gain = {{1, 0, -1.2}, {0, 1, 0.0}};  // bob, not a party
    c.silent_members = {1, 0};
    c.evidence = {{0, detail::evidence(0.0)}, {3, detail::evidence(0.1)}};
    c.assigned = {4, 0, 7, 2};
  }
  converter().to_idl(c, out);
  out.coordinator_incarnation(99);
}
inline void valid_sample(msg::NegotiationReply& out, int variant = 0) {
  negotiation::Reply r;
  r.task_id = 17;
  r.round = 1;
  r.party = 2;
  r.proposal = 3;
  r.utilities = {0.2, 0.1, 0.3, 0.4};
  if (variant == 1) r.evidence = detail::evidence(0.05);
  if (variant == 2) r.kind = negotiation::ReplyKind::Refuse;
  converter().to_idl(r, out);
  out.agent_incarnation(3);
}
inline void valid_sample(msg::NegotiationTranscript& out, int = 0) {
  negotiation::Transcript t;
  t.task_id = 17;
  using negotiation::Event;
  t.entries = {{10.0, 0, std::nullopt, Event::Started, std::nullopt, "4 parties"},
               {10.01, 1, 0, Event::Proposal, 2, "opening"},
               {10.02, 1, 1, Event::Refusal, 1, "no longer a candidate"},
               {10.25, 2, 0, Event::Concession, 3, "gives up candidate 2"},
               {10.3, 2, std::nullopt, Event::Agreement, 3, "after 2 rounds"}};
  t.result = negotiation::Result{17, 3, true, 2, "agreement", 3};
  converter().to_idl(t, out);
}

}  // namespace trustalloc::fuzz
