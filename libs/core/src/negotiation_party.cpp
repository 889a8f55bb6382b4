#include "trustalloc/core/negotiation.hpp"

#include "trustalloc/core/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace trustalloc::negotiation {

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
    NashProduct score;
    std::size_t members;
  };
  std::vector<Standing> eligible;
  // Each party's conflict utility: its E for the conflict candidate (0 in a call without one).
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  const std::size_t conflict = call.conflict ? call.slot(*call.conflict).value_or(none) : none;
  const auto at_conflict = [&](const Position& p) {
    return conflict < p.utilities.size() ? p.utilities[conflict] : 0.0;
  };
  const auto worth = [&](const Position& p, AgentIndex c) {
    const auto k = call.slot(c);
    return k && *k < p.utilities.size() ? p.utilities[*k] : 0.0;
  };
  for (const auto& [proposal, members] : camps) {
    // A camp can concede when one of its members still can: it holds out on no one's word and
    // has somewhere to go that it has not given up: another camp's proposal worth at least its
    // conflict utility to it (nobody concedes below that), or the conflict candidate itself.
    bool can_move = false;
    for (const Position* m : members) {
      if (holdouts.count(m->party)) continue;
      for (const auto& [other, ignored] : camps) {
        can_move = can_move || (other != proposal && !contains(m->conceded, other) &&
                                worth(*m, other) >= at_conflict(*m));
      }
      can_move =
          can_move || (call.conflict && *call.conflict != proposal &&
                       call.available[*call.conflict] && !contains(m->conceded, *call.conflict));
    }
    if (!can_move) continue;
    // Zeuthen's rule with the fallback as the conflict point, in Harsanyi's product form: the
    // proposal whose product of every party's gain over its conflict utility is smallest
    // concedes (compare). The silent members count as parties that hold their own preference.
    const std::size_t k = *call.slot(proposal);
    NashProduct score;
    for (const auto& p : call.positions) score.add(worth(p, proposal) - at_conflict(p));
    std::size_t size = members.size();
    if (k < call.silent_gain.size()) score.add(call.silent_gain[k]);
    if (k < call.silent_members.size()) size += call.silent_members[k];
    eligible.push_back({proposal, score, size});
  }
  if (eligible.empty()) return std::nullopt;
  // On a tie the smaller camp concedes, then the camp whose candidate loses the allocation rule's
  // tie-break (fewest tasks, human first, lowest index).
  const auto concedes_first = [&](const Standing& a, const Standing& b) {
    if (const int c = compare(a.score, b.score); c != 0) return c < 0;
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
    // Concede: to the other camp's proposal this party values most, never to one it gave up
    // nor to one worth less to it than the conflict candidate; or to the conflict candidate.
    std::vector<bool> options(call.available.size(), false);
    bool any = false;
    const auto open_to = [&](AgentIndex c) {
      return c != mine && c < options.size() && call.available[c] && !memory.conceded.count(c);
    };
    const double floor = call.conflict && *call.conflict < view.utilities.size()
                             ? view.utilities[*call.conflict]
                             : -std::numeric_limits<double>::infinity();
    for (const auto& p : call.positions) {
      if (open_to(p.proposal) && view.utilities[p.proposal] >= floor)
        options[p.proposal] = any = true;
    }
    if (call.conflict && open_to(*call.conflict)) options[*call.conflict] = any = true;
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
