// The negotiation state machines (mediator, party, strategies) on a virtual clock.
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/negotiation_script.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace trustalloc;
using namespace trustalloc::negotiation;

namespace {

// A script whose agents state their utilities directly: u[i][c] is agent i's E for candidate c.
Script direct(std::vector<std::vector<double>> u, std::vector<AgentKind> kinds = {}) {
  Script s;
  s.name = "test";
  s.settings.strategy = StrategyKind::Zeuthen;
  s.settings.max_rounds = 6;
  s.settings.round_timeout = 0.05;
  s.settings.deadline = 1.0;
  s.requirements = Vector::Constant(2, 0.5);
  for (std::size_t i = 0; i < u.size(); ++i) {
    ScriptAgent a;
    a.id = "a" + std::to_string(i);
    a.kind = kinds.empty() ? AgentKind::Robot : kinds[i];
    a.utilities = u[i];
    s.agents.push_back(a);
  }
  return s;
}

int count(const Transcript& t, Event e, std::optional<AgentIndex> party = std::nullopt) {
  return static_cast<int>(std::count_if(
      t.entries.begin(), t.entries.end(),
      [&](const TranscriptEntry& x) { return x.event == e && (!party || x.party == party); }));
}

// Zeuthen's rule with these limits; a context of n robots with nothing assigned yet.
Settings zeuthen(int max_rounds, double round_timeout, double deadline) {
  Settings settings;
  settings.strategy = StrategyKind::Zeuthen;
  settings.max_rounds = max_rounds;
  settings.round_timeout = round_timeout;
  settings.deadline = deadline;
  return settings;
}
Context robots(std::size_t n) {
  Context context;
  context.kinds.assign(n, AgentKind::Robot);
  context.assigned.assign(n, 0);
  return context;
}

}  // namespace

TEST(Negotiation, UnanimousOpeningsAgreeInTheFirstRound) {
  const Transcript t = run_in_memory(direct({{0.9, 0.2}, {0.8, 0.1}}));
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);
  EXPECT_EQ(t.result->rounds, 1);
  EXPECT_EQ(count(t, Event::Concession), 0);
}

TEST(Negotiation, TheCampWithLessToLoseConcedes) {
  // The conflict outcome is the fallback's candidate: mean E 0.55 and 0.55, a tie that a0 wins
  // (lower index). a0 would lose (0.8 - 0.5) by accepting a1, below its conflict utility 0.8;
  // a1 gains (0.3 - 0.3) = 0 by accepting a0: a1's proposal has a negative product of gains
  // ((0.5 - 0.8) (0.6 - 0.3)) and concedes.
  const Transcript t = run_in_memory(direct({{0.8, 0.5}, {0.3, 0.6}}));
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);
  EXPECT_EQ(t.result->conflict, std::optional<AgentIndex>(0));
  EXPECT_EQ(t.result->rounds, 2);
  EXPECT_EQ(count(t, Event::Concession, 1), 1);
  EXPECT_EQ(count(t, Event::Concession, 0), 0);
}

TEST(Negotiation, AHoldoutIsSkippedAndTheOtherConcedes) {
  // Conflict candidate 1 (mean E 0.63); a0's and a2's proposals each leave two parties below
  // their conflict utility; a0's asks more of them (|0.4 × -0.7 × -0.4| > |-0.4 × -0.3 × 0.4|),
  // so a0 is designated in round 2. Stubborn, it holds out: in round 3 a2's camp concedes.
  Script s = direct({{0.9, 0.5, 0.1}, {0.2, 0.9, 0.6}, {0.1, 0.5, 0.9}});
  s.agents[0].behaviour.kind = BehaviourKind::Stubborn;
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  int a2_conceded_in = 0;
  for (const auto& e : t.entries) {
    if (e.event == Event::Concession) {
      EXPECT_EQ(e.party, std::optional<AgentIndex>(2));
      a2_conceded_in = e.round;
    }
  }
  EXPECT_EQ(a2_conceded_in, 3);
  EXPECT_EQ(t.result->assignee, 1u);
}

TEST(Negotiation, TwoStubbornPartiesEndInTheFallbackAtTheRoundLimit) {
  Script s = direct({{0.8, 0.5}, {0.3, 0.6}});
  for (auto& a : s.agents) a.behaviour.kind = BehaviourKind::Stubborn;
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_FALSE(t.result->agreed);
  EXPECT_EQ(t.result->reason, "max_rounds");
  EXPECT_EQ(t.result->rounds, s.settings.max_rounds);
  EXPECT_EQ(t.result->assignee, 0u);  // mean E: 0.55 vs 0.55, tie → lowest index
  EXPECT_EQ(count(t, Event::Fallback), 1);
}

TEST(Negotiation, ConcessionsAreNeverRetracted) {
  // Three camps; whoever concedes never proposes that candidate again.
  const Transcript t = run_in_memory(direct({{0.9, 0.5, 0.1}, {0.2, 0.9, 0.6}, {0.1, 0.5, 0.9}}));
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  std::vector<std::vector<AgentIndex>> given_up(3);
  std::vector<std::optional<AgentIndex>> last(3);
  for (const auto& e : t.entries) {
    if (!e.party || !e.candidate) continue;
    if (e.event == Event::Proposal || e.event == Event::Concession) {
      const auto& g = given_up[*e.party];
      EXPECT_EQ(std::count(g.begin(), g.end(), *e.candidate), 0) << "party " << *e.party;
      if (e.event == Event::Concession) given_up[*e.party].push_back(*last[*e.party]);
      last[*e.party] = e.candidate;
    }
  }
  EXPECT_LE(t.result->rounds, 3);
}

TEST(Negotiation, ASilentPartyIsDroppedAndTheRestAgree) {
  Script s = direct({{0.8, 0.5, 0.1}, {0.3, 0.6, 0.1}, {0.1, 0.1, 0.9}});
  s.agents[2].behaviour.kind = BehaviourKind::Silent;
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);  // conflict candidate 0 (a2 never spoke): a1 concedes
  EXPECT_EQ(count(t, Event::Missing, 2), 2);
  EXPECT_EQ(count(t, Event::Dropped, 2), 1);
}

TEST(Negotiation, LateDuplicateAndMalformedRepliesAreNamedAndIgnored) {
  Script s = direct({{0.8, 0.5, 0.4}, {0.3, 0.6, 0.4}, {0.3, 0.6, 0.4}});
  s.agents[0].behaviour.kind = BehaviourKind::Duplicate;
  s.agents[1].behaviour.kind = BehaviourKind::Garbage;
  s.agents[2].behaviour = {BehaviourKind::Late, 0, 0.08};
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_GE(count(t, Event::Duplicate, 0), 1);
  EXPECT_GE(count(t, Event::Malformed), 1);
  EXPECT_GE(count(t, Event::Late, 2), 1);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);  // a2 missed round 1: its view is not in the conflict
}

TEST(Negotiation, AHumanWhoRefusesIsNoLongerACandidate) {
  // a1 (human) is everyone's favourite but refuses once proposed: a0 is the one candidate left,
  // decided in that round.
  Script s = direct({{0.5, 0.9}, {0.4, 0.9}}, {AgentKind::Robot, AgentKind::Human});
  s.agents[1].behaviour.kind = BehaviourKind::Refuse;
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_FALSE(t.result->agreed);
  EXPECT_EQ(t.result->reason, "only_candidate");
  EXPECT_EQ(t.result->assignee, 0u);
  EXPECT_EQ(t.result->rounds, 1);
  EXPECT_EQ(count(t, Event::Refusal, 1), 1);
  EXPECT_EQ(count(t, Event::Malformed), 0);  // a0 proposed a1 in the round a1 refused
  EXPECT_EQ(count(t, Event::Missing), 0);
}

TEST(Negotiation, ARobotCannotRefuse) {
  Script s = direct({{0.5, 0.9}, {0.4, 0.9}});
  s.agents[1].behaviour.kind = BehaviourKind::Refuse;
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_EQ(t.result->assignee, 1u);
  EXPECT_GE(count(t, Event::Malformed, 1), 1);
}

TEST(Negotiation, TheDeadlineBoundsANegotiationOfSlowParties) {
  Script s = direct({{0.8, 0.5}, {0.3, 0.6}});
  s.settings.round_timeout = 0.5;
  s.settings.deadline = 0.3;
  s.agents[1].behaviour = {BehaviourKind::Late, 0, 0.4};
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  // At the deadline the party that has not answered is dropped and blocks nothing: a0 alone
  // agrees (on its proposal, which is also the fallback's choice).
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);
  EXPECT_EQ(count(t, Event::Dropped, 1), 1);
  // The late reply still arrives, after the decision, and is named.
  ASSERT_FALSE(t.entries.empty());
  EXPECT_EQ(t.entries.back().event, Event::Late);
  EXPECT_LE(std::find_if(t.entries.begin(), t.entries.end(),
                         [](const TranscriptEntry& e) { return e.event == Event::Fallback; })
                ->time,
            0.3 + 0.002);
  EXPECT_LE(std::find_if(t.entries.begin(), t.entries.end(),
                         [](const TranscriptEntry& e) { return e.event == Event::Agreement; })
                ->time,
            0.3 + 0.002);
}

TEST(Negotiation, SameInputsSameTranscript) {
  Script s = direct({{0.9, 0.5, 0.1}, {0.2, 0.9, 0.6}, {0.1, 0.5, 0.9}});
  s.agents[1].behaviour = {BehaviourKind::Late, 0, 0.07};
  const Transcript a = run_in_memory(s), b = run_in_memory(s);
  ASSERT_EQ(a.entries.size(), b.entries.size());
  for (std::size_t i = 0; i < a.entries.size(); ++i) {
    EXPECT_EQ(a.entries[i].event, b.entries[i].event);
    EXPECT_EQ(a.entries[i].party, b.entries[i].party);
    EXPECT_EQ(a.entries[i].candidate, b.entries[i].candidate);
    EXPECT_DOUBLE_EQ(a.entries[i].time, b.entries[i].time);
  }
}

TEST(Negotiation, EvidenceExchangeBringsAnUninformedPartyRound) {
  // Two robots judge a1's capability: a0 has seen 40 outcomes and knows a1 is weak at this task;
  // a1 has seen none of its own and believes itself strong. After the exchange both read a0's
  // evidence about a1 and agree without a concession.
  Script s;
  s.settings.strategy = StrategyKind::Evidence;
  s.settings.max_rounds = 6;
  s.requirements = Vector::Constant(1, 0.6);
  for (int i = 0; i < 2; ++i) {
    ScriptAgent a;
    a.id = "r" + std::to_string(i);
    a.judgement = TrustModelSpec::artificial_fixed();
    a.evidence = Evidence{};
    s.agents.push_back(a);
  }
  auto box = [](double l, double u) {
    return Bounds{Vector::Constant(1, l), Vector::Constant(1, u)};
  };
  s.agents[0].evidence->beliefs = {box(0.7, 0.9), box(0.2, 0.4)};
  s.agents[0].evidence->observations = {30, 40};
  s.agents[1].evidence->beliefs = {box(0.5, 0.7), box(0.8, 1.0)};
  s.agents[1].evidence->observations = {5, 0};
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 0u);
  EXPECT_EQ(t.result->rounds, 2);
  EXPECT_EQ(count(t, Event::Reevaluation, 1), 1);
  EXPECT_EQ(count(t, Event::Concession), 0);
}

// The same two robots, but each has seen every candidate as often as the other: the evidence holds
// nothing either would take, so round 2 is a Zeuthen round (one concession, agreement in round 2)
// instead of an exchange that changes nobody's mind.
TEST(Negotiation, EvidenceThatCanChangeNoMindCostsNoRound) {
  Script s;
  s.settings.strategy = StrategyKind::Evidence;
  s.settings.max_rounds = 6;
  s.requirements = Vector::Constant(1, 0.6);
  auto box = [](double l, double u) {
    return Bounds{Vector::Constant(1, l), Vector::Constant(1, u)};
  };
  for (int i = 0; i < 2; ++i) {
    ScriptAgent a;
    a.id = "r" + std::to_string(i);
    a.judgement = TrustModelSpec::artificial_fixed();
    // Each believes itself strong and the other weak.
    a.evidence = i == 0 ? Evidence{{box(0.7, 0.9), box(0.2, 0.4)}, {30, 40}}
                        : Evidence{{box(0.2, 0.4), box(0.8, 1.0)}, {30, 40}};
    s.agents.push_back(a);
  }
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->rounds, 2);
  EXPECT_EQ(count(t, Event::Reevaluation), 0);
  EXPECT_EQ(count(t, Event::Concession), 1);
}

TEST(Negotiation, MergedEvidenceTakesTheBestFoundedBeliefPerCandidate) {
  auto box = [](double l, double u) {
    return Bounds{Vector::Constant(1, l), Vector::Constant(1, u)};
  };
  Evidence a{{box(0.1, 0.2), box(0.3, 0.4)}, {5, 1}};
  Evidence b{{box(0.5, 0.6), box(0.7, 0.8)}, {5, 9}};
  const auto merged = merge_evidence({{1, b}, {0, a}}, 2);
  EXPECT_DOUBLE_EQ(merged[0].lower[0], 0.1);  // tie on 5: the lower party index
  EXPECT_DOUBLE_EQ(merged[1].lower[0], 0.7);
}

TEST(Negotiation, RepliesAreValidatedBeforeTheyCount) {
  Reply r;
  r.party = 0;
  r.round = 1;
  r.proposal = 1;
  r.utilities = {0.1, 0.2};
  EXPECT_FALSE(malformed(r, 2));
  r.utilities = {0.1};
  EXPECT_TRUE(malformed(r, 2));
  r.utilities = {0.1, std::nan("")};
  EXPECT_TRUE(malformed(r, 2));
  r.utilities = {0.1, 0.2};
  r.proposal = 2;
  EXPECT_TRUE(malformed(r, 2));
  r.proposal = 0;
  r.party = 5;
  EXPECT_TRUE(malformed(r, 2));
}

TEST(Negotiation, TwentyPartiesInTwoCampsAgreeInFewRounds) {
  std::vector<std::vector<double>> u;
  for (int i = 0; i < 20; ++i) {
    std::vector<double> row(20, 0.1);
    row[0] = i < 12 ? 0.8 : 0.5;
    row[1] = i < 12 ? 0.6 : 0.7;
    u.push_back(row);
  }
  Script s = direct(u);
  const Transcript t = run_in_memory(s);
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->rounds, 2);     // a whole camp concedes at once
  EXPECT_EQ(t.result->assignee, 0u);  // conflict 0 (mean 0.68 > 0.64): camp 1 leaves 12 below it
}

TEST(Negotiation, ALostAgentThatIsNoPartyIsNoCandidateEither) {
  // The coordinator leaves a lost agent out of the parties and reports it lost: the parties may
  // both prefer it, but it must not be chosen (it would be reallocated at once, and an agent cut
  // off but alive would execute a task that is no longer its own).
  const Settings settings = zeuthen(3, 0.1, 1.0);
  const Context context = robots(3);
  Mediator m(settings, context, 7, Vector::Constant(2, 0.5), {0, 1}, {});
  Mediator::Output out;
  m.start(0.0, out);
  m.on_party_lost(2, 0.0, out);
  ASSERT_FALSE(m.finished());
  double now = 0.0;
  for (int round = 1; !m.finished() && round <= 3; ++round) {
    for (AgentIndex p : {AgentIndex{0}, AgentIndex{1}}) {
      Reply r;
      r.task_id = 7;
      r.round = m.round();
      r.party = p;
      r.proposal = 2;  // both want the lost agent
      r.utilities = {0.2 + 0.1 * static_cast<double>(p), 0.3 - 0.1 * static_cast<double>(p), 0.9};
      m.on_reply(r, now, out);
    }
    now += 0.2;
    m.on_tick(now, out);
  }
  ASSERT_TRUE(m.finished());
  ASSERT_TRUE(m.transcript().result);
  EXPECT_NE(m.transcript().result->assignee, 2u);
  // Every call, the first too (still unpublished when the loss was reported), leaves it out.
  ASSERT_FALSE(out.calls.empty());
  for (const auto& call : out.calls) EXPECT_FALSE(call.available[2]) << "round " << call.round;
}

// Who takes part (docs/negotiation.md): the agents outside the largest camp and every candidate
// some agent prefers; the rest of the largest camp is counted as agreeing.
TEST(NegotiationParties, TheLargestCampSpeaksThroughItsCandidate) {
  // Agents 0..5 prefer 2, 2, 2, 2, 0, 0: the camp of 2 is the largest; 0 and 2 are candidates.
  const std::vector<AgentIndex> preferred = {2, 2, 2, 2, 0, 0};
  const std::vector<std::vector<double>> views(6, std::vector<double>(6, 0.5));
  std::vector<AgentIndex> parties, silent;
  split_parties(views, preferred, std::vector<bool>(6, true), parties, silent);
  EXPECT_EQ(parties, (std::vector<AgentIndex>{0, 2, 4, 5}));
  EXPECT_EQ(silent, (std::vector<AgentIndex>{1, 3}));
  // A lost agent (no voter) is neither.
  std::vector<bool> voters(6, true);
  voters[3] = false;
  parties.clear();
  silent.clear();
  split_parties(views, preferred, voters, parties, silent);
  EXPECT_EQ(silent, (std::vector<AgentIndex>{1}));
  // Two camps of two: no majority to speak for the rest, everyone takes part.
  parties.clear();
  silent.clear();
  split_parties(std::vector<std::vector<double>>(4, std::vector<double>(4, 0.5)), {2, 2, 0, 0},
                std::vector<bool>(4, true), parties, silent);
  EXPECT_EQ(parties, (std::vector<AgentIndex>{0, 1, 2, 3}));
  EXPECT_TRUE(silent.empty());
}

TEST(NegotiationParties, SilentMembersWeighTheirCampsScore) {
  // Two camps of one party each: alone, camp 1 has the smaller product (0.3 × 0.6 < 0.8 × 0.5)
  // and concedes; three silent members behind it (who value 1 at 0.9 and 0 at 0.1) turn it round.
  Call call;
  call.available = {true, true};
  call.positions = {{0, 0, {0.8, 0.3}, {}}, {1, 1, {0.5, 0.6}, {}}};
  call.in_play = {0, 1};
  Context context{{AgentKind::Robot, AgentKind::Robot}, {0, 0}, 0.0};
  ASSERT_EQ(designated_camp(call, context, {}), std::optional<AgentIndex>(1));  // 0.3·0.6 < 0.8·0.5
  // (No conflict candidate in this call: every gain is the utility itself.)
  call.silent_gain = {{0, 0, 3 * std::log(0.1)}, {0, 0, 3 * std::log(0.9)}};
  call.silent_members = {0, 3};
  EXPECT_EQ(designated_camp(call, context, {}), std::optional<AgentIndex>(0));
}

TEST(NegotiationParties, ACallCarriesUtilitiesOnlyForTheCandidatesInPlay) {
  // Ten candidates, two proposed: each position holds two utilities, whatever the team's size.
  const std::size_t n = 10;
  Settings settings;
  settings.enabled = true;
  settings.strategy = StrategyKind::Zeuthen;
  Context context{std::vector<AgentKind>(n, AgentKind::Robot), std::vector<int>(n, 0), 0.0};
  std::vector<std::vector<double>> views(n, std::vector<double>(n, 0.1));
  views[7][7] = 0.9;  // a silent member's view
  Mediator m(settings, context, 5, Vector::Constant(2, 0.5), {3, 4}, views, {7});
  Mediator::Output out;
  m.start(0.0, out);
  for (AgentIndex p : {3u, 4u}) {
    Reply r;
    r.task_id = 5;
    r.round = 1;
    r.party = p;
    r.proposal = p == 3 ? 3 : 4;
    r.utilities.assign(n, 0.2);
    r.utilities[r.proposal] = 0.6;
    m.on_reply(r, 0.01, out);
  }
  ASSERT_EQ(out.calls.size(), 2u);
  const Call& second = out.calls.back();
  // The two proposals and the conflict candidate: the fallback's mean E is 0.3 for 3 and 4 and
  // (0.2 + 0.2 + 0.9) / 3 for 7.
  EXPECT_EQ(second.conflict, std::optional<AgentIndex>(7));
  EXPECT_EQ(second.in_play, (std::vector<AgentIndex>{3, 4, 7}));
  for (const auto& p : second.positions) EXPECT_EQ(p.utilities.size(), 3u);
  EXPECT_EQ(second.silent_members, (std::vector<std::uint32_t>{0, 0, 1}));  // 7 prefers itself
  ASSERT_EQ(second.silent_gain.size(), 3u);
  EXPECT_EQ(second.silent_gain[0].below, 1u);  // 0.1 for 3, 0.9 for its conflict candidate
  EXPECT_DOUBLE_EQ(second.silent_gain[0].log_abs, std::log(0.8));
  EXPECT_EQ(second.silent_gain[2].level, 1u);
}

// Over DDS the other party's reply can close a round between the two copies of a reply: the
// second copy is still a duplicate, not a late answer (the transcript must not depend on the
// order of arrival).
TEST(Negotiation, ASecondCopyOfAReplyIsADuplicateAlsoAfterItsRoundClosed) {
  const Settings settings = zeuthen(6, 1.0, 10.0);
  const Context context = robots(2);
  Mediator m(settings, context, 1, Vector::Constant(2, 0.5), {0, 1}, {});
  Mediator::Output out;
  m.start(0.0, out);
  auto reply = [](AgentIndex party, AgentIndex proposal, int round) {
    Reply r;
    r.task_id = 1;
    r.round = round;
    r.party = party;
    r.proposal = proposal;
    r.utilities = party == 0 ? std::vector<double>{0.8, 0.5} : std::vector<double>{0.3, 0.6};
    return r;
  };
  m.on_reply(reply(0, 0, 1), 0.1, out);
  m.on_reply(reply(1, 1, 1), 0.1, out);  // closes round 1
  ASSERT_EQ(m.round(), 2);
  m.on_reply(reply(0, 0, 1), 0.2, out);  // arm's second copy, after the close
  m.on_reply(reply(0, 0, 2), 0.3, out);
  m.on_reply(reply(1, 0, 2), 0.3, out);  // rover concedes: agreement
  ASSERT_TRUE(m.finished());
  EXPECT_EQ(count(m.transcript(), Event::Duplicate, 0), 1);
  EXPECT_EQ(count(m.transcript(), Event::Late), 0);
}

// A party that hears of others' decisions only in their results misses those in flight: it
// breaks a near-tie with the mediator's counts, which the call carries, not with its own.
TEST(NegotiationParties, APartyBreaksTiesWithTheMediatorsCounts) {
  const std::size_t n = 3;
  Settings settings;
  settings.enabled = true;
  settings.strategy = StrategyKind::Zeuthen;
  Context mediator_view{std::vector<AgentKind>(n, AgentKind::Robot), {0, 4, 0}, 0.05};
  const std::vector<std::vector<double>> views(n, {0.2, 0.5, 0.5});  // 1 and 2 tie
  Mediator m(settings, mediator_view, 9, Vector::Constant(2, 0.5), {0}, views, {});
  Mediator::Output out;
  m.start(0.0, out);
  ASSERT_EQ(out.calls.size(), 1u);
  EXPECT_EQ(out.calls[0].assigned, mediator_view.assigned);

  Context own_view = mediator_view;
  own_view.assigned = {0, 0, 3};  // has not heard of candidate 1's four tasks
  const auto strategy = make_strategy(StrategyKind::Zeuthen);
  auto evaluate = [](const std::vector<Bounds>&) { return std::vector<double>{0.2, 0.5, 0.5}; };
  Party with_counts(0, own_view, *strategy, evaluate, std::nullopt);
  EXPECT_EQ(with_counts.on_call(out.calls[0]).proposal, 2u);  // 1 has more tasks: 2 wins the tie
  Call without = out.calls[0];
  without.assigned.clear();
  Party on_its_own(0, own_view, *strategy, evaluate, std::nullopt);
  EXPECT_EQ(on_its_own.on_call(without).proposal, 1u);  // its own counts: 2 has more
}

// For two parties the product comparison is Zeuthen's comparison of risks, signs included: with
// a, c > 0 the parties' gains on their own proposals and b, e on the other's, party i's risk
// (a - b) / a is below party j's (c - e) / c exactly when a·e < b·c.
TEST(NegotiationConflict, ProductsCompareAsZeuthensRisks) {
  std::uint64_t x = 88172645463325252ULL;
  auto next = [&x] {  // xorshift: values in [-1, 1]
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return static_cast<double>(x % 2001) / 1000.0 - 1.0;
  };
  for (int k = 0; k < 10000; ++k) {
    const double a = std::abs(next()) + 1e-3, c = std::abs(next()) + 1e-3;
    const double b = next(), e = next();
    NashProduct x_i, x_j;  // i's proposal: gains a (i), e (j); j's: b (i), c (j)
    x_i.add(a);
    x_i.add(e);
    x_j.add(b);
    x_j.add(c);
    const double risk_i = (a - b) / a, risk_j = (c - e) / c;
    if (std::abs(risk_i - risk_j) < 1e-6 || std::abs(a * e - b * c) < 1e-9) continue;
    EXPECT_EQ(compare(x_i, x_j) < 0, risk_i < risk_j) << a << " " << b << " " << c << " " << e;
  }
}

TEST(NegotiationConflict, NoPartyConcedesBelowItsConflictUtility) {
  // Conflict candidate 2 (mean E 0.6), proposed by nobody: a1 is designated (the smaller camp)
  // and moves to it, not to a0's proposal (0.3, below its 0.7).
  const Transcript t = run_in_memory(direct({{0.9, 0.3, 0.7}, {0.3, 0.9, 0.7}, {0.45, 0.45, 0.4}}));
  ASSERT_TRUE(t.result);
  EXPECT_TRUE(t.result->agreed);
  EXPECT_EQ(t.result->assignee, 2u);
  EXPECT_EQ(t.result->conflict, std::optional<AgentIndex>(2));
  EXPECT_EQ(count(t, Event::Override), 0);
  for (const auto& e : t.entries) {
    if (e.event == Event::Concession) {
      EXPECT_EQ(e.candidate, std::optional<AgentIndex>(2));
    }
  }
}

TEST(NegotiationConflict, TranscriptsAreComparedEntryByEntryTimesAside) {
  Script s = direct({{0.8, 0.5}, {0.3, 0.6}});
  const Transcript a = run_in_memory(s);
  Transcript b = a;
  for (auto& e : b.entries) e.time += 1.0;  // other clocks: the same transcript
  EXPECT_TRUE(transcript_differences(s, a, b).empty());
  b.entries.push_back({0.0, 2, 1, Event::Malformed, std::nullopt, "proposes an unknown candidate"});
  Transcript c = a;
  c.entries.push_back({0.0, 2, 1, Event::Malformed, std::nullopt, "dropped by validation"});
  EXPECT_TRUE(transcript_differences(s, b, c).empty());  // a malformed entry's words aside
  c.entries.back().party = 0;
  ASSERT_EQ(transcript_differences(s, b, c).size(), 1u);
  EXPECT_NE(transcript_differences(s, b, c)[0].find("a1 malformed | round 2 a0 malformed"),
            std::string::npos)
      << transcript_differences(s, b, c)[0];
}
