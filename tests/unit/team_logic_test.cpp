// The coordinator and agent state machines wired together in memory, without DDS: what the
// distributed team computes, checked against the central simulator.
#include "builders.hpp"
#include "in_memory_team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"

#include <gtest/gtest.h>
#include <map>

#include <set>

using namespace trustalloc;

namespace {

// The default team deciding alone (these tests are about the coordinator's own decisions;
// negotiation has its own tests below and in negotiation_test.cpp).
Scenario default_team() {
  Scenario s =
      config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml");
  s.team.negotiation.enabled = false;
  return s;
}

// The coordinator hears every agent's beliefs (at time 0): it can decide.
void hear_every_agent(Coordination& c, const Scenario& s, Coordination::Output& out) {
  for (AgentIndex a = 0; a < s.agents.size(); ++a) {
    BeliefSnapshot b = c.beliefs()[a];
    c.on_snapshot(b, 0.0, out);
  }
}

// Then task 1 (λ̄ = 0.5, 0.5) decided: its assignee (`out` cleared).
AgentIndex decide_task_one(Coordination& c, const Scenario& s, Coordination::Output& out) {
  hear_every_agent(c, s, out);
  c.on_task(TaskRequest{1, test::make_task({0.5, 0.5})}, 0.0, out);
  EXPECT_EQ(out.assignments.size(), 1u);
  const AgentIndex first = out.assignments.empty() ? 0 : out.assignments[0].assignee;
  out.clear();
  return first;
}

}  // namespace

// Greedy, and exploring as the simulator does (docs/model.md, "Exploration": the coordinator
// draws on the simulator's stream of run 0 of the scenario's seed).
TEST(TeamLogic, MakesTheSameAssignmentsAsTheCentralSimulator) {
  std::map<ExplorationRule, std::vector<AgentIndex>> assignees;
  for (auto rule :
       {ExplorationRule::None, ExplorationRule::Thompson, ExplorationRule::Voi,
        ExplorationRule::Opportunistic, ExplorationRule::BayesUcb, ExplorationRule::Ids})
    for (Protocol protocol : {Protocol::Predict, Protocol::Ask}) {
      SCOPED_TRACE(static_cast<int>(rule));
      Scenario s = default_team();
      s.team.humans_use_natural_trust = false;  // everyone judges as the central allocator does
      s.team.protocol = protocol;
      s.exploration.rule = rule;
      s.seed = 11;
      s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
      test::InMemoryTeam team(s, 11);
      team.run();
      const SimulationResult central = simulate(s, 1, 11);
      const auto& expected = central.methods[0].first_run;
      ASSERT_EQ(team.decisions.size(), expected.size());
      for (std::size_t t = 0; t < expected.size(); ++t) {
        ASSERT_EQ(team.decisions[t].task_id, t);
        ASSERT_EQ(team.decisions[t].assignee, expected[t].agent) << "task " << t;
        EXPECT_TRUE(team.decisions[t].agreed);
        if (protocol == Protocol::Predict) assignees[rule].push_back(expected[t].agent);
      }
      EXPECT_EQ(team.coordinator.counters().tasks_completed, expected.size());
      EXPECT_EQ(team.coordinator.counters().disagreements, 0u);
    }
  EXPECT_NE(assignees[ExplorationRule::Thompson], assignees[ExplorationRule::None]);
  EXPECT_NE(assignees[ExplorationRule::Voi], assignees[ExplorationRule::None]);
  EXPECT_NE(assignees[ExplorationRule::Opportunistic], assignees[ExplorationRule::None]);
  EXPECT_NE(assignees[ExplorationRule::BayesUcb], assignees[ExplorationRule::None]);
  EXPECT_NE(assignees[ExplorationRule::Ids], assignees[ExplorationRule::None]);
}

// `known: predictive`: the coordinator replaces a known agent's E too (here the robots, known
// from their narrow beliefs), and still makes the simulator's assignments; they are not those of
// the same rule judging the robots by their trust.
TEST(TeamLogic, MakesTheSameAssignmentsAsTheCentralSimulatorJudgingKnownAgentsByTheLikelihood) {
  std::map<bool, std::vector<AgentIndex>> assignees;
  for (bool known : {false, true})
    for (Protocol protocol : {Protocol::Predict, Protocol::Ask}) {
      SCOPED_TRACE(known);
      Scenario s = default_team();
      for (AgentSpec& a : s.agents) {
        if (a.kind == AgentKind::Robot) a.model.update = UpdateRule::None;
      }
      s.team.humans_use_natural_trust = false;
      s.team.protocol = protocol;
      s.exploration.rule = ExplorationRule::BayesUcb;
      s.exploration.known_predictive = known;
      s.seed = 11;
      s.methods = {MethodSpec::of("trust", MethodKind::Trust)};
      test::InMemoryTeam team(s, 11);
      team.run();
      const auto& expected = simulate(s, 1, 11).methods[0].first_run;
      ASSERT_EQ(team.decisions.size(), expected.size());
      for (std::size_t t = 0; t < expected.size(); ++t) {
        ASSERT_EQ(team.decisions[t].assignee, expected[t].agent) << "task " << t;
        EXPECT_TRUE(team.decisions[t].agreed);
        if (protocol == Protocol::Predict) assignees[known].push_back(expected[t].agent);
      }
      EXPECT_EQ(team.coordinator.counters().disagreements, 0u);
    }
  EXPECT_NE(assignees[true], assignees[false]);
}

// What the team did: the assignee of each task, and how many it missed.
struct ShiftRecord {
  std::vector<AgentIndex> assignees;
  std::uint64_t missed = 0;
};

void same_as_the_shift_simulator(const Scenario& s, const char* file, ShiftRecord& record) {
  test::InMemoryTeam team(s, 7);
  team.run();
  const ShiftMetrics central = simulate_shift(s, 1, 7).methods[0].runs[0];
  ASSERT_EQ(team.decisions.size(), central.assignees.size()) << file;
  for (std::size_t t = 0; t < central.assignees.size(); ++t) {
    ASSERT_EQ(team.decisions[t].task_id, t) << file;
    ASSERT_EQ(team.decisions[t].assignee, central.assignees[t]) << file << ", task " << t;
  }
  const auto& c = team.coordinator.counters();
  EXPECT_EQ(c.tasks_completed, central.assignees.size()) << file;
  EXPECT_EQ(c.missed, static_cast<std::uint64_t>(central.missed)) << file;
  EXPECT_GT(c.missed, 0u) << file << ": the load makes queues long enough to miss tasks";
  EXPECT_NEAR(team_total_reward(s, team.coordinator), central.total_reward, 1e-9) << file;
  for (const auto& agent : team.agents) EXPECT_EQ(agent.beliefs().version(), c.tasks_completed);
  record.assignees = central.assignees;
  record.missed = c.missed;
}

// With time (docs/capacity.md): tasks arrive over the shift and wait in the agents' queues; the
// team decides each on arrival with what has finished by then — capacity-blind as the central
// shift simulator's `trust` method does, or with the queues and the capacity each person's
// trust-agent reports after each task as its `capacity-reported` method does — task for task,
// and misses the same tasks.
TEST(TeamLogic, OverAShiftMakesTheSameAssignmentsAsTheShiftSimulator) {
  for (const char* file : {"shift.yaml", "tired.yaml"}) {
    std::map<bool, ShiftRecord> record;
    for (const bool capacity : {false, true}) {
      SCOPED_TRACE(std::string(file) + (capacity ? ", capacity-reported" : ", trust"));
      Scenario s =
          config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/" + file);
      s.team.negotiation.enabled = false;
      s.team.humans_use_natural_trust = false;  // everyone judges as the central allocator does
      s.time->team_uses_capacity = capacity;
      s.methods = {capacity ? MethodSpec::of("capacity-reported", MethodKind::CapacityReported)
                            : MethodSpec::of("trust", MethodKind::Trust)};
      same_as_the_shift_simulator(s, file, record[capacity]);
    }
    // Knowing the queues and the people's capacity changes the decisions and misses fewer.
    std::size_t changed = 0;
    for (std::size_t t = 0; t < record[true].assignees.size(); ++t)
      changed += record[true].assignees[t] != record[false].assignees[t];
    EXPECT_GT(changed, 0u) << file;  // (measured: 13 of 1,190 on shift.yaml, 571 on tired.yaml)
    EXPECT_LT(record[true].missed, record[false].missed) << file;
  }
}

TEST(TeamLogic, NaturalAndArtificialTrustDisagreeYetEveryTaskEndsOnce) {
  const Scenario s = default_team();
  test::InMemoryTeam team(s, 3);
  team.run();
  const auto& c = team.coordinator.counters();
  EXPECT_EQ(c.tasks_published, static_cast<std::uint64_t>(s.tasks_per_run));
  EXPECT_EQ(c.tasks_completed, c.tasks_published);
  EXPECT_GT(c.disagreements, 0u);
  EXPECT_EQ(c.agreements + c.disagreements, c.tasks_published);
  for (std::uint64_t id : team.coordinator.order()) {
    const TaskState state = team.coordinator.entry(id)->state;
    EXPECT_TRUE(state == TaskState::Succeeded || state == TaskState::Failed);
  }
  std::uint64_t executed = 0;
  for (const auto& agent : team.agents) {
    executed += agent.executed();
    EXPECT_EQ(agent.load(), 0u);
    EXPECT_EQ(agent.rejected_total(), 0u);
    EXPECT_EQ(agent.beliefs().version(), c.tasks_completed);
  }
  EXPECT_EQ(executed, c.tasks_completed);  // nothing executed twice
}

TEST(TeamLogic, RobotsLearnTheirPeersCapabilities) {
  Scenario s = default_team();
  s.tasks_per_run = 600;
  test::InMemoryTeam team(s, 5);
  team.run();
  const AgentIndex arm = s.agent_index("arm");
  for (AgentIndex peer = 0; peer < s.agents.size(); ++peer) {
    const auto& model = team.agents[arm].beliefs().model(peer);
    if (model.observations() < 60) continue;  // too few tasks to judge
    const Vector& truth = s.agents[peer].capabilities;
    for (int i = 0; i < s.dimensions; ++i) {
      const double width = model.bounds().upper[i] - model.bounds().lower[i];
      EXPECT_LT(width, 0.9) << s.agents[peer].id << " dimension " << i;
      EXPECT_LT(std::abs(0.5 * (model.bounds().lower[i] + model.bounds().upper[i]) - truth[i]),
                0.25)
          << s.agents[peer].id << " dimension " << i;
    }
  }
}

TEST(Coordination, RejectsWhatTheLedgerForbids) {
  Scenario s = default_team();
  s.team.replicate_beliefs = false;  // the snapshots below are held, not checked
  Coordination c(s);
  Coordination::Output out;
  const Vector task = test::make_task({0.1, 0.1});
  EXPECT_FALSE(c.on_task({7, task}, 0, out));
  EXPECT_EQ(c.on_task({7, task}, 0, out), Rejection::Duplicate);
  ASSERT_EQ(out.assignments.size(), 1u);  // predicted from the priors at version 0
  const AgentIndex assignee = out.assignments[0].assignee;
  const AgentIndex other = (assignee + 1) % s.agents.size();
  EXPECT_EQ(c.on_outcome({8, assignee, true}, 0, out), Rejection::UnknownTask);
  EXPECT_EQ(c.on_outcome({7, other, true}, 0, out), Rejection::NotAssignee);
  EXPECT_FALSE(c.on_outcome({7, assignee, true}, 0, out));
  EXPECT_EQ(c.on_outcome({7, assignee, false}, 0, out), Rejection::Duplicate);
  EXPECT_EQ(c.on_outcome({7, other, false}, 0, out), Rejection::NotAssignee);
  EXPECT_EQ(c.entry(7)->state, TaskState::Succeeded);
  BeliefSnapshot snap = c.beliefs()[other];
  snap.version = 3;
  EXPECT_FALSE(c.on_snapshot(snap, 0, out));
  snap.version = 2;
  EXPECT_EQ(c.on_snapshot(snap, 0, out), Rejection::Stale);  // a replay of something older
  EXPECT_EQ(c.counters().rejected[static_cast<int>(Rejection::Duplicate)], 2u);
  EXPECT_EQ(c.counters().rejected[static_cast<int>(Rejection::NotAssignee)], 2u);
}

TEST(Coordination, WaitsForCurrentBeliefsThenDecidesAtTheDeadline) {
  Scenario s = default_team();
  s.team.replicate_beliefs = false;  // team.beliefs: published
  Coordination c(s);
  Coordination::Output out;
  c.on_task({1, test::make_task({0.1, 0.2})}, 0.0, out);
  const AgentIndex first = out.assignments.at(0).assignee;
  c.on_outcome({1, first, true}, 0.0, out);
  out.clear();
  c.on_task({2, test::make_task({0.2, 0.1})}, 0.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "no agent has reported learning from task 1 yet";
  c.on_tick(s.team.decision_timeout - 0.01, out);
  EXPECT_TRUE(out.assignments.empty());
  c.on_tick(s.team.decision_timeout + 0.01, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_EQ(c.counters().timeouts, 1u);
}

TEST(AgentLogic, LearnsFromAnOutcomeThatArrivesBeforeItsAssignment) {
  const Scenario s = default_team();
  AgentLogic agent(s, 0);
  AgentLogic::Output out;
  EXPECT_FALSE(agent.on_outcome({4, 1, true}, out));
  EXPECT_EQ(agent.waiting_outcomes(), 1u);
  EXPECT_EQ(agent.beliefs().version(), 0u);
  EXPECT_FALSE(agent.on_assignment({4, 1, test::make_task({0.3, 0.3}), true, 1}, out));
  EXPECT_EQ(agent.waiting_outcomes(), 0u);
  EXPECT_EQ(agent.beliefs().version(), 1u);
  EXPECT_TRUE(out.beliefs_changed);
}

// A task that waited past max_wait in a queue was never executed: it counts (the versions stay
// in step with the ledger) but teaches nothing about the agent that missed it.
TEST(AgentLogic, AMissedTaskIsCountedButNotLearnedFrom) {
  const Scenario s = default_team();
  AgentLogic agent(s, 0), peer(s, 1);
  AgentLogic::Output out;
  const Assignment mine{1, 0, test::make_task({0.3, 0.3}), true, 1};
  agent.on_assignment(mine, out);
  peer.on_assignment(mine, out);
  const Bounds before = agent.beliefs().model(0).bounds();
  const Outcome o = agent.miss(1, out);
  EXPECT_TRUE(o.missed);
  EXPECT_FALSE(o.success);
  EXPECT_EQ(agent.load(), 0u);
  EXPECT_EQ(agent.executed(), 0u) << "never executed";
  EXPECT_EQ(agent.beliefs().version(), 1u);
  EXPECT_EQ(agent.beliefs().model(0).observations(), 0u);
  EXPECT_TRUE(agent.beliefs().model(0).bounds().lower.isApprox(before.lower));
  ASSERT_EQ(out.learned.size(), 1u);
  EXPECT_FALSE(out.learned[0].observed) << "a restart replays it as counted, not learned";
  // A peer hearing the ledger's result learns nothing either.
  TaskResult r{mine, false, true};
  EXPECT_FALSE(peer.on_result(r, out));
  EXPECT_EQ(peer.beliefs().version(), 1u);
  EXPECT_EQ(peer.beliefs().model(0).observations(), 0u);
  // The coordinator records it as a failure, counted as missed, and says so in the result.
  Scenario timed = s;
  timed.time = TimeSpec{};
  Coordination c(timed);
  Coordination::Output cout;
  hear_every_agent(c, timed, cout);
  c.on_task(TaskRequest{1, test::make_task({0.3, 0.3}), 2.5}, 0.0, cout);
  ASSERT_EQ(cout.assignments.size(), 1u);
  EXPECT_DOUBLE_EQ(cout.assignments[0].arrival, 2.5) << "the assignee's queue times it from then";
  const AgentIndex assignee = cout.assignments[0].assignee;
  cout.clear();
  EXPECT_FALSE(c.on_outcome({1, assignee, false, false, true}, 0.0, cout));
  EXPECT_EQ(c.counters().missed, 1u);
  EXPECT_EQ(c.entry(1)->state, TaskState::Failed);
  ASSERT_EQ(cout.results.size(), 1u);
  EXPECT_TRUE(cout.results[0].missed);
}

TEST(AgentLogic, RejectsDuplicatesForgeriesAndOutcomesFromOthers) {
  const Scenario s = default_team();
  AgentLogic agent(s, 0);
  AgentLogic::Output out;
  const Assignment mine{1, 0, test::make_task({0.3, 0.3}), true, 1};
  const Assignment theirs{2, 2, test::make_task({0.4, 0.1}), true, 2};
  agent.on_assignment(mine, out);
  ASSERT_EQ(out.to_execute.size(), 1u);
  // The decision in force delivered again (a coordinator taking over republishes them): nothing
  // happens, it is not executed twice, and it is no fault of the sender's.
  EXPECT_FALSE(agent.on_assignment(mine, out));
  EXPECT_EQ(out.to_execute.size(), 1u);
  agent.on_assignment(theirs, out);
  EXPECT_EQ(agent.on_outcome({2, 3, true}, out), Rejection::NotAssignee);
  EXPECT_EQ(agent.on_outcome({1, 0, false}, out), Rejection::NotAssignee);  // forged, in my name
  EXPECT_FALSE(agent.on_outcome({2, 2, true}, out));
  EXPECT_EQ(agent.on_outcome({2, 2, true}, out), Rejection::Duplicate);
  agent.complete(1, true, out);
  EXPECT_EQ(agent.executed(), 1u);
  EXPECT_EQ(agent.load(), 0u);
  EXPECT_EQ(agent.rejected_total(), 3u);
}

TEST(AgentLogic, AnswersAnAnnouncementOnlyOnceItHasSeenTheOutcomesAskedFor) {
  const Scenario s = default_team();
  AgentLogic agent(s, 1);
  AgentLogic::Output out;
  agent.on_announcement({9, test::make_task({0.2, 0.2}), 0.2, 0.0, 1, true}, out);
  EXPECT_TRUE(out.preferences.empty());
  agent.on_assignment({8, 2, test::make_task({0.1, 0.1}), true, 1}, out);
  agent.on_outcome({8, 2, true}, out);
  ASSERT_EQ(out.preferences.size(), 1u);
  EXPECT_EQ(out.preferences[0].task_id, 9u);
  EXPECT_EQ(out.preferences[0].belief_version, 1u);
  EXPECT_EQ(out.preferences[0].expected_rewards.size(), s.agents.size());
}

TEST(TeamLogic, NegotiatedDisagreementsEndInOneDecisionEach) {
  const Scenario s = config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                                           "/config/scenarios/negotiation.yaml");
  ASSERT_TRUE(s.team.negotiation.enabled);
  test::InMemoryTeam team(s, s.seed);
  team.run();
  const auto& c = team.coordinator.counters();
  EXPECT_EQ(c.tasks_completed, static_cast<std::uint64_t>(s.tasks_per_run));
  EXPECT_GT(c.disagreements, 0u) << "natural and artificial trust should disagree on some tasks";
  EXPECT_EQ(c.negotiations, c.disagreements);
  EXPECT_EQ(c.negotiated_agreements + c.fallbacks, c.negotiations);
  ASSERT_EQ(team.transcripts.size(), c.negotiations);
  std::uint64_t rounds = 0;
  for (const auto& t : team.transcripts) {
    ASSERT_TRUE(t.result);
    EXPECT_LE(t.result->rounds, s.team.negotiation.max_rounds);
    rounds += static_cast<std::uint64_t>(t.result->rounds);
    EXPECT_EQ(team.coordinator.entry(t.task_id)->assignee, t.result->assignee);
    EXPECT_EQ(team.coordinator.entry(t.task_id)->negotiation_rounds, t.result->rounds);
  }
  EXPECT_EQ(rounds, c.negotiation_rounds);
  // Deterministic: the same seed negotiates the same way.
  test::InMemoryTeam again(s, s.seed);
  again.run();
  ASSERT_EQ(again.decisions.size(), team.decisions.size());
  for (std::size_t i = 0; i < team.decisions.size(); ++i) {
    EXPECT_EQ(again.decisions[i].assignee, team.decisions[i].assignee);
  }
}

TEST(TeamLogic, AnAgentThatDoesNotObserveAPeerKeepsItsPrior) {
  Scenario s = default_team();
  s.tasks_per_run = 60;
  const AgentIndex bob = s.agent_index("bob"), alice = s.agent_index("alice");
  s.agents[bob].observes = std::vector<std::string>{"arm", "rover"};
  test::InMemoryTeam team(s, 2);
  team.run();
  const auto& bobs = team.agents[bob].beliefs();
  EXPECT_EQ(bobs.model(alice).observations(), 0);
  EXPECT_EQ(bobs.model(alice).bounds().lower, s.agents[alice].belief.lower);
  EXPECT_GT(bobs.model(s.agent_index("arm")).observations(), 0);
  EXPECT_EQ(bobs.version(), team.agents[alice].beliefs().version());  // processed all the same
}

TEST(TeamLogic, ALostAgentsTaskIsReallocatedAfterTheGraceAndItsLateOutcomeIsRefused) {
  Scenario s = default_team();
  s.team.reallocation_grace = 1.0;
  Coordination c(s);
  Coordination::Output out;
  const AgentIndex first = decide_task_one(c, s, out);

  c.on_agent_lost(first, 10.0, out);
  c.on_tick(10.5, out);
  EXPECT_TRUE(out.assignments.empty()) << "reallocated before the grace period ran out";
  c.on_tick(11.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  const Assignment again = out.assignments[0];
  EXPECT_EQ(again.task_id, 1u);
  EXPECT_NE(again.assignee, first);
  EXPECT_EQ(again.sequence_number, 2u);
  EXPECT_EQ(c.counters().reallocations, 1u);
  ASSERT_EQ(c.faults().size(), 1u);
  EXPECT_DOUBLE_EQ(*c.faults()[0].reallocated_at - c.faults()[0].lost_at, 1.0);

  // The lost agent's late outcome does not count; the new assignee's does, once.
  EXPECT_EQ(c.on_outcome({1, first, true}, 11.5, out), Rejection::NotAssignee);
  EXPECT_FALSE(c.on_outcome({1, again.assignee, false}, 11.6, out));
  EXPECT_EQ(c.on_outcome({1, again.assignee, true}, 11.7, out), Rejection::Duplicate);
  EXPECT_EQ(c.counters().tasks_completed, 1u);
  EXPECT_EQ(c.entry(1)->state, TaskState::Failed);

  // While it is lost, the agent is not given new tasks.
  out.clear();
  for (std::uint64_t t = 2; t < 12; ++t) {
    c.on_task(TaskRequest{t, test::make_task({0.1 * static_cast<double>(t % 10), 0.5})}, 12.0, out);
    for (const auto& a : out.assignments) {
      EXPECT_NE(a.assignee, first) << "task " << a.task_id;
      c.on_outcome({a.task_id, a.assignee, true}, 12.0, out);
    }
    out.clear();
  }
}

TEST(TeamLogic, AnAgentTakesAReallocationOfItsPeersTaskAndForgetsOneTakenFromIt) {
  const Scenario s = default_team();
  const AgentIndex arm = s.agent_index("arm"), rover = s.agent_index("rover");
  AgentLogic agent(s, arm);
  AgentLogic::Output out;
  agent.on_assignment({7, rover, test::make_task({0.4, 0.4}), true, 1}, out);
  EXPECT_TRUE(out.to_execute.empty());
  agent.on_assignment({7, arm, test::make_task({0.4, 0.4}), false, 2}, out);
  ASSERT_EQ(out.to_execute.size(), 1u);
  EXPECT_EQ(agent.load(), 1u);
  EXPECT_FALSE(
      agent.on_assignment({7, arm, test::make_task({0.4, 0.4}), false, 2}, out));  // again: no-op
  EXPECT_EQ(out.to_execute.size(), 1u);
  // An older decision (a replay of the superseded one) is refused.
  EXPECT_EQ(agent.on_assignment({7, rover, test::make_task({0.4, 0.4}), true, 1}, out),
            Rejection::Duplicate);
  // The old assignee's outcome no longer counts.
  EXPECT_EQ(agent.on_outcome({7, rover, true}, out), Rejection::NotAssignee);
  // Taken away again while in hand: it is not ours to finish.
  agent.on_assignment({7, rover, test::make_task({0.4, 0.4}), false, 3}, out);
  EXPECT_FALSE(agent.holds(7));
  EXPECT_EQ(agent.load(), 0u);
}

// The ledger's results: how an agent that was down (or joined late) learns what it missed.
TEST(AgentLogic, LearnsFromAResultWhatItMissedAndIgnoresWhatItKnows) {
  const Scenario s = default_team();
  const AgentIndex arm = s.agent_index("arm"), bob = s.agent_index("bob");
  const Assignment decision{5, bob, test::make_task({0.6, 0.3}), true, 9};
  // One agent hears the decision and the outcome; the other only the ledger's result.
  AgentLogic heard(s, arm), missed(s, arm);
  AgentLogic::Output out;
  heard.on_assignment(decision, out);
  EXPECT_FALSE(heard.on_outcome({5, bob, false}, out));
  out = {};
  EXPECT_FALSE(missed.on_result({decision, false}, out));
  EXPECT_EQ(missed.beliefs().version(), heard.beliefs().version());
  EXPECT_EQ(missed.snapshot().beliefs[bob].lower, heard.snapshot().beliefs[bob].lower);
  EXPECT_EQ(missed.snapshot().beliefs[bob].upper, heard.snapshot().beliefs[bob].upper);
  ASSERT_EQ(out.accepted.size(), 1u) << "the decision taken from the result is journaled";
  ASSERT_EQ(out.learned.size(), 1u);
  // Results repeat outcomes: neither order is a fault, and nothing is learned twice.
  EXPECT_FALSE(heard.on_result({decision, false}, out));
  EXPECT_FALSE(missed.on_outcome({5, bob, false}, out));
  EXPECT_EQ(missed.beliefs().version(), 1u);
  EXPECT_EQ(heard.beliefs().version(), 1u);
  EXPECT_EQ(missed.on_outcome({5, bob, false}, out), Rejection::Duplicate)
      << "a second replay is one";
  EXPECT_EQ(heard.rejected_total(), 0u);
  // A result for a task of its own that it still holds: final in the ledger, not in hand any more.
  AgentLogic self(s, arm);
  const Assignment mine{6, arm, test::make_task({0.2, 0.2}), true, 10};
  self.on_assignment(mine, out);
  EXPECT_EQ(self.load(), 1u);
  EXPECT_FALSE(self.on_result({mine, true}, out));
  EXPECT_EQ(self.load(), 0u);
  EXPECT_FALSE(self.holds(6));
  // An older decision's result than the one held is stale.
  AgentLogic later(s, arm);
  later.on_assignment({7, bob, test::make_task({0.5, 0.5}), false, 12}, out);
  EXPECT_EQ(later.on_result({{7, arm, test::make_task({0.5, 0.5}), true, 11}, true}, out),
            Rejection::Stale);
}

TEST(Coordination, PublishesEveryFinalStateOnceAsAResult) {
  const Scenario s = default_team();
  test::InMemoryTeam team(s, s.seed);
  // A whole team with results on the wire (agents hear each after the outcome it repeats): one
  // result per task, matching the ledger.
  team.run();
  EXPECT_EQ(team.results.size(), static_cast<std::size_t>(s.tasks_per_run));
  std::set<std::uint64_t> seen;
  for (const auto& r : team.results) {
    EXPECT_TRUE(seen.insert(r.decision.task_id).second)
        << "task " << r.decision.task_id << " twice";
    const LedgerEntry* e = team.coordinator.entry(r.decision.task_id);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->assignee, r.decision.assignee);
    EXPECT_EQ(e->state, r.success ? TaskState::Succeeded : TaskState::Failed);
  }
  Coordination c(s);
  Coordination::Output out;
  for (AgentIndex a = 0; a < s.agents.size(); ++a) c.on_snapshot(c.beliefs()[a], 0.0, out);
  c.on_task(TaskRequest{1, test::make_task({0.5, 0.5})}, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  const Assignment d = out.assignments[0];
  out.clear();
  c.on_outcome({1, d.assignee, true}, 0.1, out);
  ASSERT_EQ(out.results.size(), 1u);
  EXPECT_EQ(out.results[0].decision.task_id, 1u);
  EXPECT_EQ(out.results[0].decision.assignee, d.assignee);
  EXPECT_EQ(out.results[0].decision.sequence_number, d.sequence_number);
  EXPECT_TRUE(out.results[0].success);
  for (const auto& agent : team.agents)
    EXPECT_EQ(agent.rejected_total(), 0u) << "a result was refused";
}

// A link cut: the agent's status stops, its loss is declared, then the same incarnation speaks
// again. It is back (a candidate, waited for) — and its fault records when.
TEST(TeamLogic, AnAgentCutOffAndHeardAgainWithTheSameIncarnationIsBack) {
  const Scenario s = default_team();
  Coordination c(s);
  Coordination::Output out;
  const AgentIndex arm = s.agent_index("arm");
  c.on_agent_status(AgentStatus{arm, 7, 0, 0, 0, 0}, 0.0, out);
  c.on_agent_lost(arm, 3.0, out);
  EXPECT_TRUE(c.lost(arm));
  c.on_agent_status(AgentStatus{arm, 7, 0, 0, 0, 0}, 13.0, out);
  EXPECT_FALSE(c.lost(arm));
  ASSERT_EQ(c.faults().size(), 1u);
  ASSERT_TRUE(c.faults()[0].back_at.has_value());
  EXPECT_DOUBLE_EQ(*c.faults()[0].back_at, 13.0);
}

// An agent whose status is unchanged renews its lease by liveliness assertions only: its lease
// renewed after a loss is enough to be back, without a new status sample.
TEST(TeamLogic, AnAgentWhoseLeaseIsRenewedAfterItsLossIsBack) {
  const Scenario s = default_team();
  Coordination c(s);
  Coordination::Output out;
  const AgentIndex arm = s.agent_index("arm");
  EXPECT_FALSE(c.on_agent_back(arm, 0.5, out)) << "never lost: nothing to be back from";
  c.on_agent_status(AgentStatus{arm, 7, 0, 0, 0, 0}, 0.0, out);
  c.on_agent_lost(arm, 3.0, out);
  ASSERT_TRUE(c.lost(arm));
  EXPECT_TRUE(c.on_agent_back(arm, 12.5, out));
  EXPECT_FALSE(c.lost(arm));
  ASSERT_EQ(c.faults().size(), 1u);
  ASSERT_TRUE(c.faults()[0].back_at.has_value());
  EXPECT_DOUBLE_EQ(*c.faults()[0].back_at, 12.5);
  EXPECT_FALSE(c.on_agent_back(arm, 13.0, out)) << "back once";
}

// A decision that had no outcome for 2 s is published again (same sequence number: an agent that
// holds it ignores it), unless its assignee is lost (then it is reallocated after the grace).
TEST(Coordination, PublishesAnUnfinishedDecisionAgainAfterTwoSeconds) {
  const Scenario s = default_team();
  Coordination c(s);
  Coordination::Output out;
  for (AgentIndex a = 0; a < s.agents.size(); ++a) c.on_snapshot(c.beliefs()[a], 0.0, out);
  c.on_task(TaskRequest{1, test::make_task({0.5, 0.5})}, 0.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  const Assignment d = out.assignments[0];
  out.clear();
  c.on_tick(1.9, out);
  EXPECT_TRUE(out.assignments.empty());
  c.on_tick(2.0, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_EQ(out.assignments[0].sequence_number, d.sequence_number);
  EXPECT_EQ(out.assignments[0].assignee, d.assignee);
  out.clear();
  c.on_tick(3.0, out);
  EXPECT_TRUE(out.assignments.empty()) << "again only 2 s after the last time";
  c.on_agent_lost(d.assignee, 3.5, out);
  out.clear();
  c.on_tick(3.5 + 0.9 * s.team.reallocation_grace, out);
  EXPECT_TRUE(out.assignments.empty()) << "a lost agent's decision is not repeated";
}

// The coordinator publishes an unfinished decision again every 2 s: when the assignee finished
// it already, the ledger never got the outcome (its reader was not matched when it was sent).
TEST(AgentLogic, PublishesItsOutcomeAgainWhenItsFinishedDecisionComesAgain) {
  const Scenario s = default_team();
  const AgentIndex arm = s.agent_index("arm"), bob = s.agent_index("bob");
  AgentLogic agent(s, arm);
  AgentLogic::Output out;
  const Assignment mine{1, arm, test::make_task({0.3, 0.3}), true, 1};
  const Assignment theirs{2, bob, test::make_task({0.4, 0.1}), true, 2};
  agent.on_assignment(mine, out);
  agent.on_assignment(theirs, out);
  out = {};
  EXPECT_FALSE(agent.on_assignment(mine, out));  // still in hand: nothing to say yet
  EXPECT_TRUE(out.to_republish.empty());
  EXPECT_TRUE(out.to_execute.empty());
  agent.complete(1, false, out);
  out = {};
  EXPECT_FALSE(agent.on_assignment(mine, out));
  ASSERT_EQ(out.to_republish.size(), 1u);
  EXPECT_EQ(out.to_republish[0].task_id, 1u);
  EXPECT_EQ(out.to_republish[0].agent, arm);
  EXPECT_FALSE(out.to_republish[0].success);
  EXPECT_TRUE(out.to_execute.empty()) << "not executed twice";
  out = {};
  agent.on_outcome({2, bob, true}, out);
  EXPECT_FALSE(agent.on_assignment(theirs, out));  // a peer's: not ours to answer
  EXPECT_TRUE(out.to_republish.empty());
  EXPECT_FALSE(agent.on_result({mine, false}, out));  // confirmed by the ledger: nothing more
  out = {};
  EXPECT_FALSE(agent.on_assignment(mine, out));
  EXPECT_TRUE(out.to_republish.empty());
  EXPECT_EQ(agent.rejected_total(), 0u);
}

// The coordinator sends each decision to its assignee directly, then broadcasts it: the agent
// acts on the first copy, and the second is no news (not a coordinator asking again).
TEST(AgentLogic, ActsOnADirectDecisionOnceAndTakesItsBroadcastAsTheSameNews) {
  const Scenario s = default_team();
  const AgentIndex arm = s.agent_index("arm"), bob = s.agent_index("bob");
  AgentLogic agent(s, arm);
  AgentLogic::Output out;
  const Assignment mine{1, arm, test::make_task({0.3, 0.3}), true, 1};
  EXPECT_FALSE(agent.on_direct_assignment(mine, out));
  ASSERT_EQ(out.to_execute.size(), 1u);
  EXPECT_EQ(out.to_execute[0].task_id, 1u);
  EXPECT_EQ(agent.load(), 1u);
  agent.complete(1, true, out);  // executed before the broadcast copy came
  out = {};
  EXPECT_FALSE(agent.on_assignment(mine, out));
  EXPECT_TRUE(out.to_execute.empty()) << "not executed twice";
  EXPECT_TRUE(out.to_republish.empty()) << "the broadcast of a direct decision is not a repeat";
  EXPECT_TRUE(out.accepted.empty());
  // From now on a copy is a coordinator asking again: the outcome is said again.
  EXPECT_FALSE(agent.on_assignment(mine, out));
  EXPECT_EQ(out.to_republish.size(), 1u);
  out = {};
  // The broadcast first, then the direct copy: the direct copy is no news either.
  const Assignment next{2, arm, test::make_task({0.2, 0.6}), true, 2};
  EXPECT_FALSE(agent.on_assignment(next, out));
  EXPECT_EQ(out.to_execute.size(), 1u);
  out = {};
  EXPECT_FALSE(agent.on_direct_assignment(next, out));
  EXPECT_TRUE(out.to_execute.empty());
  EXPECT_TRUE(out.accepted.empty());
  EXPECT_EQ(agent.load(), 1u);
  agent.complete(2, false, out);
  out = {};
  EXPECT_FALSE(agent.on_direct_assignment(next, out));
  EXPECT_TRUE(out.to_republish.empty()) << "a direct copy never republishes";
  EXPECT_EQ(agent.rejected_total(), 0u);
  // A decision for bob sent to arm directly is forged or misrouted: refused, and nothing known.
  EXPECT_EQ(agent.on_direct_assignment({3, bob, test::make_task({0.1, 0.1}), true, 3}, out),
            Rejection::NotAssignee);
  EXPECT_TRUE(out.accepted.empty());
  EXPECT_EQ(agent.rejected_total(), 1u);
}

// With an agent lost, the live agents may all prefer it: no live agent disagrees, so the
// negotiation has no parties and ends in the fallback before its first round. The lost agent is
// no candidate there either (it was, once: a task given to an agent cut off, executed by it after
// the link came back and by the agent it was reallocated to).
TEST(TeamLogic, ATaskEveryLiveAgentWouldGiveALostAgentGoesToALiveOne) {
  Scenario s =
      config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml");
  s.team.negotiation.enabled = true;
  Coordination c(s);
  Coordination::Output out;
  for (AgentIndex a = 0; a < s.agents.size(); ++a) c.on_snapshot(c.beliefs()[a], 0.0, out);
  const AgentIndex arm = s.agent_index("arm");
  c.on_agent_lost(arm, 1.0, out);
  out.clear();
  // Tasks around arm's capabilities, which every live agent would give it.
  std::uint64_t fallbacks_before = c.counters().fallbacks;
  for (std::uint64_t t = 1; t <= 20; ++t) {
    const double x = 0.05 * static_cast<double>(t % 10);
    const double now = 10.0 * static_cast<double>(t);  // past any wait for beliefs
    c.on_task(TaskRequest{t, test::make_task({0.45 + x * 0.3, 0.2 + x * 0.2})}, now, out);
    c.on_tick(now + 5.0, out);
    for (const auto& a : out.assignments) {
      EXPECT_NE(a.assignee, arm) << "task " << a.task_id;
      c.on_outcome({a.task_id, a.assignee, true}, now + 5.0, out);
    }
    out.clear();
  }
  EXPECT_EQ(c.counters().tasks_completed, 20u);
  EXPECT_GT(c.counters().fallbacks, fallbacks_before)
      << "no task was one every live agent would give arm";
}

// A person may refuse a task: it goes to someone else, never back to a refuser, and a task every
// live agent refused fails.
TEST(Coordination, ARefusedTaskGoesToAnotherAgentAndIsCountedAsARefusal) {
  const Scenario s = default_team();
  Coordination c(s);
  Coordination::Output out;
  const AgentIndex first = decide_task_one(c, s, out);
  EXPECT_FALSE(c.on_outcome({1, first, false, true}, 1.0, out));
  ASSERT_EQ(out.assignments.size(), 1u);
  const Assignment again = out.assignments[0];
  EXPECT_NE(again.assignee, first);
  EXPECT_GT(again.sequence_number, 1u);
  EXPECT_EQ(c.counters().refusals, 1u);
  EXPECT_EQ(c.counters().reallocations, 0u);
  EXPECT_EQ(c.counters().tasks_completed, 0u);
  // The refuser's word again is not news; its outcome no longer counts.
  EXPECT_EQ(c.on_outcome({1, first, false, true}, 1.1, out), Rejection::NotAssignee);
  // Every other agent refuses in turn: nobody is offered it twice, then it fails.
  std::set<AgentIndex> offered{first, again.assignee};
  AgentIndex holder = again.assignee;
  for (std::size_t k = 2; k < s.agents.size(); ++k) {
    out.clear();
    EXPECT_FALSE(c.on_outcome({1, holder, false, true}, 2.0, out));
    ASSERT_EQ(out.assignments.size(), 1u);
    holder = out.assignments[0].assignee;
    EXPECT_TRUE(offered.insert(holder).second) << "offered twice to agent " << holder;
  }
  out.clear();
  EXPECT_FALSE(c.on_outcome({1, holder, false, true}, 3.0, out));
  EXPECT_TRUE(out.assignments.empty());
  EXPECT_EQ(c.entry(1)->state, TaskState::Failed);
  EXPECT_EQ(c.counters().refusals, s.agents.size());
  ASSERT_EQ(out.results.size(), 1u);
  EXPECT_FALSE(out.results[0].success);
}

TEST(AgentLogic, ARefusedTaskIsNotHeldAndItsRefusalIsSaidAgainWhenTheDecisionComesAgain) {
  const Scenario s = default_team();
  const AgentIndex alice = s.agent_index("alice"), arm = s.agent_index("arm");
  AgentLogic agent(s, alice);
  AgentLogic::Output out;
  const Vector task = test::make_task({0.4, 0.4});
  agent.on_assignment({5, alice, task, true, 1}, out);
  ASSERT_EQ(out.to_execute.size(), 1u);
  EXPECT_EQ(agent.load(), 1u);
  const Outcome refusal = agent.refuse(5);
  EXPECT_TRUE(refusal.refused);
  EXPECT_FALSE(agent.holds(5));
  EXPECT_EQ(agent.load(), 0u);
  EXPECT_EQ(agent.executed(), 0u);
  // A coordinator that restarted hands out the same decision: the refusal again.
  out.clear();
  agent.on_assignment({5, alice, task, true, 1}, out);
  ASSERT_EQ(out.to_republish.size(), 1u);
  EXPECT_TRUE(out.to_republish[0].refused);
  // Given to arm, then back to alice (nobody else could take it): executed after all.
  out.clear();
  agent.on_assignment({5, arm, task, false, 2}, out);
  EXPECT_EQ(agent.load(), 0u);
  agent.on_assignment({5, alice, task, false, 3}, out);
  ASSERT_EQ(out.to_execute.size(), 1u);
  EXPECT_TRUE(agent.holds(5));
  EXPECT_EQ(agent.load(), 1u);
}
