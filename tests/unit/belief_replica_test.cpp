// In lockstep the coordinator learns every agent's beliefs from the ledger's results itself
// (BeliefReplica), so a decision waits for no agent; the agents' published beliefs check it.
#include "builders.hpp"
#include "in_memory_team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/belief_replica.hpp"
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/team_beliefs.hpp"

#include <gtest/gtest.h>

using namespace trustalloc;

namespace {

Scenario shipped(const std::string& name) {
  return config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/" + name);
}

void expect_same(const BeliefSnapshot& expected, const BeliefSnapshot& held) {
  EXPECT_EQ(expected.version, held.version);
  ASSERT_EQ(expected.beliefs.size(), held.beliefs.size());
  for (std::size_t p = 0; p < expected.beliefs.size(); ++p) {
    EXPECT_EQ(expected.beliefs[p].lower, held.beliefs[p].lower) << "peer " << p;
    EXPECT_EQ(expected.beliefs[p].upper, held.beliefs[p].upper) << "peer " << p;
  }
  EXPECT_EQ(expected.observations, held.observations);
}

// A lockstep team without negotiation whose task 1 (λ̄ = 0.1, 0.2) is decided.
struct TaskOneDecided {
  Scenario s = without_negotiation(shipped("default.yaml"));
  Coordination c{s};
  Coordination::Output out;
  AgentIndex first = decide(c, out);

  static Scenario without_negotiation(Scenario s) {
    s.team.negotiation.enabled = false;
    return s;
  }
  static AgentIndex decide(Coordination& c, Coordination::Output& out) {
    c.on_task({1, test::make_task({0.1, 0.2})}, 0.0, out);
    EXPECT_EQ(out.assignments.size(), 1u);
    const AgentIndex a = out.assignments.empty() ? 0 : out.assignments[0].assignee;
    out.clear();
    return a;
  }
};

}  // namespace

TEST(BeliefReplica, OnlyALockstepTeamThatPredictsReplicates) {
  Scenario s = shipped("default.yaml");
  EXPECT_TRUE(replicates_beliefs(s));
  s.team.staleness = 1;
  EXPECT_FALSE(replicates_beliefs(s));
  s.team.staleness = 0;
  s.team.max_in_flight = 2;
  EXPECT_FALSE(replicates_beliefs(s));
  s.team.max_in_flight = 1;
  s.team.protocol = Protocol::Ask;
  EXPECT_FALSE(replicates_beliefs(s));
  s.team.protocol = Protocol::Predict;
  s.team.replicate_beliefs = false;
  EXPECT_FALSE(replicates_beliefs(s));
  EXPECT_FALSE(replicates_beliefs(shipped("shift.yaml"))) << "a team with time";
}

// The whole team in memory, every belief update delivered: at the end the coordinator holds
// every agent's beliefs to the bit, every update it could check agreed, none diverged, and
// the decisions are those of a coordinator that waited for every agent's beliefs.
TEST(BeliefReplica, HoldsEveryAgentsBeliefsToTheBitAndDecidesAsWaitingWould) {
  for (const char* name : {"default.yaml", "fleet-100.yaml"}) {
    SCOPED_TRACE(name);
    Scenario s = shipped(name);
    s.tasks_per_run = 120;
    TeamSimulation team(s, s.seed);
    team.run();
    const CoordinationCounters& c = team.coordinator.counters();
    EXPECT_EQ(c.tasks_completed, 120u);
    EXPECT_EQ(c.belief_divergences, 0u);
    EXPECT_GT(c.beliefs_checked, 120u);
    EXPECT_EQ(c.timeouts, 0u);
    for (AgentIndex a = 0; a < s.agents.size(); ++a) {
      EXPECT_TRUE(team.coordinator.replicated(a));
      expect_same(team.agents[a].beliefs().snapshot(), team.coordinator.beliefs()[a]);
    }
    Scenario waiting = s;
    waiting.team.replicate_beliefs = false;
    TeamSimulation reference(waiting, s.seed);
    reference.run();
    ASSERT_EQ(team.decisions.size(), reference.decisions.size());
    for (std::size_t t = 0; t < team.decisions.size(); ++t) {
      ASSERT_EQ(team.decisions[t].task_id, reference.decisions[t].task_id);
      ASSERT_EQ(team.decisions[t].assignee, reference.decisions[t].assignee) << "decision " << t;
    }
    EXPECT_EQ(c.negotiations, reference.coordinator.counters().negotiations);
  }
}

// Agents that learn a trustee alike share one model of it: the fleet's 100 agents (20 people
// judging by natural trust, 80 robots by the trustee's own model) need two per trustee, not 100.
TEST(BeliefReplica, AgentsThatLearnAlikeShareOneModel) {
  const Scenario s = shipped("fleet-100.yaml");
  const BeliefReplica replica(s);
  EXPECT_EQ(replica.models(), 2 * s.agents.size());
  Scenario partial = shipped("default.yaml");
  const BeliefReplica all(partial);
  partial.agents[0].observes = std::vector<std::string>{partial.agents[1].id};
  const BeliefReplica fewer(partial);
  EXPECT_GT(fewer.models(), all.models()) << "agent 0 no longer learns the others as its kind does";
}

TEST(BeliefReplica, DecidesTheNextTaskOnTheOutcomeWithoutWaitingForAnyAgent) {
  TaskOneDecided t;
  auto& [s, c, out, first] = t;
  c.on_outcome({1, first, true}, 0.0, out);
  out.clear();
  c.on_task({2, test::make_task({0.2, 0.1})}, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u) << "no agent has published anything";
  EXPECT_EQ(c.counters().timeouts, 0u);
  TeamBeliefs learner(s, 0);
  learner.observe(first, test::make_task({0.1, 0.2}), true);
  expect_same(learner.snapshot(), c.beliefs()[0]);
}

// An agent ahead of the ledger (it learned its own outcome before the coordinator heard it) is
// checked once the ledger gets there; one that learned what the ledger never recorded diverges:
// its own beliefs, all of them, are asked for and waited for from then on.
TEST(BeliefReplica, AnAgentThatLearnsOtherwiseIsWaitedForFromThenOn) {
  TaskOneDecided t;
  auto& [s, c, out, first] = t;
  const AgentIndex other = (first + 1) % s.agents.size();
  TeamBeliefs assignee(s, first), stray(s, other);
  assignee.take_update(true);
  stray.take_update(true);
  assignee.observe(first, test::make_task({0.1, 0.2}), true);
  c.on_beliefs(assignee.take_update(false), 0.0, out);  // ahead: waits for the outcome
  EXPECT_EQ(c.counters().beliefs_checked, 0u);
  c.on_outcome({1, first, true}, 0.0, out);
  EXPECT_EQ(c.counters().beliefs_checked, 1u);
  EXPECT_TRUE(out.diverged.empty());
  // `other` learned a failure where the ledger recorded a success.
  stray.observe(first, test::make_task({0.1, 0.2}), false);
  out.clear();
  c.on_beliefs(stray.take_update(false), 0.0, out);
  EXPECT_EQ(out.diverged, std::vector<AgentIndex>{other});
  EXPECT_EQ(c.counters().belief_divergences, 1u);
  EXPECT_FALSE(c.replicated(other));
  EXPECT_TRUE(c.replicated(first));
  EXPECT_EQ(c.beliefs_wanted(), std::vector<AgentIndex>{other});
  out.clear();
  c.on_task({2, test::make_task({0.2, 0.1})}, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "waits for the diverged agent's beliefs";
  c.on_beliefs(stray.take_update(true), 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_TRUE(c.beliefs_wanted().empty());
  expect_same(stray.snapshot(), c.beliefs()[other]);
}

// A coordinator restarted from its ledger learns the final tasks again, in the ledger's order:
// the same beliefs as the one that ran them.
TEST(BeliefReplica, ARestoredCoordinatorLearnsTheLedgerAgain) {
  Scenario s = shipped("default.yaml");
  s.tasks_per_run = 40;
  TeamSimulation team(s, s.seed);
  team.run();
  Coordination restored(s);
  Coordination::Output out;
  restored.restore(team.coordinator.records(team.coordinator.order()), 0.0, out);
  for (AgentIndex a = 0; a < s.agents.size(); ++a)
    expect_same(team.coordinator.beliefs()[a], restored.beliefs()[a]);
}

// In the fleet every negotiation sets the 20 people, who judge alike, against the robots' camp:
// one of them speaks for all (the others follow it), and every negotiation ends as it would
// with all 20 as parties — the same decisions, in the same rounds, from a seventh of the replies.
TEST(BeliefReplica, PartiesThatLearnAlikeSpeakThroughOneAndDecideTheSame) {
  Scenario s = shipped("fleet-100.yaml");
  s.tasks_per_run = 120;
  Scenario everyone = s;
  everyone.team.negotiation.delegates = false;
  TeamSimulation team(s, s.seed), reference(everyone, s.seed);
  team.run();
  reference.run();
  ASSERT_EQ(team.decisions.size(), reference.decisions.size());
  for (std::size_t t = 0; t < team.decisions.size(); ++t)
    ASSERT_EQ(team.decisions[t].assignee, reference.decisions[t].assignee) << "decision " << t;
  const auto& c = team.coordinator.counters();
  ASSERT_GT(c.negotiations, 50u);
  EXPECT_EQ(c.negotiations, reference.coordinator.counters().negotiations);
  EXPECT_EQ(c.negotiation_rounds, reference.coordinator.counters().negotiation_rounds);
  const auto replies = [](const TeamSimulation& t) {
    std::size_t n = 0;
    for (const auto& tr : t.transcripts)
      for (const auto& e : tr.entries) n += e.party && e.round > 0 ? 1 : 0;
    return n;
  };
  EXPECT_LT(replies(team) * 4, replies(reference));
  EXPECT_NE(team.transcripts.front().entries.front().detail.find("follow a party alike"),
            std::string::npos);
}
