#include "trustalloc/core/negotiation_script.hpp"

#include "trustalloc/core/trust.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

namespace trustalloc::negotiation {

const char* to_string(BehaviourKind kind) {
  switch (kind) {
    case BehaviourKind::Honest:
      return "honest";
    case BehaviourKind::Stubborn:
      return "stubborn";
    case BehaviourKind::ConcedeAfter:
      return "concede_after";
    case BehaviourKind::Silent:
      return "silent";
    case BehaviourKind::Late:
      return "late";
    case BehaviourKind::Duplicate:
      return "duplicate";
    case BehaviourKind::Garbage:
      return "garbage";
    case BehaviourKind::Crash:
      return "crash";
    case BehaviourKind::Refuse:
      return "refuse";
    case BehaviourKind::Retract:
      return "retract";
  }
  return "?";
}

std::size_t Script::index_of(const std::string& id) const {
  for (std::size_t a = 0; a < agents.size(); ++a) {
    if (agents[a].id == id) return a;
  }
  return agents.size();
}

Context context_of(const Script& script) {
  Context c;
  for (const auto& a : script.agents) c.kinds.push_back(a.kind);
  c.assigned.assign(script.agents.size(), 0);
  c.tolerance = script.tolerance;
  return c;
}

std::vector<double> utilities_of(const Script& script, AgentIndex a,
                                 const std::vector<Bounds>& beliefs) {
  const ScriptAgent& agent = script.agents[a];
  if (!agent.utilities.empty()) return agent.utilities;
  std::vector<double> u(script.agents.size());
  for (std::size_t c = 0; c < u.size(); ++c) {
    const double tau = trust_of(agent.judgement, beliefs[c], script.requirements);
    u[c] = expected_total_reward(tau, script.reward_success, script.reward_failure,
                                 script.agents[c].cost);
  }
  return u;
}

ScriptedParty::ScriptedParty(const Script& script, AgentIndex self, const Strategy& strategy)
    : script_(script),
      behaviour_(script.agents[self].behaviour),
      party_(
          self, context_of(script), strategy,
          [&script, self](const std::vector<Bounds>& b) { return utilities_of(script, self, b); },
          script.agents[self].evidence) {}

bool ScriptedParty::crashed_at(int round) const {
  return behaviour_.kind == BehaviourKind::Crash && round >= behaviour_.rounds;
}

std::vector<Sent> ScriptedParty::on_call(const Call& call) {
  using K = BehaviourKind;
  if (behaviour_.kind == K::Silent || crashed_at(call.round)) return {};
  Reply reply = party_.on_call(call);
  if (behaviour_.kind == K::Refuse && !refused_ && call.available[self()]) {
    // Offered the task: by its own proposal or by anyone else's.
    bool offered = reply.proposal == self();
    for (const auto& p : call.positions) offered = offered || p.proposal == self();
    if (offered) {
      refused_ = true;
      return {{0.0, party_.refuse(call)}};
    }
  }
  if (behaviour_.kind == K::Retract && !retracted_) {
    // The mediator's record of what it gave up (its position in the call).
    for (const auto& p : call.positions) {
      if (p.party == self() && !p.conceded.empty() && call.available[p.conceded.front()]) {
        retracted_ = true;
        reply.proposal = p.conceded.front();
      }
    }
  }
  if (!opening_) opening_ = reply.proposal;
  const bool holding = behaviour_.kind == K::Stubborn ||
                       (behaviour_.kind == K::ConcedeAfter && call.round <= behaviour_.rounds);
  if (holding && call.available[*opening_]) reply.proposal = *opening_;
  std::vector<Sent> sent;
  if (behaviour_.kind == K::Garbage) {
    Reply bad = reply;
    bad.utilities.assign(bad.utilities.size(), std::numeric_limits<double>::quiet_NaN());
    bad.proposal = script_.agents.size() + 7;
    sent.push_back({0.0, bad});
  }
  sent.push_back({behaviour_.kind == K::Late ? behaviour_.delay : 0.0, reply});
  if (behaviour_.kind == K::Duplicate) sent.push_back({0.0, reply});
  return sent;
}

Mediator mediator_of(const Script& script, std::uint64_t task_id) {
  const std::size_t n = script.agents.size();
  std::vector<AgentIndex> parties;
  std::vector<std::vector<double>> predicted(n);
  std::vector<bool> available(n);
  for (AgentIndex a = 0; a < n; ++a) {
    parties.push_back(a);
    predicted[a] = script.agents[a].predicted;
    available[a] = script.agents[a].candidate;
  }
  Settings settings = script.settings;
  settings.enabled = true;
  return Mediator(settings, context_of(script), task_id, script.requirements, parties,
                  std::move(predicted), {}, std::move(available));
}

namespace {

// A reproducible shuffle key for a party's replies to one round: replies due at the same moment
// come round by round (so each party's own stay in the order it sent them, as one DDS writer's
// do), the parties in an order drawn from `order`.
std::uint64_t arrival_key(std::uint64_t order, const Reply& r) {
  if (order == 0) return 0;
  std::uint64_t x = order ^ (r.party * 0x9E3779B97F4A7C15ULL) ^
                    (static_cast<std::uint64_t>(r.round) * 0xD1B54A32D192ED03ULL);
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 29;
  return (static_cast<std::uint64_t>(r.round) << 32) | (x & 0xFFFFFFFFULL);
}

}  // namespace

Transcript run_in_memory(const Script& script, std::uint64_t order) {
  const std::size_t n = script.agents.size();
  const auto strategy = make_strategy(script.settings.strategy);
  std::vector<ScriptedParty> parties;
  for (AgentIndex a = 0; a < n; ++a) parties.emplace_back(script, a, *strategy);
  Mediator mediator = mediator_of(script, 1);
  const Settings& settings = script.settings;

  // Replies in flight, by delivery time, then the arrival order (send order unless shuffled).
  std::map<std::tuple<double, std::uint64_t, std::uint64_t>, Reply> wire;
  std::uint64_t sent_count = 0;
  double now = 0.0;
  auto dispatch = [&](Mediator::Output& out) {
    for (const auto& call : out.calls) {
      for (auto& party : parties) {
        for (auto& s : party.on_call(call)) {
          wire.emplace(std::make_tuple(now + s.delay, arrival_key(order, s.reply), sent_count++),
                       s.reply);
        }
      }
    }
    out.calls.clear();
  };
  Mediator::Output out;
  mediator.start(now, out);
  dispatch(out);
  const double tick = 0.001;
  const double give_up = settings.deadline + 60.0;
  while ((!mediator.finished() || !wire.empty()) && now < give_up) {
    if (!wire.empty() && std::get<0>(wire.begin()->first) <= now + tick) {
      now = std::max(now, std::get<0>(wire.begin()->first));
      const Reply r = wire.begin()->second;
      wire.erase(wire.begin());
      mediator.on_reply(r, now, out);
    } else {
      now += tick;
      mediator.on_tick(now, out);
    }
    dispatch(out);
  }
  return mediator.transcript();
}

std::vector<std::string> transcript_differences(const Script& script, const Transcript& a,
                                                const Transcript& b) {
  const auto line = [&](const TranscriptEntry& e) {
    const auto id = [&](std::optional<AgentIndex> x) {
      return !x ? std::string("-") : *x < script.agents.size() ? script.agents[*x].id : "?";
    };
    std::string s =
        "round " + std::to_string(e.round) + " " + id(e.party) + " " + to_string(e.event);
    if (e.event != Event::Malformed) s += " " + id(e.candidate) + " '" + e.detail + "'";
    return s;
  };
  std::vector<std::string> d;
  const std::size_t n = std::max(a.entries.size(), b.entries.size());
  for (std::size_t k = 0; k < n && d.size() < 5; ++k) {
    const std::string x = k < a.entries.size() ? line(a.entries[k]) : "(nothing)";
    const std::string y = k < b.entries.size() ? line(b.entries[k]) : "(nothing)";
    if (x != y) d.push_back("entry " + std::to_string(k + 1) + ": " + x + " | " + y);
  }
  return d;
}

std::vector<std::string> differences(const Script& script, const Transcript& t) {
  std::vector<std::string> d;
  const Expectation& e = script.expect;
  if (!t.result) {
    d.push_back("no decision was reached");
    return d;
  }
  const Result& r = *t.result;
  const std::string got = r.assignee < script.agents.size() ? script.agents[r.assignee].id : "?";
  if (e.assignee && *e.assignee != got)
    d.push_back("assignee: expected " + *e.assignee + ", got " + got);
  if (e.agreed && *e.agreed != r.agreed) {
    d.push_back(std::string("expected ") + (*e.agreed ? "an agreement" : "a fallback") + ", got " +
                (r.agreed ? "an agreement" : "a fallback (" + r.reason + ")"));
  }
  if (e.reason && *e.reason != r.reason)
    d.push_back("reason: expected " + *e.reason + ", got " + r.reason);
  if (e.rounds && *e.rounds != r.rounds) {
    d.push_back("rounds: expected " + std::to_string(*e.rounds) + ", got " +
                std::to_string(r.rounds));
  }
  if (e.max_rounds > 0 && r.rounds > e.max_rounds) {
    d.push_back("rounds: expected at most " + std::to_string(e.max_rounds) + ", got " +
                std::to_string(r.rounds));
  }
  const auto found = [&](const std::string& event, const std::string& who) {
    for (const auto& entry : t.entries) {
      const bool same_party = who.empty() || (entry.party && *entry.party < script.agents.size() &&
                                              script.agents[*entry.party].id == who);
      if (event == to_string(entry.event) && same_party) return true;
    }
    return false;
  };
  for (const auto& [event, who] : e.events) {
    if (!found(event, who))
      d.push_back("transcript: no '" + event + "'" + (who.empty() ? "" : " from " + who));
  }
  for (const auto& [event, who] : e.absent) {
    if (found(event, who))
      d.push_back("transcript: a '" + event + "'" + (who.empty() ? "" : " from " + who));
  }
  return d;
}

}  // namespace trustalloc::negotiation
