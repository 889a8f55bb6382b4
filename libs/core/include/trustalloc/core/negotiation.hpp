#pragma once
/// The negotiation phase: when the agents' preferred assignees for a task differ, a mediator (the
/// coordinator) runs rounds in which every agent — a party — states its proposal and its expected
/// total reward for every candidate, until all propose the same candidate or a bound is reached,
/// in which case the mediator decides by the fallback rule. Pure state machines: messages in,
/// messages out, time as an argument. The protocol and its guarantees: docs/negotiation.md.
///
/// Usage (mediator):
///   Mediator m(settings, context, task, parties, predicted);
///   Mediator::Output out;
///   m.start(now, out);                 // out.calls: publish to the parties
///   m.on_reply(reply, now, out);       // and on_tick / on_party_lost; out.result once decided
/// Usage (party):
///   Party p(self, context, strategy, evaluate, evidence);
///   Reply r = p.on_call(call);         // publish r

#include "trustalloc/core/messages.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace trustalloc::negotiation {

/// How parties move between rounds (see docs/negotiation.md).
enum class StrategyKind {
  Zeuthen,   ///< monotonic concession: the camp whose proposal the team values least concedes
  Evidence,  ///< parties first exchange belief bounds and outcome counts, re-evaluate, then Zeuthen
};

/// "zeuthen" | "evidence".
const char* to_string(StrategyKind s);

/// Bounds of a negotiation; part of a team's scenario.
struct Settings {
  bool enabled = false;                            ///< off: disagreements go to the fallback rule
  StrategyKind strategy = StrategyKind::Evidence;  ///< how parties move
  int max_rounds = 8;                              ///< rounds held at most (≥ 1)
  double round_timeout = 0.25;                     ///< seconds a round waits for replies
  double deadline = 2.0;                           ///< seconds from the start to a decision
  int drop_after = 2;  ///< consecutive missed rounds before a party is dropped
  /// In a team with replicated beliefs: parties that are no candidates and learn alike (the same
  /// model and beliefs about every member) speak through one of them (Mediator::follow).
  bool delegates = true;
};

/// What the fallback rule and the parties' tie-breaks need to know about the team.
struct Context {
  std::vector<AgentKind> kinds;  ///< per candidate
  std::vector<int> assigned;     ///< tasks each candidate has had so far
  double tolerance = 0.0;        ///< α of the allocation rule
  std::size_t size() const { return kinds.size(); }
};

/// A party's evidence about every candidate: what its beliefs rest on.
struct Evidence {
  std::vector<Bounds> beliefs;              ///< per candidate
  std::vector<std::uint64_t> observations;  ///< outcomes learned from, per candidate
};

/// A party's standing in a negotiation.
struct Position {
  AgentIndex party = 0;
  AgentIndex proposal = 0;           ///< candidate it proposes
  std::vector<double> utilities;     ///< its expected total reward per candidate
  std::vector<AgentIndex> conceded;  ///< candidates it gave up: never proposed again
};

/// The product of some members' gains over their conflict utilities, Π (E_i(x) − d_i), kept
/// exactly: how many gains are negative, how many are zero, and Σ log |gain| over the others.
/// The camp scores of Zeuthen's rule (designated_camp, docs/negotiation.md).
struct NashProduct {
  std::uint32_t below = 0;  ///< members for whom x is worth less than their conflict utility
  std::uint32_t level = 0;  ///< members for whom x is worth exactly their conflict utility
  double log_abs = 0.0;     ///< Σ log |E_i(x) − d_i| over the members with a non-zero gain
  void add(double gain);    ///< one more member
  void add(const NashProduct& other);  ///< more members
  bool operator==(const NashProduct& o) const {
    return below == o.below && level == o.level && log_abs == o.log_abs;
  }
};

/// Which of two proposals the team values less by Zeuthen's rule with a conflict point: < 0
/// when `a` concedes first, > 0 when `b` does, 0 on a tie (log products within 1e-9). A
/// proposal that leaves more members below their conflict utility always concedes first; among
/// proposals that leave none below, the smaller product concedes; among proposals that leave the
/// same number k > 0 below, the larger |product| does (for two parties, exactly Zeuthen's
/// comparison of risks).
int compare(const NashProduct& a, const NashProduct& b);

/// Mediator → parties: the state after the previous round; asks for this round's replies. Its
/// size does not grow with the team beyond the parties and the candidates in play: positions
/// carry utilities for the candidates in play only, the non-parties come as one product per such
/// candidate, and the evidence as one belief per candidate at most.
struct Call {
  std::uint64_t task_id = 0;
  int round = 1;                    ///< from 1
  Vector requirements;              ///< of the task
  std::vector<AgentIndex> parties;  ///< still taking part
  std::vector<bool> available;      ///< per candidate; false once refused, dropped or lost
  /// The candidate the fallback rule would pick now: the conflict outcome. A party's conflict
  /// utility is its E for it; nobody concedes to a candidate worth less than that.
  std::optional<AgentIndex> conflict;
  /// Latest, of the parties that answered the last round; each one's utilities are for the
  /// candidates of `in_play`, in that order.
  std::vector<Position> positions;
  /// The candidates the positions propose and the conflict candidate, ascending.
  std::vector<AgentIndex> in_play;
  /// Team members that are not parties, counted as agreeing with their own preference: per
  /// `in_play` candidate, the product of their gains over their conflict utilities (as
  /// designated_camp counts them) and how many of them prefer it. Empty: every member is a party.
  std::vector<NashProduct> silent_gain;
  std::vector<std::uint32_t> silent_members;
  /// Evidence strategy, round 2: the parties re-evaluate on the shared evidence (never empty:
  /// when nobody has seen more of any candidate than anybody else, round 2 is a Zeuthen round).
  bool evidence_round = false;
  /// The shared evidence, reduced to what can change a party's mind: for each candidate that
  /// some sharer has seen more often than another, the belief of the one that saw it most (the
  /// lowest index on a tie), under that party's entry. A party's entry holds only the
  /// candidates it wins (the others have empty bounds and 0 observations).
  std::vector<std::pair<AgentIndex, Evidence>> evidence;
  /// The mediator's tasks assigned per team member, which break near-ties (Context::assigned):
  /// a party reads them instead of its own, which lack the decisions in flight that it has not
  /// heard of (an agent learns others' decisions from their results). Empty: the party's own.
  std::vector<int> assigned;
  /// A party answers once it has learned this many results (its beliefs' version): with
  /// replicated beliefs the coordinator does not wait for the agents to learn the latest result
  /// before it negotiates, so the party does. 0: at once.
  std::uint64_t outcomes_before = 0;
  /// The slot of `candidate` in `in_play`, if it is in play.
  std::optional<std::size_t> slot(AgentIndex candidate) const;
};

/// What a party can answer.
enum class ReplyKind {
  Propose,  ///< here is my proposal
  Refuse,   ///< (a human) I will not take this task
};

/// Party → mediator.
struct Reply {
  std::uint64_t task_id = 0;
  int round = 0;  ///< the call answered
  AgentIndex party = 0;
  ReplyKind kind = ReplyKind::Propose;
  AgentIndex proposal = 0;           ///< Propose: the candidate
  std::vector<double> utilities;     ///< Propose: E per candidate
  std::optional<Evidence> evidence;  ///< Evidence strategy, round 1
};

/// What the transcript records.
enum class Event {
  Started,
  Proposal,
  Concession,
  Reevaluation,
  Refusal,
  Missing,
  Dropped,
  Late,
  Duplicate,
  Malformed,
  Retraction,
  Agreement,
  Fallback,
  Override,
  Predicted,
};
/// "started", "proposal", ... (transcript and JSON).
const char* to_string(Event e);
/// The event called `name`, if any.
std::optional<Event> event_from(const std::string& name);

/// One line of the transcript.
struct TranscriptEntry {
  double time = 0;  ///< mediator's clock
  int round = 0;
  std::optional<AgentIndex> party;  ///< who, when a party did it
  Event event = Event::Started;
  std::optional<AgentIndex> candidate;  ///< proposed, refused, or decided
  std::string detail;                   ///< why, for people
};

/// How a negotiation ended.
struct Result {
  std::uint64_t task_id = 0;
  AgentIndex assignee = 0;
  bool agreed = false;  ///< every remaining party proposed the assignee
  int rounds = 0;       ///< rounds held
  /// "agreement" | "only_candidate" | "max_rounds" | "deadline" | "no_parties"
  std::string reason;
  /// The conflict candidate of the last round (none when no round was held): the parties'
  /// conflict utilities are their E for it.
  std::optional<AgentIndex> conflict;
};

/// A negotiation's full record.
struct Transcript {
  std::uint64_t task_id = 0;
  std::vector<TranscriptEntry> entries;
  std::optional<Result> result;
};

/// The candidate the allocation rule picks from `utilities` among `available` ones (the same
/// tolerance and tie-breaks as every decision). At least one candidate must be available.
AgentIndex best_candidate(const std::vector<double>& utilities, const std::vector<bool>& available,
                          const Context& context);

/// The fallback rule, wherever a decision is made without agreement (negotiation off, a
/// negotiation that ends without one, a reallocation): the best candidate (best_candidate) by
/// the mean of `views`, each one member's expected total reward for every candidate, summed in
/// the order given. No views: every candidate counts zero.
AgentIndex fallback_choice(const std::vector<const std::vector<double>*>& views,
                           const std::vector<bool>& available, const Context& context);

/// Checks a reply's shape against a team of `team_size`; a reason when it is malformed.
std::optional<std::string> malformed(const Reply& reply, std::size_t team_size);

/// The coordinator's side of one negotiation.
class Mediator {
 public:
  /// What to send after an input.
  struct Output {
    std::vector<Call> calls;       ///< to publish to the parties
    std::optional<Result> result;  ///< set once, when the negotiation ends
  };

  /// A negotiation of `task_id` among `parties` (team indices). `predicted[p]`, when not empty,
  /// is the coordinator's estimate of member p's utilities, used by the fallback until p speaks.
  /// `silent`: members that are not parties, counted as agreeing with their own preference (from
  /// `predicted`): in every camp's score, in the camps' sizes and in the fallback's mean.
  /// `available[c]` false: c is no candidate from the start (a lost agent; empty: every member
  /// is one), also for a negotiation that ends before its first round (no parties).
  Mediator(Settings settings, Context context, std::uint64_t task_id, Vector requirements,
           std::vector<AgentIndex> parties, std::vector<std::vector<double>> predicted,
           std::vector<AgentIndex> silent = {}, std::vector<bool> available = {});

  /// Members that are no parties but would answer every round as a party does (the same trust
  /// model and beliefs, so the same replies to the same calls): (follower, delegate) pairs, before
  /// start(). Each follower counts as one more member of its delegate's camp, with its delegate's
  /// latest utilities, in every camp's score, in the camps' sizes and in the fallback's mean.
  void follow(const std::vector<std::pair<AgentIndex, AgentIndex>>& followers);
  /// Opens round 1.
  void start(double now, Output& out);
  /// A party's reply. Late, duplicate and malformed replies are recorded and ignored.
  void on_reply(const Reply& reply, double now, Output& out);
  /// A message that could not be read (dropped by validation before it got here).
  void on_malformed(std::optional<AgentIndex> party, const std::string& what, double now);
  /// A team member is gone (liveliness lost): no candidate any more (unless it is the last one),
  /// and, when it is a party, the negotiation goes on without it.
  void on_party_lost(AgentIndex party, double now, Output& out);
  /// Time passes: closes a round whose timeout has run out, or the negotiation at its deadline.
  void on_tick(double now, Output& out);

  bool finished() const { return transcript_.result.has_value(); }  ///< a result is out
  const Transcript& transcript() const { return transcript_; }      ///< everything so far
  int round() const { return round_; }                              ///< current round
  std::uint64_t task_id() const { return task_id_; }                ///< what is negotiated

 private:
  struct PartyState {
    AgentIndex index = 0;
    bool active = true;
    bool replied = false;          // in the current round
    int replied_round = 0;         // the last round it replied to (0: none)
    int missed = 0;                // consecutive rounds without a reply
    std::optional<Reply> pending;  // this round's counted reply, evaluated when the round closes
    double pending_at = 0;         // when it arrived
    std::optional<Position> position;
    std::optional<Evidence> evidence;
  };
  // An entry of the open round, flushed in order of (party, then arrival) when it closes.
  struct Noted {
    std::size_t party;  // team size: the mediator, or a sender that is no party
    std::uint64_t sequence;
    TranscriptEntry entry;
  };
  PartyState* party(AgentIndex a);
  const PartyState* party(AgentIndex a) const;
  void record(double now, std::optional<AgentIndex> party, Event e, std::optional<AgentIndex> c,
              std::string detail);
  void flush_round();
  void open_round(double now, Output& out);
  void maybe_close(double now, Output& out);
  void close_round(double now, Output& out);
  void drop_missing(double now, bool last);
  void settle_refusals();
  void settle_proposals();
  bool leave(AgentIndex candidate);
  std::vector<const std::vector<double>*> views() const;
  /// A party's latest utilities, or the coordinator's estimate before it speaks (may be empty).
  const std::vector<double>* latest(const PartyState& p) const;
  void finish(double now, AgentIndex assignee, bool agreed, const std::string& reason, Output& out);
  void fallback(double now, const std::string& reason, Output& out);
  void share_evidence(Call& call) const;
  bool all_replied() const;

  Settings settings_;
  Context context_;
  std::uint64_t task_id_;
  Vector requirements_;
  std::vector<PartyState> parties_;                           // by team index
  std::vector<std::vector<double>> predicted_;                // per team member
  std::vector<AgentIndex> silent_;                            // non-parties with a prediction
  std::vector<std::pair<AgentIndex, AgentIndex>> followers_;  // (follower, delegate: a party)
  std::vector<bool> available_;
  std::vector<bool> round_available_;   // as the current round's call gave it
  std::optional<AgentIndex> conflict_;  // the current round's conflict candidate
  std::vector<Noted> noted_;            // the open round's entries
  std::uint64_t sequence_ = 0;
  Transcript transcript_;
  int round_ = 0;
  double started_ = 0, round_started_ = 0;
  bool evidence_round_ = false;  // the current round answers a call carrying evidence
};

/// How a party chooses its proposal each round. Implementations are stateless; what a party
/// remembers between rounds is in PartyMemory.
struct PartyMemory {
  std::set<AgentIndex> conceded;               ///< candidates given up
  std::set<AgentIndex> holdouts;               ///< parties that did not concede when designated
  std::optional<AgentIndex> designated;        ///< camp (proposal) designated to concede last round
  std::vector<AgentIndex> designated_members;  ///< its members then
  bool reevaluated = false;                    ///< evidence already used
};

/// Everything a strategy may look at to choose.
struct PartyView {
  AgentIndex self = 0;
  const Context* context = nullptr;
  std::vector<double> utilities;       ///< own, current
  std::optional<AgentIndex> proposal;  ///< own, current
};

/// A pluggable negotiation strategy.
class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual StrategyKind kind() const = 0;
  /// Shares evidence with its opening proposal.
  virtual bool shares_evidence() const = 0;
  /// The proposal for this round's reply, given the call; updates `memory`.
  virtual AgentIndex next(const PartyView& view, const Call& call, PartyMemory& memory) const = 0;
};

/// The built-in strategies.
std::unique_ptr<Strategy> make_strategy(StrategyKind kind);

/// Which camp (a proposal and the parties proposing it) should concede in this call: the one
/// whose proposal has the smallest product of the parties' utilities, the silent members'
/// included (Zeuthen's rule as Harsanyi stated it, for any number of camps; docs/negotiation.md),
/// skipping `holdouts`; nothing when no camp can.
std::optional<AgentIndex> designated_camp(const Call& call, const Context& context,
                                          const std::set<AgentIndex>& holdouts);

/// Merges shared evidence: for each candidate, the bounds of the party with the most
/// observations of it; on a tie `prefer` (a party keeps its own belief unless someone has seen
/// strictly more), then the lower party index.
std::vector<Bounds> merge_evidence(const std::vector<std::pair<AgentIndex, Evidence>>& evidence,
                                   std::size_t team_size,
                                   std::optional<AgentIndex> prefer = std::nullopt);

/// One agent's side of one negotiation.
class Party {
 public:
  /// Expected total reward per candidate from beliefs about every candidate.
  using Evaluate = std::function<std::vector<double>(const std::vector<Bounds>& beliefs)>;

  /// Party `self`; `evaluate` reads beliefs with this party's own trust model; `evidence` is
  /// what its beliefs rest on (empty: it has only utilities, nothing to share).
  Party(AgentIndex self, Context context, const Strategy& strategy, Evaluate evaluate,
        std::optional<Evidence> evidence);

  /// This round's reply.
  Reply on_call(const Call& call);
  /// A refusal of this round's call (a human who will not take the task).
  Reply refuse(const Call& call) const;

  AgentIndex self() const { return self_; }                            ///< who
  const std::vector<double>& utilities() const { return utilities_; }  ///< current

 private:
  AgentIndex self_;
  Context context_;
  const Strategy& strategy_;
  Evaluate evaluate_;
  std::optional<Evidence> evidence_;
  std::vector<double> utilities_;
  std::optional<AgentIndex> proposal_;
  PartyMemory memory_;
};

}  // namespace trustalloc::negotiation
