#include "trustalloc/core/negotiation.hpp"

#include "trustalloc/core/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace trustalloc::negotiation {

const char* to_string(StrategyKind s) {
  return s == StrategyKind::Zeuthen ? "zeuthen" : "evidence";
}

const char* to_string(Event e) {
  switch (e) {
    case Event::Started:
      return "started";
    case Event::Proposal:
      return "proposal";
    case Event::Concession:
      return "concession";
    case Event::Reevaluation:
      return "reevaluation";
    case Event::Refusal:
      return "refusal";
    case Event::Missing:
      return "missing";
    case Event::Dropped:
      return "dropped";
    case Event::Late:
      return "late";
    case Event::Duplicate:
      return "duplicate";
    case Event::Malformed:
      return "malformed";
    case Event::Retraction:
      return "retraction";
    case Event::Agreement:
      return "agreement";
    case Event::Fallback:
      return "fallback";
  }
  return "?";
}

std::optional<Event> event_from(const std::string& name) {
  for (int e = 0; e <= static_cast<int>(Event::Fallback); ++e) {
    if (name == to_string(static_cast<Event>(e))) return static_cast<Event>(e);
  }
  return std::nullopt;
}

std::optional<std::size_t> Call::slot(AgentIndex candidate) const {
  const auto it = std::lower_bound(in_play.begin(), in_play.end(), candidate);
  if (it == in_play.end() || *it != candidate) return std::nullopt;
  return static_cast<std::size_t>(it - in_play.begin());
}

namespace {

// The log utility designated_camp counts: a utility ≤ 0 counts as 1e-12 (conflict is worth 0).
double log_utility(double u) {
  return std::log(std::max(u, 1e-12));
}

}  // namespace

AgentIndex best_candidate(const std::vector<double>& utilities, const std::vector<bool>& available,
                          const Context& context) {
  // allocate() over the available candidates only, mapped back to team indices.
  std::vector<Candidate> candidates;
  std::vector<AgentIndex> index;
  for (AgentIndex c = 0; c < utilities.size(); ++c) {
    if (!available[c]) continue;
    candidates.push_back({utilities[c], context.assigned[c], context.kinds[c]});
    index.push_back(c);
  }
  if (candidates.empty()) throw std::invalid_argument("best_candidate: no candidate available");
  return index[allocate(candidates, context.tolerance).agent];
}

std::optional<std::string> malformed(const Reply& reply, std::size_t team_size) {
  if (reply.party >= team_size) return "unknown party";
  if (reply.round < 1) return "round " + std::to_string(reply.round);
  if (reply.kind == ReplyKind::Refuse) return std::nullopt;
  if (reply.proposal >= team_size) return "proposes an unknown candidate";
  if (reply.utilities.size() != team_size) {
    return "utilities for " + std::to_string(reply.utilities.size()) + " candidates, expected " +
           std::to_string(team_size);
  }
  for (double u : reply.utilities) {
    if (!std::isfinite(u)) return "utility not finite";
  }
  if (reply.evidence) {
    const auto& e = *reply.evidence;
    if (e.beliefs.size() != team_size || e.observations.size() != team_size)
      return "evidence of the wrong size";
    for (const auto& b : e.beliefs) {
      if (check_bounds(b, b.dimensions())) return "evidence with invalid bounds";
    }
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Mediator

Mediator::Mediator(Settings settings, Context context, std::uint64_t task_id, Vector requirements,
                   std::vector<AgentIndex> parties, std::vector<std::vector<double>> predicted,
                   std::vector<AgentIndex> silent, std::vector<bool> available)
    : settings_(settings),
      context_(std::move(context)),
      task_id_(task_id),
      requirements_(std::move(requirements)),
      predicted_(std::move(predicted)),
      available_(context_.size(), true) {
  predicted_.resize(context_.size());
  if (!available.empty()) {
    if (available.size() != context_.size())
      throw std::invalid_argument("Mediator: availability of another team");
    // One candidate always stays (as on_party_lost keeps one).
    if (std::find(available.begin(), available.end(), true) != available.end())
      available_ = std::move(available);
  }
  for (AgentIndex a : parties) {
    if (a >= context_.size()) throw std::invalid_argument("Mediator: party outside the team");
    PartyState s;
    s.index = a;
    parties_.push_back(s);
  }
  for (AgentIndex a : silent) {
    if (a < context_.size() && predicted_[a].size() == context_.size() && !party(a))
      silent_.push_back(a);
  }
  transcript_.task_id = task_id;
}

Mediator::PartyState* Mediator::party(AgentIndex a) {
  for (auto& p : parties_) {
    if (p.index == a) return &p;
  }
  return nullptr;
}

void Mediator::record(double now, std::optional<AgentIndex> who, Event e,
                      std::optional<AgentIndex> c, std::string detail) {
  transcript_.entries.push_back({now, round_, who, e, c, std::move(detail)});
}

void Mediator::start(double now, Output& out) {
  started_ = now;
  record(now, std::nullopt, Event::Started, std::nullopt,
         std::to_string(parties_.size()) + " parties, strategy " + to_string(settings_.strategy) +
             ", at most " + std::to_string(settings_.max_rounds) + " rounds");
  if (parties_.empty()) return fallback(now, "no_parties", out);
  open_round(now, out);
}

void Mediator::open_round(double now, Output& out) {
  ++round_;
  round_started_ = now;
  Call call;
  call.task_id = task_id_;
  call.round = round_;
  call.requirements = requirements_;
  call.available = available_;
  call.assigned = context_.assigned;
  for (auto& p : parties_) {
    p.replied = false;
    if (!p.active) continue;
    call.parties.push_back(p.index);
    // A party that missed the last round anchors no camp: nobody concedes to a silent party.
    if (p.position && p.missed == 0) call.positions.push_back(*p.position);
  }
  // Utilities only for the candidates proposed: all that the parties read of each other's.
  for (const auto& p : call.positions) call.in_play.push_back(p.proposal);
  std::sort(call.in_play.begin(), call.in_play.end());
  call.in_play.erase(std::unique(call.in_play.begin(), call.in_play.end()), call.in_play.end());
  for (auto& p : call.positions) {
    std::vector<double> in_play;
    for (AgentIndex c : call.in_play) in_play.push_back(p.utilities[c]);
    p.utilities = std::move(in_play);
  }
  if (!silent_.empty()) {
    call.silent_log_utility.assign(call.in_play.size(), 0.0);
    call.silent_members.assign(call.in_play.size(), 0);
    for (AgentIndex s : silent_) {
      const auto& u = predicted_[s];
      for (std::size_t k = 0; k < call.in_play.size(); ++k)
        call.silent_log_utility[k] += log_utility(u[call.in_play[k]]);
      if (auto k = call.slot(best_candidate(u, available_, context_))) ++call.silent_members[*k];
    }
  }
  if (settings_.strategy == StrategyKind::Evidence && round_ == 2) share_evidence(call);
  evidence_round_ = call.evidence_round;
  out.calls.push_back(std::move(call));
}

void Mediator::share_evidence(Call& call) const {
  // What merge_evidence would pick for a party from everyone's evidence, that party's own
  // included: the belief of whoever saw the candidate most, its own on a tie. So one belief per
  // candidate is all a party needs — and none where every sharer saw it equally often.
  const std::size_t n = context_.size();
  std::vector<const PartyState*> sharers;
  for (const auto& p : parties_) {
    if (p.evidence) sharers.push_back(&p);
  }
  call.evidence_round = !sharers.empty();
  std::map<AgentIndex, Evidence> by_holder;
  for (std::size_t c = 0; c < n; ++c) {
    const PartyState* best = nullptr;
    std::uint64_t least = std::numeric_limits<std::uint64_t>::max();
    for (const PartyState* p : sharers) {
      const std::uint64_t obs = p->evidence->observations[c];
      least = std::min(least, obs);
      const std::uint64_t held = best ? best->evidence->observations[c] : 0;
      if (!best || obs > held || (obs == held && p->index < best->index)) best = p;
    }
    if (!best || best->evidence->observations[c] == least) continue;
    Evidence& e = by_holder[best->index];
    if (e.beliefs.empty()) {
      e.beliefs.assign(n, Bounds{});
      e.observations.assign(n, 0);
    }
    e.beliefs[c] = best->evidence->beliefs[c];
    e.observations[c] = best->evidence->observations[c];
  }
  for (auto& [holder, e] : by_holder) call.evidence.emplace_back(holder, std::move(e));
}

bool Mediator::all_replied() const {
  return std::all_of(parties_.begin(), parties_.end(),
                     [](const PartyState& p) { return !p.active || p.replied; });
}

void Mediator::on_reply(const Reply& r, double now, Output& out) {
  const std::optional<AgentIndex> who =
      r.party < context_.size() ? std::optional(r.party) : std::nullopt;
  PartyState* p = party(r.party);
  if (r.task_id != task_id_)
    return record(now, who, Event::Malformed, std::nullopt, "for another task");
  if (!p)
    return record(now, who, Event::Malformed, std::nullopt, "not a party to this negotiation");
  // A second reply to a round is a duplicate whenever it arrives: before or after the round
  // closed (over DDS the other parties' replies may close it between the two copies).
  if (r.round == p->replied_round) {
    return record(now, who, Event::Duplicate, std::nullopt,
                  "second reply to round " + std::to_string(r.round));
  }
  if (finished()) return record(now, who, Event::Late, std::nullopt, "after the decision");
  if (!p->active) return record(now, who, Event::Late, std::nullopt, "after being dropped");
  if (r.round < round_) {
    return record(now, who, Event::Late, std::nullopt, "answers round " + std::to_string(r.round));
  }
  if (r.round > round_) {
    return record(now, who, Event::Malformed, std::nullopt,
                  "answers round " + std::to_string(r.round) + ", not yet called");
  }
  if (auto why = malformed(r, context_.size()))
    return record(now, who, Event::Malformed, std::nullopt, *why);

  if (r.kind == ReplyKind::Refuse) {
    if (context_.kinds[r.party] != AgentKind::Human) {
      return record(now, who, Event::Malformed, std::nullopt, "only a human can refuse a task");
    }
    p->replied = true;
    p->replied_round = r.round;
    p->missed = 0;
    if (!available_[r.party]) {
      record(now, who, Event::Refusal, r.party, "refused already");
    } else if (std::count(available_.begin(), available_.end(), true) == 1) {
      record(now, who, Event::Refusal, r.party, "overruled: no other candidate is left");
    } else {
      available_[r.party] = false;
      record(now, who, Event::Refusal, r.party, "no longer a candidate");
    }
    return maybe_close(now, out);
  }

  if (!available_[r.proposal]) {
    return record(now, who, Event::Malformed, r.proposal, "proposes a candidate who refused");
  }
  Position next{r.party, r.proposal, r.utilities, {}};
  Event event = Event::Proposal;
  std::string detail = "opening";
  if (p->position) {
    const Position& held = *p->position;
    next.conceded = held.conceded;
    if (std::find(held.conceded.begin(), held.conceded.end(), r.proposal) != held.conceded.end()) {
      return record(now, who, Event::Retraction, r.proposal,
                    "proposes a candidate it conceded; ignored");
    }
    if (r.proposal == held.proposal) {
      detail = "holds";
    } else if (evidence_round_) {
      event = Event::Reevaluation;
      detail = "after the shared evidence";
    } else if (available_[held.proposal]) {
      event = Event::Concession;
      detail = "gives up candidate " + std::to_string(held.proposal);
      next.conceded.push_back(held.proposal);
    } else {
      detail = "its candidate refused";
    }
  }
  if (r.evidence && round_ == 1) p->evidence = r.evidence;
  p->position = std::move(next);
  p->replied = true;
  p->replied_round = r.round;
  p->missed = 0;
  record(now, who, event, r.proposal, detail);
  maybe_close(now, out);
}

void Mediator::on_malformed(std::optional<AgentIndex> who, const std::string& what, double now) {
  record(now, who, Event::Malformed, std::nullopt, what);
}

void Mediator::on_party_lost(AgentIndex a, double now, Output& out) {
  if (a >= available_.size() || finished()) return;
  // A lost agent is no candidate any more, whether it is a party or not (one candidate always
  // stays). Were it one, the others could agree on it, and an agent cut off but alive would
  // execute a task that the coordinator at once reallocates. (Agents lost before the negotiation
  // began are left out by the constructor's `available`.)
  if (available_[a] && std::count(available_.begin(), available_.end(), true) > 1)
    available_[a] = false;
  // This round's call may not have left yet (lost in the same burst of inputs as start()):
  // correct it, or the parties would answer with proposals of a candidate gone since, malformed
  // now, and the round would wait out its timeout.
  for (auto& c : out.calls) {
    if (c.task_id == task_id_ && c.round == round_) c.available = available_;
  }
  PartyState* p = party(a);
  if (!p || !p->active) return;
  p->active = false;
  record(now, a, Event::Dropped, std::nullopt, "liveliness lost");
  maybe_close(now, out);
}

void Mediator::on_tick(double now, Output& out) {
  if (finished() || round_ == 0) return;
  if (now >= round_started_ + settings_.round_timeout || now >= started_ + settings_.deadline) {
    close_round(now, out);
  }
}

void Mediator::maybe_close(double now, Output& out) {
  if (!finished() && all_replied()) close_round(now, out);
}

void Mediator::close_round(double now, Output& out) {
  for (auto& p : parties_) {
    if (!p.active || p.replied) continue;
    ++p.missed;
    record(now, p.index, Event::Missing, std::nullopt, "no reply in time");
    if (p.missed >= settings_.drop_after) {
      p.active = false;
      record(now, p.index, Event::Dropped, std::nullopt,
             "silent for " + std::to_string(p.missed) + " rounds");
    }
  }
  std::optional<AgentIndex> common;
  bool agreed = true, any = false;
  for (const auto& p : parties_) {
    if (!p.active) continue;
    any = true;
    if (!p.position || !available_[p.position->proposal]) {
      agreed = false;
      break;
    }
    if (!common) common = p.position->proposal;
    agreed = agreed && *common == p.position->proposal;
  }
  if (!any) return fallback(now, "no_parties", out);
  if (agreed && common) return finish(now, *common, true, "agreement", out);
  if (round_ >= settings_.max_rounds) return fallback(now, "max_rounds", out);
  if (now >= started_ + settings_.deadline) return fallback(now, "deadline", out);
  open_round(now, out);
}

void Mediator::fallback(double now, const std::string& reason, Output& out) {
  // The rule the coordinator applies alone: the largest mean expected total reward over every
  // party's latest utilities (the coordinator's estimate for a party that never spoke).
  const std::size_t n = context_.size();
  std::vector<const std::vector<double>*> views;
  for (const auto& p : parties_) {
    const std::vector<double>* u =
        p.position ? &p.position->utilities
                   : (predicted_[p.index].size() == n ? &predicted_[p.index] : nullptr);
    if (u) views.push_back(u);
  }
  for (AgentIndex a : silent_)
    views.push_back(&predicted_[a]);  // counted as agreeing with their own views
  finish(now, fallback_choice(views, available_, context_), false, reason, out);
}

AgentIndex fallback_choice(const std::vector<const std::vector<double>*>& views,
                           const std::vector<bool>& available, const Context& context) {
  const std::size_t n = context.size();
  std::vector<double> mean(n, 0.0);
  for (const auto* v : views) {
    for (std::size_t c = 0; c < n; ++c) mean[c] += (*v)[c];
  }
  if (!views.empty()) {
    for (double& m : mean) m /= static_cast<double>(views.size());
  }
  return best_candidate(mean, available, context);
}

void Mediator::finish(double now, AgentIndex assignee, bool agreed, const std::string& reason,
                      Output& out) {
  Result r{task_id_, assignee, agreed, round_, reason};
  record(now, std::nullopt, agreed ? Event::Agreement : Event::Fallback, assignee,
         agreed ? "after " + std::to_string(round_) + " rounds" : reason);
  transcript_.result = r;
  out.result = r;
}

// ---------------------------------------------------------------------------------------------
// Strategies

namespace {

const Position* position_of(const Call& call, AgentIndex party) {
  for (const auto& p : call.positions) {
    if (p.party == party) return &p;
  }
  return nullptr;
}

bool contains(const std::vector<AgentIndex>& v, AgentIndex a) {
  return std::find(v.begin(), v.end(), a) != v.end();
}

}  // namespace

std::optional<AgentIndex> designated_camp(const Call& call, const Context& context,
                                          const std::set<AgentIndex>& holdouts) {
  // Camps: the available proposals and who makes them.
  std::map<AgentIndex, std::vector<const Position*>> camps;
  for (const auto& p : call.positions) {
    if (p.proposal < call.available.size() && call.available[p.proposal] && call.slot(p.proposal)) {
      camps[p.proposal].push_back(&p);
    }
  }
  if (camps.size() < 2) return std::nullopt;
  struct Standing {
    AgentIndex proposal;
    double score;
    std::size_t members;
  };
  std::vector<Standing> eligible;
  for (const auto& [proposal, members] : camps) {
    // A camp can concede when one of its members still can: it holds out on no one's word and
    // has another camp's proposal it has not given up already.
    bool can_move = false;
    for (const Position* m : members) {
      if (holdouts.count(m->party)) continue;
      for (const auto& [other, ignored] : camps) {
        can_move = can_move || (other != proposal && !contains(m->conceded, other));
      }
    }
    if (!can_move) continue;
    // Zeuthen's rule in Harsanyi's form: the proposal with the smallest product of every party's
    // utility (conflict being worth 0) concedes. In logs; a utility ≤ 0 counts as 1e-12. The
    // silent members count as parties that hold their own preference.
    const std::size_t k = *call.slot(proposal);
    double score = 0;
    for (const auto& p : call.positions)
      score += log_utility(k < p.utilities.size() ? p.utilities[k] : 0.0);
    std::size_t size = members.size();
    if (k < call.silent_log_utility.size()) score += call.silent_log_utility[k];
    if (k < call.silent_members.size()) size += call.silent_members[k];
    eligible.push_back({proposal, score, size});
  }
  if (eligible.empty()) return std::nullopt;
  // On a tie the smaller camp concedes, then the camp whose candidate loses the allocation rule's
  // tie-break (fewest tasks, human first, lowest index).
  const auto concedes_first = [&](const Standing& a, const Standing& b) {
    if (std::abs(a.score - b.score) > 1e-9) return a.score < b.score;
    if (a.members != b.members) return a.members < b.members;
    const Candidate ca{0.0, context.assigned[a.proposal], context.kinds[a.proposal]};
    const Candidate cb{0.0, context.assigned[b.proposal], context.kinds[b.proposal]};
    return wins_tie(cb, b.proposal, ca, a.proposal);
  };
  return std::min_element(eligible.begin(), eligible.end(), concedes_first)->proposal;
}

std::vector<Bounds> merge_evidence(const std::vector<std::pair<AgentIndex, Evidence>>& evidence,
                                   std::size_t team_size, std::optional<AgentIndex> prefer) {
  std::vector<Bounds> merged(team_size);
  std::vector<std::int64_t> best(team_size, -1);
  std::vector<AgentIndex> from(team_size, 0);
  const auto before = [&](AgentIndex a, AgentIndex b) {  // a wins a tie against b
    if (prefer && (a == *prefer || b == *prefer)) return a == *prefer;
    return a < b;
  };
  for (const auto& [party, e] : evidence) {
    for (std::size_t c = 0; c < team_size && c < e.beliefs.size(); ++c) {
      const auto obs = static_cast<std::int64_t>(e.observations[c]);
      if (obs > best[c] || (obs == best[c] && before(party, from[c]))) {
        best[c] = obs;
        from[c] = party;
        merged[c] = e.beliefs[c];
      }
    }
  }
  return merged;
}

namespace {

// Monotonic concession by the Zeuthen rule, camp by camp.
class ZeuthenStrategy : public Strategy {
 public:
  explicit ZeuthenStrategy(StrategyKind kind) : kind_(kind) {}
  StrategyKind kind() const override { return kind_; }
  bool shares_evidence() const override { return kind_ == StrategyKind::Evidence; }

  AgentIndex next(const PartyView& view, const Call& call, PartyMemory& memory) const override {
    std::vector<bool> open = call.available;
    for (AgentIndex c : memory.conceded) open[c] = false;
    const bool any_open = std::find(open.begin(), open.end(), true) != open.end();
    const auto best_open = [&] {
      return best_candidate(view.utilities, any_open ? open : call.available, *view.context);
    };
    if (!view.proposal || !call.available[*view.proposal]) return best_open();

    // A camp designated last round whose members did not move: they hold out; skip them now.
    if (memory.designated) {
      for (AgentIndex m : memory.designated_members) {
        const Position* p = position_of(call, m);
        if (p && p->proposal == *memory.designated) memory.holdouts.insert(m);
      }
    }
    const auto camp = designated_camp(call, *view.context, memory.holdouts);
    memory.designated = camp;
    memory.designated_members.clear();
    if (camp) {
      for (const auto& p : call.positions) {
        if (p.proposal == *camp) memory.designated_members.push_back(p.party);
      }
    }
    const AgentIndex mine = *view.proposal;
    if (!camp || *camp != mine || memory.holdouts.count(view.self)) return mine;
    // Concede: to the other camp's proposal this party values most, never to one it gave up.
    std::vector<bool> options(call.available.size(), false);
    bool any = false;
    for (const auto& p : call.positions) {
      const AgentIndex c = p.proposal;
      if (c != mine && call.available[c] && !memory.conceded.count(c)) options[c] = any = true;
    }
    if (!any) return mine;
    memory.conceded.insert(mine);
    return best_candidate(view.utilities, options, *view.context);
  }

 private:
  StrategyKind kind_;
};

}  // namespace

std::unique_ptr<Strategy> make_strategy(StrategyKind kind) {
  return std::make_unique<ZeuthenStrategy>(kind);
}

// ---------------------------------------------------------------------------------------------
// Party

Party::Party(AgentIndex self, Context context, const Strategy& strategy, Evaluate evaluate,
             std::optional<Evidence> evidence)
    : self_(self),
      context_(std::move(context)),
      strategy_(strategy),
      evaluate_(std::move(evaluate)),
      evidence_(std::move(evidence)) {
  utilities_ = evaluate_(evidence_ ? evidence_->beliefs : std::vector<Bounds>{});
}

Reply Party::on_call(const Call& call) {
  Reply r;
  r.task_id = call.task_id;
  r.round = call.round;
  r.party = self_;
  // What the mediator holds for this party is authoritative (a reply of ours may have been lost),
  // and so are its counts of who was given what.
  if (call.assigned.size() == context_.size()) context_.assigned = call.assigned;
  if (const Position* mine = position_of(call, self_)) {
    proposal_ = mine->proposal;
    memory_.conceded.insert(mine->conceded.begin(), mine->conceded.end());
  }
  if (std::find(call.available.begin(), call.available.end(), true) == call.available.end() ||
      call.available.size() != context_.size()) {
    // Not a call a mediator sends (it always keeps one candidate): hold, or name the best.
    r.proposal = proposal_.value_or(
        best_candidate(utilities_, std::vector<bool>(context_.size(), true), context_));
    r.utilities = utilities_;
    return r;
  }
  PartyView view{self_, &context_, utilities_, proposal_};
  if (strategy_.shares_evidence() && !memory_.reevaluated && call.evidence_round) {
    // Re-evaluate every candidate on the best-founded beliefs the team holds (its own unless a
    // party has seen strictly more of that candidate), read with this party's own trust model;
    // then propose afresh (not a concession).
    memory_.reevaluated = true;
    auto shared = call.evidence;
    if (evidence_) shared.emplace_back(self_, *evidence_);  // the call holds only the winners
    auto merged = merge_evidence(shared, context_.size(), self_);
    if (evidence_) {
      for (std::size_t c = 0; c < merged.size(); ++c) {
        if (merged[c].lower.size() == 0) merged[c] = evidence_->beliefs[c];
      }
      utilities_ = evaluate_(merged);
    }
    view.utilities = utilities_;
    view.proposal.reset();
  }
  proposal_ = strategy_.next(view, call, memory_);
  r.proposal = *proposal_;
  r.utilities = utilities_;
  if (call.round == 1 && strategy_.shares_evidence() && evidence_) r.evidence = evidence_;
  return r;
}

Reply Party::refuse(const Call& call) const {
  Reply r;
  r.task_id = call.task_id;
  r.round = call.round;
  r.party = self_;
  r.kind = ReplyKind::Refuse;
  return r;
}

}  // namespace trustalloc::negotiation
