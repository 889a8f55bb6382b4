// The mediator's side of a negotiation (docs/negotiation.md, "The protocol"). A round is
// evaluated when it closes, on the set of replies it received, party by party in team order:
// never in the order they arrived, so the same inputs give the same transcript over any
// transport.
#include "trustalloc/core/negotiation.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace trustalloc::negotiation {
namespace {

std::string three_digits(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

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
  std::sort(parties.begin(), parties.end());
  parties.erase(std::unique(parties.begin(), parties.end()), parties.end());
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

const Mediator::PartyState* Mediator::party(AgentIndex a) const {
  const auto it = std::lower_bound(parties_.begin(), parties_.end(), a,
                                   [](const PartyState& p, AgentIndex i) { return p.index < i; });
  return it != parties_.end() && it->index == a ? &*it : nullptr;
}

Mediator::PartyState* Mediator::party(AgentIndex a) {
  return const_cast<PartyState*>(std::as_const(*this).party(a));
}

void Mediator::record(double now, std::optional<AgentIndex> who, Event e,
                      std::optional<AgentIndex> c, std::string detail) {
  TranscriptEntry entry{now, round_, who, e, c, std::move(detail)};
  if (round_ > 0 && !finished()) {
    noted_.push_back({who.value_or(context_.size()), sequence_++, std::move(entry)});
  } else {
    transcript_.entries.push_back(std::move(entry));
  }
}

void Mediator::flush_round() {
  std::stable_sort(noted_.begin(), noted_.end(), [](const Noted& a, const Noted& b) {
    return a.party != b.party ? a.party < b.party : a.sequence < b.sequence;
  });
  for (auto& n : noted_) transcript_.entries.push_back(std::move(n.entry));
  noted_.clear();
}

void Mediator::follow(const std::vector<std::pair<AgentIndex, AgentIndex>>& followers) {
  for (const auto& [follower, delegate] : followers) {
    if (follower < context_.size() && !party(follower) && party(delegate) &&
        std::find(silent_.begin(), silent_.end(), follower) == silent_.end())
      followers_.emplace_back(follower, delegate);
  }
}

const std::vector<double>* Mediator::latest(const PartyState& p) const {
  if (p.position) return &p.position->utilities;
  return predicted_[p.index].size() == context_.size() ? &predicted_[p.index] : nullptr;
}

std::vector<const std::vector<double>*> Mediator::views() const {
  // Every party's latest utilities (the coordinator's estimate for one that never spoke), its
  // followers' (the same), and the silent members' own views.
  std::vector<const std::vector<double>*> v;
  for (const auto& p : parties_) {
    if (const auto* u = latest(p)) v.push_back(u);
  }
  for (const auto& f : followers_) {
    if (const auto* u = latest(*party(f.second))) v.push_back(u);
  }
  for (AgentIndex a : silent_) v.push_back(&predicted_[a]);
  return v;
}

void Mediator::start(double now, Output& out) {
  started_ = now;
  record(now, std::nullopt, Event::Started, std::nullopt,
         std::to_string(parties_.size()) + " parties" +
             (followers_.empty() ? ""
                                 : " (and " + std::to_string(followers_.size()) +
                                       " members that follow a party alike)") +
             ", strategy " + to_string(settings_.strategy) + ", at most " +
             std::to_string(settings_.max_rounds) + " rounds");
  if (parties_.empty()) return fallback(now, "no_parties", out);
  open_round(now, out);
}

void Mediator::open_round(double now, Output& out) {
  ++round_;
  round_started_ = now;
  round_available_ = available_;
  conflict_ = fallback_choice(views(), available_, context_);
  Call call;
  call.task_id = task_id_;
  call.round = round_;
  call.requirements = requirements_;
  call.available = available_;
  call.assigned = context_.assigned;
  call.conflict = conflict_;
  for (auto& p : parties_) {
    p.replied = false;
    if (!p.active) continue;
    call.parties.push_back(p.index);
    // A party that missed the last round anchors no camp: nobody concedes to a silent party.
    if (p.position && p.missed == 0) call.positions.push_back(*p.position);
  }
  // Utilities only for the candidates proposed and the conflict candidate: all that the parties
  // read of each other's.
  for (const auto& p : call.positions) call.in_play.push_back(p.proposal);
  call.in_play.push_back(*conflict_);
  std::sort(call.in_play.begin(), call.in_play.end());
  call.in_play.erase(std::unique(call.in_play.begin(), call.in_play.end()), call.in_play.end());
  for (auto& p : call.positions) {
    std::vector<double> in_play;
    for (AgentIndex c : call.in_play) in_play.push_back(p.utilities[c]);
    p.utilities = std::move(in_play);
  }
  if (!silent_.empty() || !followers_.empty()) {
    call.silent_gain.assign(call.in_play.size(), NashProduct{});
    call.silent_members.assign(call.in_play.size(), 0);
    for (AgentIndex s : silent_) {
      const auto& u = predicted_[s];
      for (std::size_t k = 0; k < call.in_play.size(); ++k)
        call.silent_gain[k].add(u[call.in_play[k]] - u[*conflict_]);
      if (auto k = call.slot(best_candidate(u, available_, context_))) ++call.silent_members[*k];
    }
    // A follower stands where its delegate stands: its gains, in its camp (a delegate whose
    // position anchors no camp this round — none yet, or it missed the last — counts with its
    // estimate, as a silent member).
    for (const auto& [follower, delegate] : followers_) {
      const PartyState& d = *party(delegate);
      const std::vector<double>* u = latest(d);
      if (!u) continue;
      for (std::size_t k = 0; k < call.in_play.size(); ++k)
        call.silent_gain[k].add((*u)[call.in_play[k]] - (*u)[*conflict_]);
      const bool anchors = d.active && d.position && d.missed == 0;
      const AgentIndex camp =
          anchors ? d.position->proposal : best_candidate(*u, available_, context_);
      if (auto k = call.slot(camp)) ++call.silent_members[*k];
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
  // Nobody has seen any candidate more often than another sharer: every party would re-read its
  // own beliefs and change nothing, so round 2 is a Zeuthen round instead of one that cannot move
  // anyone (a team whose agents all observe every outcome is in this case).
  call.evidence_round = !call.evidence.empty();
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
  // (A dropped party's reply is named so whether the decision came before it or not.)
  if (!p->active) return record(now, who, Event::Late, std::nullopt, "after being dropped");
  if (finished()) return record(now, who, Event::Late, std::nullopt, "after the decision");
  if (r.round < round_) {
    return record(now, who, Event::Late, std::nullopt, "answers round " + std::to_string(r.round));
  }
  if (r.round > round_) {
    return record(now, who, Event::Malformed, std::nullopt,
                  "answers round " + std::to_string(r.round) + ", not yet called");
  }
  if (auto why = malformed(r, context_.size()))
    return record(now, who, Event::Malformed, std::nullopt, *why);
  if (r.kind == ReplyKind::Refuse && context_.kinds[r.party] != AgentKind::Human)
    return record(now, who, Event::Malformed, std::nullopt, "only a human can refuse a task");
  if (r.kind == ReplyKind::Propose) {
    // Checked against the call it answers: a candidate who leaves in this same round (refuses,
    // is dropped or lost) is settled when the round closes, whatever arrived first.
    if (!round_available_[r.proposal])
      return record(now, who, Event::Malformed, r.proposal, "proposes a candidate who left");
    if (p->position) {
      const auto& conceded = p->position->conceded;
      if (std::find(conceded.begin(), conceded.end(), r.proposal) != conceded.end()) {
        return record(now, who, Event::Retraction, r.proposal,
                      "proposes a candidate it conceded; ignored");
      }
    }
  }
  p->pending = r;
  p->pending_at = now;
  p->replied = true;
  p->replied_round = r.round;
  p->missed = 0;
  maybe_close(now, out);
}

void Mediator::on_malformed(std::optional<AgentIndex> who, const std::string& what, double now) {
  record(now, who, Event::Malformed, std::nullopt, what);
}

bool Mediator::leave(AgentIndex a) {
  // One candidate always stays: were none left, nobody could be given the task.
  if (!available_[a] || std::count(available_.begin(), available_.end(), true) <= 1) return false;
  available_[a] = false;
  return true;
}

void Mediator::on_party_lost(AgentIndex a, double now, Output& out) {
  if (a >= available_.size() || finished()) return;
  // A lost agent is no candidate any more, whether it is a party or not. Were it one, the others
  // could agree on it, and an agent cut off but alive would execute a task that the coordinator
  // at once reallocates. (Agents lost before the negotiation began are left out by the
  // constructor's `available`.)
  leave(a);
  // This round's call may not have left yet (lost in the same burst of inputs as start()):
  // correct it, or the parties would answer with proposals of a candidate gone since.
  for (auto& c : out.calls) {
    if (c.task_id == task_id_ && c.round == round_) c.available = round_available_ = available_;
  }
  PartyState* p = party(a);
  if (!p || !p->active) return;
  p->active = false;
  p->pending.reset();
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

void Mediator::drop_missing(double now, bool last) {
  // A party that did not answer is dropped after drop_after rounds in a row, and in the last
  // round at once: a mute party blocks no agreement of those who answered. A dropped party is
  // no candidate any more (unless it is the last one).
  for (auto& p : parties_) {
    if (!p.active || p.replied) continue;
    ++p.missed;
    record(now, p.index, Event::Missing, std::nullopt, "no reply in time");
    if (p.missed < settings_.drop_after && !last) continue;
    p.active = false;
    std::string why = p.missed >= settings_.drop_after
                          ? "silent for " + std::to_string(p.missed) + " rounds"
                          : "silent in the last round";
    if (leave(p.index)) why += "; no longer a candidate";
    record(now, p.index, Event::Dropped, std::nullopt, why);
  }
}

void Mediator::settle_refusals() {
  // Every refusal of the round at once. When they would leave no candidate, the one the fallback
  // rule picks among the refusers is overruled (the same one whatever order they came in).
  std::vector<bool> refusing(context_.size(), false);
  bool any = false;
  for (const auto& p : parties_) {
    if (p.active && p.pending && p.pending->kind == ReplyKind::Refuse && available_[p.index])
      refusing[p.index] = any = true;
  }
  std::optional<AgentIndex> overruled;
  if (any) {
    bool others = false;
    for (AgentIndex c = 0; c < available_.size(); ++c)
      others = others || (available_[c] && !refusing[c]);
    if (!others) overruled = fallback_choice(views(), refusing, context_);
  }
  for (auto& p : parties_) {
    if (!p.active || !p.pending || p.pending->kind != ReplyKind::Refuse) continue;
    const double at = p.pending_at;
    p.pending.reset();
    if (!available_[p.index]) {
      record(at, p.index, Event::Refusal, p.index, "refused already");
    } else if (overruled == p.index) {
      record(at, p.index, Event::Refusal, p.index, "overruled: no other candidate is left");
    } else {
      available_[p.index] = false;
      record(at, p.index, Event::Refusal, p.index, "no longer a candidate");
    }
  }
}

void Mediator::settle_proposals() {
  for (auto& p : parties_) {
    if (!p.active || !p.pending) continue;
    const Reply r = std::move(*p.pending);
    p.pending.reset();
    Position next{r.party, r.proposal, r.utilities, {}};
    Event event = Event::Proposal;
    std::string detail = "opening";
    if (p.position) {
      const Position& held = p.position.value();
      next.conceded = held.conceded;
      if (r.proposal == held.proposal) {
        detail = "holds";
      } else if (evidence_round_) {
        event = Event::Reevaluation;
        detail = "after the shared evidence";
      } else if (round_available_[held.proposal]) {
        event = Event::Concession;
        detail = "gives up candidate " + std::to_string(held.proposal);
        next.conceded.push_back(held.proposal);
      } else {
        detail = "its candidate left";
      }
    }
    // Named a candidate who left in this same round: present, and asked again next round.
    if (!available_[r.proposal]) detail += "; the candidate left this round";
    if (r.evidence && round_ == 1) p.evidence = r.evidence;
    p.position = std::move(next);
    record(p.pending_at, p.index, event, r.proposal, detail);
  }
}

void Mediator::close_round(double now, Output& out) {
  const bool last = round_ >= settings_.max_rounds || now >= started_ + settings_.deadline;
  drop_missing(now, last);
  settle_refusals();
  settle_proposals();
  flush_round();
  // An agreement: every party still taking part proposed the same candidate in this round (a
  // party that did not answer it, or only with a retraction, agrees to nothing).
  std::optional<AgentIndex> common;
  bool agreed = true, any = false;
  for (const auto& p : parties_) {
    if (!p.active) continue;
    any = true;
    if (!p.replied || !p.position || !available_[p.position->proposal]) {
      agreed = false;
      break;
    }
    if (!common) common = p.position->proposal;
    agreed = agreed && *common == p.position->proposal;
  }
  if (!any) return fallback(now, "no_parties", out);
  if (agreed && common) return finish(now, *common, true, "agreement", out);
  if (std::count(available_.begin(), available_.end(), true) == 1) {
    const auto only = std::find(available_.begin(), available_.end(), true) - available_.begin();
    return finish(now, static_cast<AgentIndex>(only), false, "only_candidate", out);
  }
  if (round_ >= settings_.max_rounds) return fallback(now, "max_rounds", out);
  if (now >= started_ + settings_.deadline) return fallback(now, "deadline", out);
  open_round(now, out);
}

void Mediator::fallback(double now, const std::string& reason, Output& out) {
  // The rule the coordinator applies alone: the largest mean expected total reward over every
  // party's latest utilities and the silent members' views.
  for (const auto& p : parties_) {
    if (!p.position && predicted_[p.index].size() == context_.size())
      record(now, p.index, Event::Predicted, std::nullopt,
             "never spoke: the coordinator's estimate counts for it");
  }
  finish(now, fallback_choice(views(), available_, context_), false, reason, out);
}

void Mediator::finish(double now, AgentIndex assignee, bool agreed, const std::string& reason,
                      Output& out) {
  flush_round();
  // Individual rationality: who ends below its conflict utility, the protocol overriding it. The
  // conflict candidate is the last call's, or, when that one has left since, the fallback's
  // choice now (a conflict outcome that can no longer happen protects nobody).
  std::optional<AgentIndex> conflict = conflict_;
  if (conflict && !available_[*conflict]) conflict = fallback_choice(views(), available_, context_);
  for (const auto& p : parties_) {
    const std::vector<double>* u = p.position ? &p.position->utilities : nullptr;
    if (!conflict || !u || (*u)[assignee] >= (*u)[*conflict]) continue;
    record(now, p.index, Event::Override, assignee,
           "E " + three_digits((*u)[assignee]) + ", below its conflict utility " +
               three_digits((*u)[*conflict]) + " (candidate " + std::to_string(*conflict) + ")");
  }
  Result r{task_id_, assignee, agreed, round_, reason, conflict};
  record(now, std::nullopt, agreed ? Event::Agreement : Event::Fallback, assignee,
         agreed ? "after " + std::to_string(round_) + " rounds" : reason);
  flush_round();  // the entries above, noted while the round was still open
  transcript_.result = r;
  out.result = r;
}

}  // namespace trustalloc::negotiation
