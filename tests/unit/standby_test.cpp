// The hot-standby coordinator in memory: a primary and a standby Coordination hear the same
// traffic (the standby also the primary's decisions); the primary dies at a chosen moment and the
// standby takes over. Every task must end in exactly one final state, and no agent may execute a
// task twice — whatever the primary was doing when it died.
#include "builders.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/simulation.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <variant>

using namespace trustalloc;

namespace {

Scenario team(bool negotiate) {
  Scenario s =
      config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) + "/config/scenarios/default.yaml");
  s.team.negotiation.enabled = negotiate;
  s.tasks_per_run = 120;
  return s;
}

/// What the test does to the primary at the moment it dies.
struct Death {
  std::uint64_t after_decisions = 40;  ///< dies once it has published this many decisions
  bool in_negotiation = false;         ///< ... or at the first round of a negotiation after that
  bool last_decision_misses_standby = false;  ///< its last decision reached the agents only
  int detection_delay = 0;  ///< messages delivered between its death and the standby's take-over
  /// Instead of a standby taking over, the primary restarts from its saved ledger (the standby
  /// object is the restarted coordinator, fed nothing before); what arrives meanwhile is lost.
  bool restart = false;
};

struct FailoverRun {
  std::uint64_t executed = 0;  ///< tasks executed by the agents, in all
  std::uint64_t decisions_before = 0;
  bool negotiating_at_death = false;
};

using Message = std::variant<TaskRequest, TaskAnnouncement, Preference, Assignment, Outcome,
                             BeliefSnapshot, negotiation::Call, negotiation::Reply, TaskResult>;

/// Runs the team to the end; the primary dies as `death` says, the standby takes over at once.
FailoverRun run(const Scenario& s, Coordination& standby, const Death& death) {
  Coordination primary(s);
  std::vector<AgentLogic> agents;
  for (AgentIndex a = 0; a < s.agents.size(); ++a) agents.emplace_back(s, a);
  // Each message carries whether it came from the primary (dropped for everyone once it died,
  // except what was on the wire already).
  std::deque<Message> wire;
  for (auto& agent : agents) wire.push_back(agent.snapshot());
  TaskGenerator generator = s.tasks;
  Rng rng(task_stream_seed(s.seed, 0));
  for (int t = 0; t < s.tasks_per_run; ++t)
    wire.push_back(TaskRequest{static_cast<std::uint64_t>(t), generator.next(rng)});

  bool primary_alive = true;
  FailoverRun result;
  std::optional<std::uint64_t> hidden;  // the decision the standby never heard
  const double now = 0;
  auto coordinator_out = [&](Coordination::Output& out) {
    for (const auto& a : out.announcements) wire.push_back(a);
    for (const auto& a : out.assignments) wire.push_back(a);
    for (const auto& c : out.calls) wire.push_back(c);
    for (const auto& r : out.results) wire.push_back(r);
    out.clear();
  };
  auto agent_out = [&](AgentLogic& agent, AgentLogic::Output& out) {
    for (const auto& p : out.preferences) wire.push_back(p);
    for (const auto& r : out.replies) wire.push_back(r);
    for (const auto& task : out.to_execute) {
      const double p =
          s.outcome.success_probability(s.agents[agent.self()].capabilities, task.requirements);
      AgentLogic::Output after;
      wire.push_back(
          agent.complete(task.task_id, outcome_draw(s.seed, 0, task.task_id) <= p, after));
      for (const auto& pref : after.preferences) wire.push_back(pref);
      out.beliefs_changed = out.beliefs_changed || after.beliefs_changed;
    }
    if (out.beliefs_changed) wire.push_back(agent.snapshot());
  };
  int until_take_over = -1;
  std::vector<LedgerRecord> saved;  // the primary's ledger on disk when it died
  bool restored = false;
  auto take_over = [&] {
    Coordination::Output out;
    if (death.restart) {
      restored = true;
      standby.restore(saved, now, out);
      // TRANSIENT_LOCAL: the task source's requests and every agent's latest beliefs come again.
      TaskGenerator again = s.tasks;
      Rng again_rng(task_stream_seed(s.seed, 0));
      std::vector<Message> history;
      for (int t = 0; t < s.tasks_per_run; ++t)
        history.push_back(TaskRequest{static_cast<std::uint64_t>(t), again.next(again_rng)});
      for (auto& agent : agents) history.push_back(agent.snapshot());
      wire.insert(wire.begin(), history.begin(), history.end());
      // The agents see a new incarnation and say again what the ledger has not confirmed.
      for (auto& agent : agents) {
        for (const auto& o : agent.unconfirmed()) wire.push_back(o);
      }
    } else {
      standby.take_over(now, out);
    }
    coordinator_out(out);
  };
  auto die = [&] {
    primary_alive = false;
    saved = primary.records(primary.order());
    until_take_over = death.detection_delay;
    if (until_take_over == 0) take_over();
  };

  while (!wire.empty() || until_take_over > 0) {
    if (until_take_over > 0 && (--until_take_over == 0 || wire.empty())) {
      until_take_over = 0;
      take_over();
    }
    if (wire.empty()) continue;
    Message m = wire.front();
    wire.pop_front();
    const auto* decision = std::get_if<Assignment>(&m);
    Coordination::Output out;
    // The coordinators.
    if (primary_alive) {
      if (auto* t = std::get_if<TaskRequest>(&m)) primary.on_task(*t, now, out);
      if (auto* b = std::get_if<BeliefSnapshot>(&m)) primary.on_snapshot(*b, now, out);
      if (auto* p = std::get_if<Preference>(&m)) primary.on_preference(*p, now, out);
      if (auto* o = std::get_if<Outcome>(&m)) primary.on_outcome(*o, now, out);
      if (auto* r = std::get_if<negotiation::Reply>(&m)) primary.on_negotiation_reply(*r, now, out);
    }
    if (!death.restart || restored) {
      Coordination::Output ignored;  // a standby sends nothing; once active, it is `out`
      Coordination::Output& o = standby.role() == Coordination::Role::Active ? out : ignored;
      if (auto* t = std::get_if<TaskRequest>(&m)) standby.on_task(*t, now, o);
      if (auto* b = std::get_if<BeliefSnapshot>(&m)) standby.on_snapshot(*b, now, o);
      if (auto* p = std::get_if<Preference>(&m)) standby.on_preference(*p, now, o);
      if (auto* x = std::get_if<Outcome>(&m)) standby.on_outcome(*x, now, o);
      if (auto* r = std::get_if<negotiation::Reply>(&m)) standby.on_negotiation_reply(*r, now, o);
      if (decision && standby.role() == Coordination::Role::Standby &&
          decision->task_id != hidden) {
        standby.on_decision(*decision, now);
      }
      EXPECT_TRUE(ignored.assignments.empty() && ignored.announcements.empty() &&
                  ignored.calls.empty())
          << "a standby published";
    }
    // The agents.
    for (auto& agent : agents) {
      AgentLogic::Output a;
      if (auto* x = std::get_if<TaskAnnouncement>(&m)) agent.on_announcement(*x, a);
      if (decision) agent.on_assignment(*decision, a);
      if (auto* o = std::get_if<Outcome>(&m); o && o->agent != agent.self())
        agent.on_outcome(*o, a);
      if (auto* c = std::get_if<negotiation::Call>(&m)) agent.on_negotiation_call(*c, a);
      if (auto* x = std::get_if<TaskResult>(&m)) agent.on_result(*x, a);
      agent_out(agent, a);
    }
    // What the primary said in answer, and whether it dies now.
    if (primary_alive) {
      std::uint64_t decided = 0;
      for (std::uint64_t id : primary.order()) {
        const auto st = primary.entry(id)->state;
        if (st != TaskState::Queued && st != TaskState::Deciding) ++decided;
      }
      const bool due = decided >= death.after_decisions;
      if (due && death.last_decision_misses_standby && !out.assignments.empty()) {
        hidden = out.assignments.back().task_id;
        coordinator_out(out);
        result.decisions_before = decided;
        die();
        continue;
      }
      if (due && death.in_negotiation && !out.calls.empty()) {
        result.decisions_before = decided;
        die();  // its round-1 call never goes out
        result.negotiating_at_death = true;
        continue;
      }
      if (due && !death.in_negotiation && !death.last_decision_misses_standby) {
        coordinator_out(out);
        result.decisions_before = decided;
        die();
        continue;
      }
    }
    coordinator_out(out);
  }
  for (const auto& agent : agents) result.executed += agent.executed();
  return result;
}

void expect_every_task_final_once(const Scenario& s, const Coordination& c, const FailoverRun& r) {
  EXPECT_EQ(c.counters().tasks_published, static_cast<std::uint64_t>(s.tasks_per_run));
  EXPECT_EQ(c.counters().tasks_completed, static_cast<std::uint64_t>(s.tasks_per_run));
  EXPECT_EQ(c.unfinished(), 0u);
  EXPECT_EQ(r.executed, static_cast<std::uint64_t>(s.tasks_per_run))
      << "a task was executed twice, or never";
  for (std::uint64_t id : c.order()) {
    const auto st = c.entry(id)->state;
    EXPECT_TRUE(st == TaskState::Succeeded || st == TaskState::Failed) << "task " << id;
  }
}

TEST(Standby, TakesOverBetweenDecisionsAndFinishesEveryTaskOnce) {
  const Scenario s = team(false);
  Coordination standby(s, Coordination::Role::Standby);
  const FailoverRun r = run(s, standby, Death{40});
  EXPECT_GE(r.decisions_before, 40u);
  EXPECT_EQ(standby.role(), Coordination::Role::Active);
  expect_every_task_final_once(s, standby, r);
}

TEST(Standby, RestartsANegotiationThatWasUnderWayWhenThePrimaryDied) {
  const Scenario s = team(true);
  Coordination standby(s, Coordination::Role::Standby);
  const FailoverRun r = run(s, standby, Death{20, true});
  ASSERT_TRUE(r.negotiating_at_death) << "the primary never negotiated after 20 decisions";
  EXPECT_GT(standby.counters().negotiations, 0u)
      << "the standby did not negotiate the open task afresh";
  expect_every_task_final_once(s, standby, r);
}

// The primary published a decision that reached the agents but not the standby, and died; the
// assignee executed it and its outcome reached the standby before the standby noticed the death.
TEST(Standby, ADecisionThatReachedOnlyTheAgentsIsKeptNotMadeTwice) {
  const Scenario s = team(false);
  for (int delay : {0, 3, 12}) {
    Coordination standby(s, Coordination::Role::Standby);
    const FailoverRun r = run(s, standby, Death{30, false, true, delay});
    expect_every_task_final_once(s, standby, r);
  }
}

TEST(Standby, SendsNothingAndRefusesNothingWhileTheActiveCoordinatorDecides) {
  Scenario s = team(false);
  s.team.replicate_beliefs = false;  // decides from the agents' published beliefs
  Coordination standby(s, Coordination::Role::Standby);
  Coordination::Output out;
  for (AgentIndex a = 0; a < s.agents.size(); ++a)
    standby.on_snapshot(standby.beliefs()[a], 0.0, out);
  // A decision may reach it before the task's request, and an outcome before its decision.
  EXPECT_FALSE(standby.on_outcome({7, 2, true}, 0.0, out));
  EXPECT_FALSE(standby.on_decision({7, 2, test::make_task({0.5, 0.5}), true, 3}, 0.0));
  EXPECT_FALSE(standby.on_task(TaskRequest{7, test::make_task({0.5, 0.5})}, 0.0, out));
  EXPECT_EQ(standby.entry(7)->state, TaskState::Succeeded);
  EXPECT_FALSE(standby.on_task(TaskRequest{8, test::make_task({0.2, 0.5})}, 0.0, out));
  EXPECT_FALSE(standby.on_preference(Preference{8, 0, 1, {0, 0, 0, 0}, 0}, 0.0, out));
  standby.on_tick(100.0, out);
  EXPECT_TRUE(out.assignments.empty() && out.announcements.empty() && out.calls.empty());
  std::uint64_t rejected = 0;
  for (auto n : standby.counters().rejected) rejected += n;
  EXPECT_EQ(rejected, 0u);
  // Taking over, it decides the undecided task (the default team predicts preferences from
  // beliefs; the agents' beliefs predate task 7's outcome, so at the decision timeout), numbering
  // its decisions past any its predecessor may have made unheard.
  standby.take_over(100.0, out);
  standby.on_tick(100.0 + s.team.decision_timeout, out);
  ASSERT_EQ(out.assignments.size(), 1u);
  EXPECT_EQ(out.assignments[0].task_id, 8u);
  EXPECT_GT(out.assignments[0].sequence_number, 1'000'000u);
  EXPECT_EQ(standby.on_decision({9, 1, test::make_task({0.5, 0.5}), true, 4}, 100.0),
            Rejection::Stale);
}

}  // namespace

namespace {

// A standby that heard nothing of some tasks (it was restarting) catches up from the results.
TEST(Standby, CatchesUpFromTheResultsOfTasksItNeverHeard) {
  const Scenario s = team(false);
  Coordination standby(s, Coordination::Role::Standby);
  const Assignment d{3, 1, test::make_task({0.4, 0.6}), true, 17};
  EXPECT_FALSE(standby.on_result({d, true}, 0.0));
  EXPECT_EQ(standby.entry(3)->state, TaskState::Succeeded);
  EXPECT_EQ(standby.entry(3)->assignee, 1u);
  EXPECT_EQ(standby.counters().tasks_completed, 1u);
  EXPECT_EQ(standby.unfinished(), 0u);
  // Its request and its outcome come later, or again: neither is a fault, nothing counts twice.
  Coordination::Output out;
  EXPECT_FALSE(standby.on_task(TaskRequest{3, d.requirements}, 0.0, out));
  EXPECT_FALSE(standby.on_result({d, true}, 0.0));
  EXPECT_EQ(standby.counters().tasks_completed, 1u);
  // A decision it heard, then the result.
  EXPECT_FALSE(standby.on_decision({4, 2, test::make_task({0.1, 0.1}), true, 18}, 0.0));
  EXPECT_FALSE(standby.on_result({{4, 2, test::make_task({0.1, 0.1}), true, 18}, false}, 0.0));
  EXPECT_EQ(standby.entry(4)->state, TaskState::Failed);
  EXPECT_EQ(standby.unfinished(), 0u);
  std::uint64_t rejected = 0;
  for (auto n : standby.counters().rejected) rejected += n;
  EXPECT_EQ(rejected, 0u);
  // Active coordinators do not take results from others.
  Coordination active(s);
  EXPECT_EQ(active.on_result({d, true}, 0.0), Rejection::Stale);
}

}  // namespace

namespace {

// The primary dies and comes back from its ledger on disk (no standby); outcomes sent while it was
// down are lost, and the agents publish again what its ledger has not confirmed.
TEST(Restart, ACoordinatorRestartedFromItsLedgerFinishesEveryTaskOnce) {
  for (bool negotiate : {false, true}) {
    const Scenario s = team(negotiate);
    for (int delay : {0, 5}) {
      Coordination restarted(s);
      Death death{50, false, false, delay, true};
      const FailoverRun r = run(s, restarted, death);
      expect_every_task_final_once(s, restarted, r);
      std::uint64_t rejected = 0;
      for (auto n : restarted.counters().rejected) rejected += n;
      EXPECT_LE(rejected, 4u)
          << "only outcomes said again after their result went out may be duplicates";
    }
  }
}

}  // namespace
