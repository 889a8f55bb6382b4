// libFuzzer target: the negotiation mediator (negotiation::Mediator) driven by a sequence of
// operations decoded from the input (negotiation_input.hpp): honest replies from real
// negotiation::Party objects, hostile replies with arbitrary fields (task ids, rounds, parties and
// proposals out of range, NaN/inf or wrongly sized utilities, broken evidence), ticks with
// non-decreasing times, lost parties, malformed messages. After every step the invariants of
// docs/negotiation.md are checked against the mediator's output and transcript; a violation, an
// exception or a sanitizer report is a crash.
#include "fuzz_support.hpp"
#include "negotiation_input.hpp"

#include "trustalloc/core/negotiation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

using namespace trustalloc;
using namespace trustalloc::negotiation;
using namespace trustalloc::fuzz::negotiation_input;
using trustalloc::fuzz::Bytes;

namespace {

constexpr std::uint64_t kTask = 42;

// What the checks know about the negotiation, rebuilt from the transcript entry by entry.
struct Shadow {
  std::size_t n = 0;
  int max_rounds = 1;
  double start = 0, deadline = 0;
  std::vector<bool> party, active, available;
  std::vector<bool> round_available;  // as the current round's call gave it
  std::vector<bool> human;
  std::vector<std::optional<AgentIndex>> last;  // latest accepted proposal per member
  std::vector<std::set<AgentIndex>> given_up;   // conceded candidates per member
  std::size_t seen = 0;                         // transcript entries processed
  std::optional<Result> result;

  std::size_t available_count() const {
    return std::count(available.begin(), available.end(), true);
  }

  // The mediator's rule: a candidate leaves unless it is the last one.
  void remove_candidate(AgentIndex c) {
    if (available[c] && available_count() > 1) available[c] = false;
  }
};

bool context_kind_human(const Shadow& s, AgentIndex p) {
  return p < s.human.size() && s.human[p];
}

bool same(const Result& a, const Result& b) {
  return a.task_id == b.task_id && a.assignee == b.assignee && a.agreed == b.agreed &&
         a.rounds == b.rounds && a.reason == b.reason;
}

// Processes the transcript entries added by one step (a round's entries come when it closes, in
// party order, each with the time its message arrived).
void follow(Shadow& s, const Transcript& t, double now) {
  FUZZ_CHECK(t.entries.size() >= s.seen, "transcript entries are never removed");
  FUZZ_CHECK(t.task_id == kTask, "transcript of the negotiated task");
  for (std::size_t k = s.seen; k < t.entries.size(); ++k) {
    const TranscriptEntry& e = t.entries[k];
    FUZZ_CHECK(e.time >= s.start && e.time <= now, "transcript times within the negotiation");
    if (k > 0) FUZZ_CHECK(e.round >= t.entries[k - 1].round, "rounds never decrease");
    FUZZ_CHECK(!e.party || *e.party < s.n, "a transcript names members of the team only");
    FUZZ_CHECK(!e.candidate || *e.candidate < s.n,
               "a transcript names candidates of the team only");
    FUZZ_CHECK(e.round >= 0 && e.round <= s.max_rounds, "rounds within max_rounds");
    switch (e.event) {
      case Event::Proposal:
      case Event::Concession:
      case Event::Reevaluation: {
        FUZZ_CHECK(e.party && e.candidate, "a proposal names its party and candidate");
        const AgentIndex p = *e.party, c = *e.candidate;
        FUZZ_CHECK(s.party[p] && s.active[p], "only an active party's proposal is accepted");
        FUZZ_CHECK(s.round_available[c], "an accepted proposal names a candidate of its call");
        FUZZ_CHECK(!s.given_up[p].count(c), "a conceded candidate is never proposed again");
        if (e.event == Event::Concession) {
          FUZZ_CHECK(s.last[p] && *s.last[p] != c, "a concession moves away from a held proposal");
          s.given_up[p].insert(*s.last[p]);
        }
        s.last[p] = c;
        break;
      }
      case Event::Refusal:
        FUZZ_CHECK(e.party && e.candidate && *e.party == *e.candidate, "a party refuses itself");
        FUZZ_CHECK(context_kind_human(s, *e.party), "only a human refuses");
        if (e.detail == "no longer a candidate") {
          FUZZ_CHECK(s.available[*e.candidate] && s.available_count() > 1,
                     "a refusal never leaves no candidate");
          s.available[*e.candidate] = false;
        }
        break;
      case Event::Dropped:
        FUZZ_CHECK(e.party && s.party[*e.party], "only parties are dropped");
        FUZZ_CHECK(s.active[*e.party], "a party is dropped once");
        s.active[*e.party] = false;
        // Dropped for silence also ends its candidacy (liveliness lost did at once, on_party_lost).
        if (e.detail.find("no longer a candidate") != std::string::npos) {
          FUZZ_CHECK(s.available[*e.party] && s.available_count() > 1,
                     "a dropped party leaves a candidate");
          s.available[*e.party] = false;
        }
        break;
      case Event::Agreement:
      case Event::Fallback:
        FUZZ_CHECK(t.result, "a decision entry comes with a result");
        break;
      default:
        break;
    }
  }
  s.seen = t.entries.size();
}

// After every step.
void check(Shadow& s, const Mediator& m, const Mediator::Output& out, double now) {
  const Transcript& t = m.transcript();
  follow(s, t, now);
  FUZZ_CHECK(m.round() >= 1 && m.round() <= s.max_rounds, "1 <= round <= max_rounds");
  FUZZ_CHECK(m.finished() == t.result.has_value(), "finished() is a result in the transcript");
  if (out.result) {
    FUZZ_CHECK(!s.result, "the result is given once");
    s.result = out.result;
  }
  if (s.result) {
    FUZZ_CHECK(t.result && same(*t.result, *s.result), "the result never changes");
    FUZZ_CHECK(out.calls.empty() || !out.result, "no call after the decision");
    const Result& r = *s.result;
    FUZZ_CHECK(r.task_id == kTask, "result of the negotiated task");
    FUZZ_CHECK(r.rounds == m.round() && r.rounds <= s.max_rounds, "result rounds <= max_rounds");
    FUZZ_CHECK(r.assignee < s.n && s.available[r.assignee],
               "the assignee is an available candidate");
    FUZZ_CHECK(r.reason == "agreement" || r.reason == "only_candidate" ||
                   r.reason == "max_rounds" || r.reason == "deadline" || r.reason == "no_parties",
               "a known reason");
    FUZZ_CHECK(r.reason != "only_candidate" || s.available_count() == 1,
               "only_candidate: one candidate is left");
    FUZZ_CHECK(r.agreed == (r.reason == "agreement"), "agreed exactly on agreement");
    if (r.agreed) {
      for (AgentIndex p = 0; p < s.n; ++p) {
        if (s.party[p] && s.active[p]) {
          FUZZ_CHECK(s.last[p] && *s.last[p] == r.assignee,
                     "an agreement is every active party's proposal");
        }
      }
    }
  } else {
    FUZZ_CHECK(!t.result, "no result without the output saying so");
  }
  FUZZ_CHECK(out.calls.size() <= 1, "at most one round opens per step");
  for (const Call& c : out.calls) {
    FUZZ_CHECK(!s.result, "no call once decided");
    FUZZ_CHECK(c.task_id == kTask && c.round == m.round(), "a call opens the current round");
    FUZZ_CHECK(c.available == s.available, "a call's candidates are the available ones");
    FUZZ_CHECK(!c.conflict || (c.available[*c.conflict] && c.slot(*c.conflict)),
               "the conflict candidate is available and in play");
    s.round_available = c.available;
    std::vector<AgentIndex> active;
    for (AgentIndex p = 0; p < s.n; ++p) {
      if (s.party[p] && s.active[p]) active.push_back(p);
    }
    FUZZ_CHECK(c.parties == active, "a call names the active parties");
    for (const Position& pos : c.positions) {
      FUZZ_CHECK(pos.party < s.n && s.party[pos.party], "positions of parties");
      FUZZ_CHECK(
          pos.proposal < s.n && c.slot(pos.proposal) && pos.utilities.size() == c.in_play.size(),
          "well-formed positions: a utility per candidate in play");
    }
  }
}

// A reply with arbitrary fields (negotiation_input.hpp).
Reply hostile_reply(Bytes& in, const Shadow& s, const std::vector<AgentIndex>& parties, int round) {
  Reply r;
  const std::uint8_t f = in.byte();
  switch (f & 3) {
    case 2:
      r.task_id = kTask + 1;
      break;
    case 3:
      r.task_id = in.raw<std::uint64_t>();
      break;
    default:
      r.task_id = kTask;
  }
  switch (in.byte() % 8) {
    case 2:
      r.round = round - 1;
      break;
    case 3:
      r.round = round + 1;
      break;
    case 4:
      r.round = 0;
      break;
    case 5:
      r.round = -1;
      break;
    case 6:
      r.round = std::numeric_limits<int>::max();
      break;
    case 7:
      r.round = in.raw<std::int32_t>();
      break;
    default:
      r.round = round;
  }
  const std::uint8_t p = in.byte();
  if (p < 200) {
    r.party = parties[p % parties.size()];
  } else {
    const AgentIndex odd[] = {s.n, s.n + 1, static_cast<AgentIndex>(p % s.n), SIZE_MAX};
    r.party = odd[p % 4];
  }
  r.kind = (f & 4) ? ReplyKind::Refuse : ReplyKind::Propose;
  const std::uint8_t q = in.byte();
  if (q < 200) {
    r.proposal = q % s.n;
  } else {
    const AgentIndex odd[] = {s.n, s.n + 5, SIZE_MAX};
    r.proposal = odd[q % 3];
  }
  const auto size = [&] {
    const std::uint8_t b = in.byte();
    return b < 220 ? s.n : static_cast<std::size_t>(b % (s.n + 3));
  };
  r.utilities.resize(size());
  for (double& u : r.utilities) u = in.value();
  if (f & 8) {
    Evidence e;
    e.beliefs.resize(size());
    for (Bounds& b : e.beliefs) {
      const std::uint8_t d = in.byte();
      const int dims = d < 220 ? 2 : d % 4;
      b.lower.resize(dims);
      b.upper.resize(d < 250 ? dims : (dims + 1) % 4);
      for (Eigen::Index i = 0; i < b.lower.size(); ++i) b.lower[i] = in.value();
      for (Eigen::Index i = 0; i < b.upper.size(); ++i) b.upper[i] = in.value();
    }
    e.observations.resize(size());
    for (auto& o : e.observations) o = (f & 16) ? in.raw<std::uint64_t>() : in.byte();
    r.evidence = std::move(e);
  }
  return r;
}

void run(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  Shadow s;
  s.n = 2 + in.byte() % 7;
  const std::size_t n = s.n;
  const std::uint8_t party_mask = in.byte(), human_mask = in.byte(), settings_byte = in.byte();
  std::vector<AgentIndex> parties;
  for (AgentIndex a = 0; a < n; ++a) {
    if (party_mask & (1u << a)) parties.push_back(a);
  }
  if (parties.size() < 2) {
    parties.clear();
    for (AgentIndex a = 0; a < n; ++a) parties.push_back(a);
  }
  Settings settings;
  settings.enabled = true;
  settings.strategy = (settings_byte & 1) ? StrategyKind::Evidence : StrategyKind::Zeuthen;
  settings.drop_after = 1 + ((settings_byte >> 1) & 3) % 3;
  settings.max_rounds = 1 + ((settings_byte >> 3) & 15);
  settings.round_timeout = 0.01 * (1 + in.byte() % 64);
  settings.deadline = 0.02 * (1 + in.byte());
  Context context;
  context.tolerance = 0.05 * (in.byte() % 8);
  for (AgentIndex a = 0; a < n; ++a) {
    context.kinds.push_back((human_mask & (1u << a)) ? AgentKind::Human : AgentKind::Robot);
    context.assigned.push_back(in.byte() % 5);
  }
  std::vector<std::vector<double>> predicted(n);
  const std::uint8_t predicted_mask = in.byte();
  for (std::size_t k = 0; k < parties.size(); ++k) {
    if (!(predicted_mask & (1u << k))) continue;
    const std::uint8_t b = in.byte();
    predicted[parties[k]].resize(b < kOddSize ? n : b % (n + 2));
    // The coordinator's own estimates: finite (large ones still overflow a mean).
    for (double& u : predicted[parties[k]]) {
      u = in.value();
      if (!std::isfinite(u)) u = 0.0;
    }
  }
  std::vector<std::vector<double>> honest(n);
  for (AgentIndex p : parties) {
    honest[p].resize(n);
    for (double& u : honest[p]) u = in.byte() / 255.0;
  }
  const std::uint8_t evidence_mask = in.byte();
  const auto strategy = make_strategy(settings.strategy);
  std::vector<std::unique_ptr<Party>> agents(n);
  for (std::size_t k = 0; k < parties.size(); ++k) {
    const AgentIndex p = parties[k];
    std::optional<Evidence> evidence;
    if (evidence_mask & (1u << k)) {
      Evidence e;
      for (AgentIndex c = 0; c < n; ++c) {
        const double lower = in.byte() / 255.0;
        const double upper = lower + (1.0 - lower) * (in.byte() / 255.0);
        e.beliefs.push_back(
            Bounds{Vector::Constant(2, lower), Vector::Constant(2, std::min(upper, 1.0))});
        e.observations.push_back(in.byte());
      }
      evidence = std::move(e);
    }
    // Utilities from beliefs where it has some (after an evidence exchange), else its own.
    const std::vector<double> own = honest[p];
    auto evaluate = [own](const std::vector<Bounds>& beliefs) {
      std::vector<double> u = own;
      for (std::size_t c = 0; c < u.size() && c < beliefs.size(); ++c) {
        if (beliefs[c].lower.size() > 0)
          u[c] = 0.5 * (beliefs[c].lower.mean() + beliefs[c].upper.mean());
      }
      return u;
    };
    agents[p] = std::make_unique<Party>(p, context, *strategy, evaluate, evidence);
  }

  s.max_rounds = settings.max_rounds;
  s.deadline = settings.deadline;
  s.party.assign(n, false);
  for (AgentIndex p : parties) s.party[p] = true;
  s.active = s.party;
  s.available.assign(n, true);
  s.round_available = s.available;
  for (AgentIndex a = 0; a < n; ++a) s.human.push_back(context.kinds[a] == AgentKind::Human);
  s.last.assign(n, std::nullopt);
  s.given_up.assign(n, {});

  Mediator m(settings, context, kTask, Vector::Constant(2, 0.5), parties, predicted);
  double now = in.byte() * 0.01;
  s.start = now;
  std::vector<Call> calls;  // every call so far
  std::optional<Reply> last_reply;

  const auto step = [&](auto&& action) {
    Mediator::Output out;
    action(out);
    check(s, m, out, now);
    for (auto& c : out.calls) calls.push_back(std::move(c));
  };
  const auto reply = [&](const Reply& r) {
    last_reply = r;
    step([&](Mediator::Output& out) { m.on_reply(r, now, out); });
  };
  const auto honest_reply = [&](AgentIndex p, const Call& call, bool refuse) {
    Reply r = refuse ? agents[p]->refuse(call) : agents[p]->on_call(call);
    FUZZ_CHECK(!malformed(r, n), "an honest party's reply is well-formed");
    reply(r);
  };
  const auto tick = [&](double dt) {
    now += dt;
    step([&](Mediator::Output& out) { m.on_tick(now, out); });
    if (now >= s.start + s.deadline)
      FUZZ_CHECK(m.finished(), "decided once the deadline has passed");
  };

  step([&](Mediator::Output& out) { m.start(now, out); });
  FUZZ_CHECK(!calls.empty(), "start opens round 1");
  for (int op = 0; op < kMaxOps && !in.empty(); ++op) {
    const std::uint8_t code = in.byte() % 16;
    if (code < kHostile) {
      const std::uint8_t b = in.byte();
      honest_reply(parties[b % parties.size()], calls.back(), b & 0x80);
    } else if (code < kTick) {
      reply(hostile_reply(in, s, parties, m.round()));
    } else if (code < kLongTick) {
      tick(in.byte() * 0.002);
    } else if (code == kLongTick) {
      tick(in.byte() * 0.05);
    } else if (code == kResend) {
      if (last_reply) reply(*last_reply);
    } else if (code == kLost) {
      const AgentIndex a = in.byte() % (n + 2);
      // A lost member loses its candidacy at once (a party is also dropped, in the transcript).
      if (a < n && !m.finished()) s.remove_candidate(a);
      step([&](Mediator::Output& out) { m.on_party_lost(a, now, out); });
    } else if (code == kMalformed) {
      const std::uint8_t b = in.byte();
      const std::optional<AgentIndex> who =
          b < 128 ? std::optional<AgentIndex>(b % n) : std::nullopt;
      step([&](Mediator::Output&) { m.on_malformed(who, "fuzz", now); });
    } else if (code == kOldCall) {
      const std::uint8_t b = in.byte();
      honest_reply(parties[b % parties.size()], calls[in.byte() % calls.size()], false);
    } else {
      tick(0.0);
    }
  }
  // However the input ends, time runs out: the negotiation must end.
  tick(s.deadline + settings.round_timeout);
  FUZZ_CHECK(m.finished(), "a negotiation always ends");

  static const bool verbose = std::getenv("TRUSTALLOC_FUZZ_VERBOSE") != nullptr;
  if (verbose) {  // triage: what happened
    for (const TranscriptEntry& e : m.transcript().entries) {
      std::fprintf(stderr, "%8.3f r%d %-12s party %-3s candidate %-3s %s\n", e.time, e.round,
                   to_string(e.event), e.party ? std::to_string(*e.party).c_str() : "-",
                   e.candidate ? std::to_string(*e.candidate).c_str() : "-", e.detail.c_str());
    }
    const Result& r = *s.result;
    std::fprintf(stderr, "result: assignee %zu, %s, %d rounds, %s\n", r.assignee,
                 r.agreed ? "agreed" : "fallback", r.rounds, r.reason.c_str());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    run(data, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exception escaped: %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
