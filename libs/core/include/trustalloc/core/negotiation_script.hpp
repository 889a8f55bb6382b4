#pragma once
/// Scripted negotiations (`trustalloc negotiate --script FILE`): a task, agents with beliefs or
/// utilities and scripted behaviours, and the expected result. The format: docs/negotiation.md.
/// The parties' behaviours and the in-memory run live here (pure, virtual clock); the YAML reader
/// is in libs/config and the DDS run in the trustalloc command.

#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <string>
#include <vector>

namespace trustalloc::negotiation {

/// What a scripted party does.
enum class BehaviourKind {
  Honest,        ///< follows the strategy
  Stubborn,      ///< always proposes its opening candidate
  ConcedeAfter,  ///< stubborn for `rounds` rounds, then honest
  Silent,        ///< never replies
  Late,          ///< replies `delay` seconds after each call
  Duplicate,     ///< sends every reply twice
  Garbage,       ///< sends a malformed reply before every honest one
  Crash,         ///< honest until round `rounds`, then gone (over DDS: its participant is deleted)
  Refuse,   ///< a human who refuses the task as soon as it is proposed (by anyone, itself included)
  Retract,  ///< honest, except that once, in the round after its first concession, it proposes
            ///< the candidate it gave up again (which the mediator must refuse)
};

/// "honest", "stubborn", ... (script files).
const char* to_string(BehaviourKind kind);

/// A scripted behaviour and its parameter.
struct Behaviour {
  BehaviourKind kind = BehaviourKind::Honest;
  int rounds = 0;      ///< ConcedeAfter: rounds held; Crash: the round it does not answer
  double delay = 0.0;  ///< Late: seconds
};

/// One agent of a script.
struct ScriptAgent {
  std::string id;
  AgentKind kind = AgentKind::Robot;
  double cost = 0.0;                 ///< cost of giving it the task
  std::vector<double> utilities;     ///< its E per candidate (script order), when given directly
  std::optional<Evidence> evidence;  ///< else: its beliefs about every agent, and their counts
  TrustModelSpec judgement;          ///< how it reads beliefs (natural for humans by default)
  Behaviour behaviour;
  bool candidate = true;  ///< false: a voter only, never given the task
  /// The coordinator's estimate of its E per candidate (empty: none), which the fallback counts
  /// for it until it speaks.
  std::vector<double> predicted;
};

/// What the script expects.
struct Expectation {
  std::optional<std::string> assignee;  ///< who gets the task
  std::optional<bool> agreed;           ///< false: a fallback decision
  std::optional<int> rounds;            ///< exactly this many rounds
  std::optional<std::string> reason;    ///< how it ended: agreement, only_candidate, ...
  int max_rounds = 0;                   ///< at most this many (0: any)
  /// Transcript events that must appear, as (event, agent id) — e.g. ("late", "bob").
  std::vector<std::pair<std::string, std::string>> events;
  /// Transcript events that must not appear, the same way (e.g. ("missing", "arm")).
  std::vector<std::pair<std::string, std::string>> absent;
};

/// A whole script.
struct Script {
  std::string name;
  std::string description;
  Settings settings;    ///< enabled is implied
  Vector requirements;  ///< of the task
  double reward_success = 1.0;
  double reward_failure = 0.0;
  double tolerance = 0.0;           ///< α
  std::vector<ScriptAgent> agents;  ///< parties and candidates, in this order
  Expectation expect;
  std::size_t index_of(const std::string& id) const;  ///< agents.size() when unknown
};

/// The tie-break context of a script's team.
Context context_of(const Script& script);
/// Agent `a`'s expected total reward per candidate from `beliefs` (or its direct utilities).
std::vector<double> utilities_of(const Script& script, AgentIndex a,
                                 const std::vector<Bounds>& beliefs);

/// A reply a scripted party sends, `delay` seconds after the call.
struct Sent {
  double delay = 0.0;
  Reply reply;
};

/// A party with a scripted behaviour.
class ScriptedParty {
 public:
  ScriptedParty(const Script& script, AgentIndex self, const Strategy& strategy);
  /// What it sends in answer to `call` (nothing when silent or crashed).
  std::vector<Sent> on_call(const Call& call);
  /// True from the round at which a Crash behaviour stops it.
  bool crashed_at(int round) const;
  AgentIndex self() const { return party_.self(); }

 private:
  const Script& script_;
  Behaviour behaviour_;
  Party party_;
  std::optional<AgentIndex> opening_;
  bool refused_ = false;
  bool retracted_ = false;
};

/// The mediator of a script's negotiation of task `task_id`: every agent a party, the
/// non-candidates unavailable from the start, the coordinator's estimates where given.
Mediator mediator_of(const Script& script, std::uint64_t task_id);

/// Runs a script with every party in memory on a virtual clock (1 ms ticks). Replies arriving
/// after the decision are still delivered and recorded as late. Replies due at the same moment
/// arrive in the order they were sent; with `order` ≠ 0, in an order drawn from it instead (each
/// party's own replies keep their order, as one DDS writer's do).
Transcript run_in_memory(const Script& script, std::uint64_t order = 0);

/// Where two transcripts of one script differ, entry by entry (times aside; of a `malformed`
/// entry only its round and sender, since a transport may drop an unreadable message before the
/// mediator reads it and say so in its own words); an empty list when they are the same.
std::vector<std::string> transcript_differences(const Script& script, const Transcript& a,
                                                const Transcript& b);

/// Compares a transcript with the script's expectation; an empty list when it matches.
std::vector<std::string> differences(const Script& script, const Transcript& transcript);

}  // namespace trustalloc::negotiation
