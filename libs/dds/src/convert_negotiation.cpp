// Negotiation messages between core and IDL, with the validation of every received sample.
#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trustalloc::dds {
namespace {

std::vector<double> to_std(const Vector& v) {
  return {v.data(), v.data() + v.size()};
}

}  // namespace

std::string Converter::id_of(AgentIndex a) const {
  return a < team_.agents.size() ? team_.agents[a].id : "";
}

std::optional<Rejection> Converter::check_utilities(const std::vector<double>& u,
                                                    std::size_t size) const {
  if (u.size() != size) return Rejection::WrongDimension;
  for (double x : u) {
    if (!std::isfinite(x)) return Rejection::NotFinite;
  }
  return std::nullopt;
}

void Converter::to_idl(const std::vector<Bounds>& beliefs,
                       const std::vector<std::uint64_t>& observations,
                       std::vector<msg::PeerBelief>& out) const {
  out.resize(beliefs.size());
  for (std::size_t p = 0; p < beliefs.size(); ++p) {
    out[p].peer_id(id_of(p));
    out[p].lower(to_std(beliefs[p].lower));
    out[p].upper(to_std(beliefs[p].upper));
    out[p].observations(p < observations.size() ? observations[p] : 0);
  }
}

std::optional<Rejection> Converter::from_idl(const std::vector<msg::PeerBelief>& in,
                                             negotiation::Evidence& out, bool partial) const {
  const std::size_t n = team_.agents.size();
  if (partial ? in.size() > n : in.size() != n) return Rejection::WrongDimension;
  out.beliefs.assign(n, Bounds{});
  out.observations.assign(n, 0);
  for (const auto& peer : in) {
    const auto p = index(peer.peer_id().to_string());
    if (!p) return Rejection::UnknownAgent;
    if (out.beliefs[*p].lower.size() != 0) return Rejection::Duplicate;
    Bounds b;
    if (auto r = check_point(peer.lower(), b.lower)) return *r;
    if (auto r = check_point(peer.upper(), b.upper)) return *r;
    if ((b.lower.array() > b.upper.array()).any()) return Rejection::OutOfRange;
    out.beliefs[*p] = std::move(b);
    out.observations[*p] = peer.observations();
  }
  return std::nullopt;
}

void Converter::to_idl(const negotiation::Call& in, msg::NegotiationCall& out) const {
  out.task_id(in.task_id);
  out.coordinator_incarnation(incarnation_);
  out.round(static_cast<std::uint32_t>(in.round));
  out.requirements(to_std(in.requirements));
  std::vector<std::string> parties, refused;
  for (AgentIndex a : in.parties) parties.emplace_back(id_of(a));
  for (AgentIndex c = 0; c < in.available.size(); ++c) {
    if (!in.available[c]) refused.emplace_back(id_of(c));
  }
  out.parties(parties);
  out.refused(refused);
  std::vector<msg::NegotiationPosition> positions(in.positions.size());
  for (std::size_t k = 0; k < in.positions.size(); ++k) {
    const auto& p = in.positions[k];
    positions[k].party_id(id_of(p.party));
    positions[k].proposal(id_of(p.proposal));
    positions[k].utilities(p.utilities);
    std::vector<std::string> conceded;
    for (AgentIndex c : p.conceded) conceded.emplace_back(id_of(c));
    positions[k].conceded(conceded);
  }
  out.positions(std::move(positions));
  std::vector<std::string> in_play;
  for (AgentIndex c : in.in_play) in_play.emplace_back(id_of(c));
  out.in_play(in_play);
  if (in.conflict) out.conflict(id_of(*in.conflict));
  std::vector<double> log_gain;
  std::vector<std::uint32_t> below, level;
  for (const auto& g : in.silent_gain) {
    log_gain.push_back(g.log_abs);
    below.push_back(g.below);
    level.push_back(g.level);
  }
  out.silent_log_gain(log_gain);
  out.silent_below(below);
  out.silent_level(level);
  out.silent_members(in.silent_members);
  out.evidence_round(in.evidence_round);
  out.outcomes_before(in.outcomes_before);
  std::vector<msg::NegotiationEvidence> evidence(in.evidence.size());
  for (std::size_t k = 0; k < in.evidence.size(); ++k) {
    evidence[k].party_id(id_of(in.evidence[k].first));
    const negotiation::Evidence& e = in.evidence[k].second;
    for (AgentIndex c = 0; c < e.beliefs.size(); ++c) {  // only the candidates it holds
      if (e.beliefs[c].lower.size() == 0) continue;
      msg::PeerBelief b;
      b.peer_id(id_of(c));
      b.lower(to_std(e.beliefs[c].lower));
      b.upper(to_std(e.beliefs[c].upper));
      b.observations(c < e.observations.size() ? e.observations[c] : 0);
      evidence[k].beliefs().push_back(std::move(b));
    }
  }
  out.evidence(std::move(evidence));
  out.assigned(std::vector<std::uint32_t>(in.assigned.begin(), in.assigned.end()));
}

Checked<negotiation::Call> Converter::from_idl(const msg::NegotiationCall& in) const {
  const std::size_t n = team_.agents.size();
  negotiation::Call out;
  out.task_id = in.task_id();
  out.round = static_cast<int>(in.round());
  if (out.round < 1) return Rejection::OutOfRange;
  if (auto r = check_point(in.requirements(), out.requirements)) return *r;
  if (in.parties().size() > n || in.refused().size() > n) return Rejection::WrongDimension;
  for (const auto& id : in.parties()) {
    const auto a = index(id);
    if (!a) return Rejection::UnknownAgent;
    out.parties.push_back(*a);
  }
  out.available.assign(n, true);
  for (const auto& id : in.refused()) {
    const auto a = index(id);
    if (!a) return Rejection::UnknownAgent;
    out.available[*a] = false;
  }
  // A mediator always keeps one candidate (the last refusal is overruled); a call without any is
  // not one a mediator sent (found by fuzzing: a party could not answer it).
  if (std::find(out.available.begin(), out.available.end(), true) == out.available.end())
    return Rejection::OutOfRange;
  if (in.positions().size() > n || in.evidence().size() > n || in.in_play().size() > n) {
    return Rejection::WrongDimension;
  }
  for (const auto& id : in.in_play()) {
    const auto c = index(id);
    if (!c) return Rejection::UnknownAgent;
    if (!out.in_play.empty() && *c <= out.in_play.back())
      return Rejection::OutOfRange;  // ascending, once
    out.in_play.push_back(*c);
  }
  const std::size_t playing = out.in_play.size();
  if (in.conflict().size() > 0) {  // the conflict candidate is in play
    const auto c = index(in.conflict().to_string());
    if (!c) return Rejection::UnknownAgent;
    if (!out.slot(*c)) return Rejection::OutOfRange;
    out.conflict = *c;
  }
  if (!in.silent_log_gain().empty() || !in.silent_below().empty() || !in.silent_level().empty() ||
      !in.silent_members().empty()) {
    if (auto r = check_utilities(in.silent_log_gain(), playing)) return *r;
    if (in.silent_below().size() != playing || in.silent_level().size() != playing ||
        in.silent_members().size() != playing)
      return Rejection::WrongDimension;
    for (std::size_t k = 0; k < playing; ++k) {
      // No more non-parties than a team has members.
      if (in.silent_below()[k] > n || in.silent_level()[k] > n || in.silent_members()[k] > n)
        return Rejection::OutOfRange;
      out.silent_gain.push_back(
          {in.silent_below()[k], in.silent_level()[k], in.silent_log_gain()[k]});
    }
    out.silent_members = in.silent_members();
  }
  out.evidence_round = in.evidence_round();
  out.outcomes_before = in.outcomes_before();
  if (!in.assigned().empty()) {  // one count per member, each a task count a team can reach
    if (in.assigned().size() != n) return Rejection::WrongDimension;
    for (std::uint32_t a : in.assigned()) {
      if (a > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
        return Rejection::OutOfRange;
      out.assigned.push_back(static_cast<int>(a));
    }
  }
  for (const auto& p : in.positions()) {
    negotiation::Position pos;
    const auto party = index(p.party_id().to_string());
    const auto proposal = index(p.proposal().to_string());
    if (!party || !proposal) return Rejection::UnknownAgent;
    pos.party = *party;
    pos.proposal = *proposal;
    if (!out.slot(pos.proposal)) return Rejection::OutOfRange;  // every proposal is in play
    if (auto r = check_utilities(p.utilities(), playing)) return *r;
    pos.utilities = p.utilities();
    if (p.conceded().size() > n) return Rejection::WrongDimension;
    for (const auto& id : p.conceded()) {
      const auto c = index(id);
      if (!c) return Rejection::UnknownAgent;
      pos.conceded.push_back(*c);
    }
    out.positions.push_back(std::move(pos));
  }
  for (const auto& e : in.evidence()) {
    const auto party = index(e.party_id().to_string());
    if (!party) return Rejection::UnknownAgent;
    negotiation::Evidence ev;
    if (auto r = from_idl(e.beliefs(), ev, true)) return *r;
    out.evidence.emplace_back(*party, std::move(ev));
  }
  return out;
}

void Converter::to_idl(const negotiation::Reply& in, msg::NegotiationReply& out) const {
  out.task_id(in.task_id);
  out.round(static_cast<std::uint32_t>(std::max(in.round, 0)));
  out.party_id(id_of(in.party));
  out.agent_incarnation(incarnation_);
  out.refuse(in.kind == negotiation::ReplyKind::Refuse);
  if (in.kind == negotiation::ReplyKind::Propose) {
    out.proposal(id_of(in.proposal));
    out.utilities(in.utilities);
  }
  out.has_evidence(in.evidence.has_value());
  if (in.evidence) to_idl(in.evidence->beliefs, in.evidence->observations, out.evidence());
}

Checked<negotiation::Reply> Converter::from_idl(const msg::NegotiationReply& in) const {
  negotiation::Reply out;
  out.task_id = in.task_id();
  out.round = static_cast<int>(in.round());
  const auto party = index(in.party_id().to_string());
  if (!party) return Rejection::UnknownAgent;
  out.party = *party;
  if (in.refuse()) {
    out.kind = negotiation::ReplyKind::Refuse;
    return out;
  }
  if (auto r = check_utilities(in.utilities(), team_.agents.size())) return *r;
  const auto proposal = index(in.proposal().to_string());
  if (!proposal) return Rejection::UnknownAgent;
  out.proposal = *proposal;
  out.utilities = in.utilities();
  if (in.has_evidence()) {
    negotiation::Evidence ev;
    if (auto r = from_idl(in.evidence(), ev)) return *r;
    out.evidence = std::move(ev);
  }
  return out;
}

void Converter::to_idl(const negotiation::Transcript& in, msg::NegotiationTranscript& out) const {
  out.task_id(in.task_id);
  if (in.result) {
    out.assignee(id_of(in.result->assignee));
    out.agreed(in.result->agreed);
    out.rounds(static_cast<std::uint32_t>(in.result->rounds));
    out.reason(in.result->reason);
    if (in.result->conflict) out.conflict(id_of(*in.result->conflict));
  }
  const double start = in.entries.empty() ? 0.0 : in.entries.front().time;
  std::vector<msg::NegotiationEvent> events(in.entries.size());
  for (std::size_t k = 0; k < in.entries.size(); ++k) {
    const auto& e = in.entries[k];
    events[k].time(e.time - start);
    events[k].round(static_cast<std::uint32_t>(e.round));
    events[k].party_id(e.party ? id_of(*e.party) : "");
    events[k].event(negotiation::to_string(e.event));
    events[k].candidate(e.candidate ? id_of(*e.candidate) : "");
    events[k].detail(e.detail.substr(0, 255));
  }
  out.events(std::move(events));
}

Checked<negotiation::Transcript> Converter::from_idl(const msg::NegotiationTranscript& in) const {
  negotiation::Transcript out;
  out.task_id = in.task_id();
  const auto assignee = index(in.assignee().to_string());
  if (!assignee) return Rejection::UnknownAgent;
  out.result = negotiation::Result{
      in.task_id(), *assignee, in.agreed(), static_cast<int>(in.rounds()), in.reason().to_string(),
      std::nullopt};
  if (in.conflict().size() > 0) {
    const auto conflict = index(in.conflict().to_string());
    if (!conflict) return Rejection::UnknownAgent;
    out.result->conflict = *conflict;
  }
  for (const auto& e : in.events()) {
    negotiation::TranscriptEntry entry;
    if (!std::isfinite(e.time())) return Rejection::NotFinite;
    entry.time = e.time();
    entry.round = static_cast<int>(e.round());
    const auto event = negotiation::event_from(e.event().to_string());
    if (!event) return Rejection::OutOfRange;
    entry.event = *event;
    for (auto [text, slot] : {std::pair{e.party_id().to_string(), &entry.party},
                              std::pair{e.candidate().to_string(), &entry.candidate}}) {
      if (text.empty()) continue;
      const auto a = index(text);
      if (!a) return Rejection::UnknownAgent;
      *slot = *a;
    }
    entry.detail = e.detail().to_string();
    out.entries.push_back(std::move(entry));
  }
  return out;
}

}  // namespace trustalloc::dds
