// An agent's durable state: what it saved restores it exactly (a temporary SQLite file).
#include "builders.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

using namespace trustalloc;

namespace {

namespace fs = std::filesystem;

Scenario team() {
  return config::load_scenario(std::string(TRUSTALLOC_SOURCE_DIR) +
                               "/config/scenarios/default.yaml");
}

fs::path fresh_db(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("trustalloc-store-" + std::to_string(getpid()) + "-" + name + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

// Feeds agent `self` a stream of assignments (every third to itself) and its peers' outcomes,
// saving every burst as the trust-agent does; executes its own tasks except the last one.
void feed(AgentLogic& agent, store::AgentStore& db, const Scenario& s, int tasks) {
  Rng rng(4);
  TaskGenerator generator = s.tasks;
  for (int t = 0; t < tasks; ++t) {
    const AgentIndex assignee = static_cast<AgentIndex>(t % 4);
    Assignment a{static_cast<std::uint64_t>(t),     assignee, generator.next(rng), true,
                 static_cast<std::uint64_t>(t + 1), 0.5 * t};
    AgentLogic::Output out;
    agent.on_assignment(a, out);
    const bool success = outcome_draw(9, 0, a.task_id) < 0.6;
    if (assignee == agent.self()) {
      if (t % 3 == 0) {
        agent.miss(a.task_id, out);  // waited past max_wait in its queue
      } else if (t + 4 < tasks) {
        agent.complete(a.task_id, success, out);  // the last one stays in hand
      }
    } else {
      agent.on_outcome({a.task_id, assignee, success}, out);
    }
    db.save(out.accepted, out.learned, full_update(agent.snapshot()));
  }
}

}  // namespace

TEST(AgentStore, ARestoredAgentHasExactlyTheBeliefsAndEvidenceItHad) {
  const Scenario s = team();
  const AgentIndex arm = s.agent_index("arm");
  const fs::path path = fresh_db("restore");
  AgentLogic before(s, arm);
  {
    store::AgentStore db(path.string(), s, arm);
    feed(before, db, s, 60);
  }
  store::AgentStore db(path.string(), s, arm);  // a new process opening the same file
  const auto saved = db.load();
  EXPECT_EQ(saved.accepted.size(), 60u);
  EXPECT_EQ(saved.learned.size(), before.beliefs().version());
  for (const auto& a : saved.accepted) EXPECT_EQ(a.arrival, 0.5 * a.task_id);
  int missed = 0;
  for (const auto& l : saved.learned) {
    missed += l.missed;
    if (l.missed) {
      EXPECT_FALSE(l.observed) << "a missed task is no evidence";
    }
  }
  EXPECT_GT(missed, 0);
  AgentLogic after(s, arm);
  AgentLogic::Output out;
  after.restore(saved.accepted, saved.learned, out);

  const BeliefSnapshot a = before.snapshot(), b = after.snapshot();
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.observations, b.observations);
  for (std::size_t p = 0; p < a.beliefs.size(); ++p) {
    for (int i = 0; i < s.dimensions; ++i) {  // bit for bit
      EXPECT_EQ(a.beliefs[p].lower[i], b.beliefs[p].lower[i]) << "peer " << p;
      EXPECT_EQ(a.beliefs[p].upper[i], b.beliefs[p].upper[i]) << "peer " << p;
    }
  }
  EXPECT_EQ(after.executed(), before.executed());
  EXPECT_EQ(after.successes(), before.successes());
  EXPECT_EQ(after.load(), before.load());
  // The task in hand at the stop comes back to be executed, and only it.
  ASSERT_EQ(out.to_execute.size(), 1u);
  EXPECT_EQ(out.to_execute[0].task_id, 58u);
  // Its own outcomes (missed tasks too) were saved but never marked published: they are offered
  // for republishing.
  EXPECT_EQ(saved.unpublished.size(), before.executed() + static_cast<std::uint64_t>(missed));
  db.mark_published(saved.unpublished);
  EXPECT_TRUE(db.load().unpublished.empty());
  // And the restored agent goes on as the original would.
  AgentLogic::Output o1, o2;
  before.on_outcome({57, 1, true}, o1);
  after.on_outcome({57, 1, true}, o2);
  EXPECT_EQ(before.snapshot().beliefs[1].upper, after.snapshot().beliefs[1].upper);
}

TEST(AgentStore, RefusesTheDatabaseOfAnotherAgent) {
  const Scenario s = team();
  const fs::path path = fresh_db("other");
  { store::AgentStore db(path.string(), s, s.agent_index("arm")); }
  try {
    store::AgentStore db(path.string(), s, s.agent_index("rover"));
    FAIL() << "rover opened arm's database";
  } catch (const store::StoreError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("for agent 'arm', not 'rover'"), std::string::npos) << what;
  }
}

#include "trustalloc/store/ledger_store.hpp"

namespace {

// The coordinator's ledger: what it saved after each burst is the ledger it restores.
TEST(LedgerStore, ARestoredCoordinatorHasTheLedgerItSaved) {
  Scenario s = team();
  s.team.negotiation.enabled = false;
  s.team.max_in_flight = 8;  // tasks without an outcome yet do not hold up the others
  const fs::path path = fresh_db("ledger");
  Coordination c(s);
  Coordination::Output out;
  {
    store::LedgerStore db(path.string(), s);
    for (AgentIndex a = 0; a < s.agents.size(); ++a) c.on_snapshot(c.beliefs()[a], 0.0, out);
    Rng rng(3);
    TaskGenerator generator = s.tasks;
    for (std::uint64_t t = 0; t < 30; ++t) {
      c.on_task(TaskRequest{t, generator.next(rng), 0.25 * static_cast<double>(t)}, 0.0, out);
      const std::vector<Assignment> decided = out.assignments;  // (outcomes decide more)
      for (const auto& a : decided) {
        if (a.task_id % 6 == 1) {  // waited past max_wait in the assignee's queue
          c.on_outcome({a.task_id, a.assignee, false, false, true}, 0.0, out);
        } else if (a.task_id % 3 != 0) {
          c.on_outcome({a.task_id, a.assignee, a.task_id % 2 == 0}, 0.0, out);
        }
      }
      out.clear();
      db.save(c.records(c.take_changed()));  // after every burst
    }
  }
  store::LedgerStore db(path.string(), s);
  const auto saved = db.load();
  ASSERT_EQ(saved.size(), 30u);
  Coordination r(s);
  r.restore(saved, 1.0, out);
  EXPECT_EQ(r.order(), c.order()) << "arrival order";
  for (std::uint64_t id : c.order()) {
    const LedgerEntry& a = *c.entry(id);
    const LedgerEntry& b = *r.entry(id);
    EXPECT_EQ(a.state, b.state) << id;
    EXPECT_EQ(a.assignee, b.assignee) << id;
    EXPECT_EQ(a.agreed, b.agreed) << id;
    EXPECT_EQ(a.sequence, b.sequence) << id;
    EXPECT_EQ(a.arrival, b.arrival) << id;
    EXPECT_EQ(a.missed, b.missed) << id;
    ASSERT_EQ(a.requirements.size(), b.requirements.size()) << id;
    for (Eigen::Index i = 0; i < a.requirements.size(); ++i)
      EXPECT_EQ(a.requirements[i], b.requirements[i]) << id;
  }
  EXPECT_EQ(r.counters().tasks_completed, c.counters().tasks_completed);
  EXPECT_EQ(r.counters().successes, c.counters().successes);
  EXPECT_GT(c.counters().missed, 0u);
  EXPECT_EQ(r.counters().missed, c.counters().missed);
  EXPECT_EQ(r.unfinished(), c.unfinished());
  EXPECT_EQ(r.assigned(), c.assigned());
  // What it publishes again: a result per final task, the decision in force per unfinished one.
  EXPECT_EQ(out.results.size(), c.counters().tasks_completed);
  std::size_t in_force = 0;
  for (std::uint64_t id : c.order()) in_force += c.entry(id)->state == TaskState::Assigned;
  ASSERT_GT(in_force, 0u);
  EXPECT_EQ(out.assignments.size(), in_force);
  // Requests of restored tasks that come again are not duplicates.
  EXPECT_FALSE(r.on_task(TaskRequest{4, c.entry(4)->requirements}, 1.0, out));
  // An agent's database is not a ledger.
  const fs::path agent_db = fresh_db("not-a-ledger");
  { store::AgentStore(agent_db.string(), s, 0); }
  EXPECT_THROW(store::LedgerStore(agent_db.string(), s), store::StoreError);
}

}  // namespace
