// Properties of the negotiation over random teams, views, behaviours, bounds and reply orders
// (docs/negotiation.md, "Guarantees"): 10,000 scripted negotiations in memory, each run under
// several orders of arrival within a round.
#include "trustalloc/core/negotiation_script.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <sstream>

using namespace trustalloc;
using namespace trustalloc::negotiation;

namespace {

constexpr int kCases = 10000;
constexpr int kOrders = 4;  // shuffled orders of arrival per case, besides the order of sending

Bounds box(std::mt19937_64& rng, int dims) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bounds b{Vector(dims), Vector(dims)};
  for (int d = 0; d < dims; ++d) {
    const double x = u(rng), y = u(rng);
    b.lower[d] = std::min(x, y);
    b.upper[d] = std::max(x, y);
  }
  return b;
}

Behaviour behaviour_of(std::mt19937_64& rng, AgentKind kind, double round_timeout) {
  std::uniform_int_distribution<int> pick(0, 19);
  switch (pick(rng)) {
    case 0:
    case 1:
      return {BehaviourKind::Stubborn, 0, 0.0};
    case 2:
      return {BehaviourKind::ConcedeAfter, 1 + pick(rng) % 3, 0.0};
    case 3:
      return {BehaviourKind::Silent, 0, 0.0};
    case 4:  // sometimes within the round, sometimes past it
      return {BehaviourKind::Late, 0, round_timeout * (0.3 + 0.1 * pick(rng))};
    case 5:
      return {BehaviourKind::Duplicate, 0, 0.0};
    case 6:
      return {BehaviourKind::Garbage, 0, 0.0};
    case 7:
      return {BehaviourKind::Crash, 1 + pick(rng) % 3, 0.0};
    case 8:
      return {BehaviourKind::Retract, 0, 0.0};
    default:  // half the humans refuse
      if (kind == AgentKind::Human && pick(rng) < 10) return {BehaviourKind::Refuse, 0, 0.0};
      return {};
  }
}

// A random team of 2 to 6 agents, two in five of them humans; views given directly (some of them
// negative: rewards below costs) or, in a quarter of the cases, as beliefs with outcome counts
// read with the step form (evidence strategy).
Script random_script(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Script s;
  s.name = "case " + std::to_string(seed);
  const int dims = 1 + static_cast<int>(rng() % 2);
  s.requirements = Vector(dims);
  for (int d = 0; d < dims; ++d) s.requirements[d] = u(rng);
  const bool beliefs = rng() % 4 == 0;
  s.settings.strategy = beliefs || rng() % 2 ? StrategyKind::Evidence : StrategyKind::Zeuthen;
  s.settings.max_rounds = 1 + static_cast<int>(rng() % 8);
  s.settings.round_timeout = 0.05 + 0.25 * u(rng);
  s.settings.deadline = 0.2 + 1.8 * u(rng);
  s.settings.drop_after = 1 + static_cast<int>(rng() % 3);
  s.tolerance = rng() % 3 == 0 ? 0.05 : 0.0;
  const std::size_t n = 2 + rng() % 5;
  for (std::size_t a = 0; a < n; ++a) {
    ScriptAgent agent;
    agent.id = "a" + std::to_string(a);
    agent.kind = rng() % 5 < 2 ? AgentKind::Human : AgentKind::Robot;
    agent.judgement = TrustModelSpec::artificial_fixed();
    agent.behaviour = behaviour_of(rng, agent.kind, s.settings.round_timeout);
    agent.candidate = rng() % 10 != 0;
    if (beliefs) {
      agent.cost = 0.3 * u(rng);
      Evidence e;
      for (std::size_t c = 0; c < n; ++c) {
        e.beliefs.push_back(box(rng, dims));
        e.observations.push_back(rng() % 4 == 0 ? 0 : rng() % 50);
      }
      agent.evidence = e;
    } else {
      for (std::size_t c = 0; c < n; ++c) {
        // Coarse values make exact ties (and so the tie-breaks) common.
        agent.utilities.push_back(std::round((1.3 * u(rng) - 0.3) * 10.0) / 10.0);
      }
    }
    if (agent.behaviour.kind == BehaviourKind::Silent && rng() % 2 == 0) {
      for (std::size_t c = 0; c < n; ++c) agent.predicted.push_back(u(rng));
    }
    s.agents.push_back(agent);
  }
  s.agents[rng() % n].candidate = true;  // at least one
  return s;
}

// The transcript as text. An ignored copy of a reply (`duplicate`, `late`) is named where it
// arrives, which can be before or after the close of a round or the decision that the other
// parties' replies bring: those entries are listed apart, sorted.
std::string text(const Transcript& t) {
  std::ostringstream out;
  std::multiset<std::string> duplicates;
  for (const auto& e : t.entries) {
    if (e.event == Event::Duplicate || e.event == Event::Late) {
      duplicates.insert(std::to_string(*e.party) + " " + to_string(e.event) + " " + e.detail);
      continue;
    }
    out << e.time << ' ' << e.round << ' ' << (e.party ? static_cast<long>(*e.party) : -1) << ' '
        << to_string(e.event) << ' ' << (e.candidate ? static_cast<long>(*e.candidate) : -1) << ' '
        << e.detail << '\n';
  }
  if (t.result) {
    out << "result " << t.result->assignee << ' ' << t.result->agreed << ' ' << t.result->rounds
        << ' ' << t.result->reason << '\n';
  }
  for (const auto& d : duplicates) out << "ignored: " << d << '\n';
  return out.str();
}

// Every counted proposal of a party; a concession gives up the party's previous proposal.
void check_monotonic(const Script& s, const Transcript& t) {
  std::vector<std::set<AgentIndex>> given_up(s.agents.size());
  std::vector<std::optional<AgentIndex>> last(s.agents.size());
  for (const auto& e : t.entries) {
    const bool counted = e.event == Event::Proposal || e.event == Event::Concession ||
                         e.event == Event::Reevaluation;
    if (!counted || !e.party || !e.candidate) continue;
    const AgentIndex p = *e.party;
    ASSERT_EQ(given_up[p].count(*e.candidate), 0u)
        << s.name << ": " << s.agents[p].id << " proposes a candidate it conceded\n"
        << text(t);
    if (e.event == Event::Concession && last[p]) given_up[p].insert(*last[p]);
    last[p] = e.candidate;
  }
}

// Nobody that spoke ends below its conflict utility without an `override` entry, and every such
// entry is true. Only for views given directly: those are what the party holds throughout.
void check_rational(const Script& s, const Transcript& t) {
  const Result& r = *t.result;
  ASSERT_TRUE(s.agents[r.assignee].candidate) << s.name << ": a voter was given the task";
  if (!r.conflict) return;
  for (AgentIndex p = 0; p < s.agents.size(); ++p) {
    const auto& u = s.agents[p].utilities;
    if (u.empty()) continue;
    bool spoke = false, overridden = false;
    for (const auto& e : t.entries) {
      if (e.party != p) continue;
      spoke = spoke || e.event == Event::Proposal || e.event == Event::Concession;
      overridden = overridden || e.event == Event::Override;
    }
    if (!spoke) continue;
    const bool below = u[r.assignee] < u[*r.conflict];
    EXPECT_EQ(below, overridden) << s.name << ": " << s.agents[p].id << " gets " << u[r.assignee]
                                 << ", its conflict utility is " << u[*r.conflict] << "\n"
                                 << text(t);
  }
}

}  // namespace

TEST(NegotiationProperties, OrderOfArrivalBoundsMonotonicityAndIndividualRationality) {
  int agreements = 0, overrides = 0, several_refusals = 0;
  for (int c = 0; c < kCases; ++c) {
    const Script s = random_script(static_cast<std::uint64_t>(c) + 1);
    const Transcript base = run_in_memory(s);
    ASSERT_TRUE(base.result) << s.name;
    const std::string expected = text(base);
    for (int order = 1; order <= kOrders; ++order) {
      const Transcript t = run_in_memory(s, static_cast<std::uint64_t>(c) * 7919 + order);
      ASSERT_EQ(text(t), expected) << s.name << ", order " << order;
    }
    // Within its bounds: the rounds, and the deadline (plus one 1 ms tick).
    const Result& r = *base.result;
    EXPECT_LE(r.rounds, s.settings.max_rounds) << s.name;
    for (const auto& e : base.entries) {
      if (e.event == Event::Agreement || e.event == Event::Fallback) {
        EXPECT_LE(e.time, s.settings.deadline + 0.0015) << s.name;
      }
    }
    check_monotonic(s, base);
    check_rational(s, base);
    if (::testing::Test::HasFatalFailure()) return;
    agreements += r.agreed;
    int refusals_in_round[64] = {};
    for (const auto& e : base.entries) {
      overrides += e.event == Event::Override;
      if (e.event == Event::Refusal && e.round < 64) ++refusals_in_round[e.round];
    }
    several_refusals += std::any_of(std::begin(refusals_in_round), std::end(refusals_in_round),
                                    [](int k) { return k >= 2; });
  }
  // The cases exercise what the properties are about.
  EXPECT_GT(agreements, kCases / 4);
  EXPECT_GT(several_refusals, 50);
  EXPECT_GT(overrides, 10);
  std::printf("%d cases: %d agreements, %d with several refusals in one round, %d overrides\n",
              kCases, agreements, several_refusals, overrides);
}
