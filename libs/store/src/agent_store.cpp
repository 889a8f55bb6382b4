#include "trustalloc/store/agent_store.hpp"

#include "sqlite.hpp"
#include "store_common.hpp"

#include <cstdio>
#include <cstdlib>

namespace trustalloc::store {
namespace {

// The schema (docs/reliability.md). Vectors are JSON arrays of doubles printed with 17
// significant digits: they read back bit for bit.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS assignments (
  seq             INTEGER PRIMARY KEY,   -- acceptance order
  task_id         INTEGER NOT NULL UNIQUE,
  assignee        TEXT    NOT NULL,
  requirements    TEXT    NOT NULL,      -- JSON array
  agreed          INTEGER NOT NULL,
  sequence_number INTEGER NOT NULL,
  arrival         REAL    NOT NULL       -- shift minute the task arrived (a scenario with time)
);
CREATE TABLE IF NOT EXISTS outcomes (
  seq          INTEGER PRIMARY KEY,      -- processing order: replayed in this order
  task_id      INTEGER NOT NULL UNIQUE,
  assignee     TEXT    NOT NULL,
  requirements TEXT    NOT NULL,         -- JSON array
  success      INTEGER NOT NULL,
  own          INTEGER NOT NULL,         -- executed by this agent
  observed     INTEGER NOT NULL,         -- learned from (0: assignee not observed, or missed)
  missed       INTEGER NOT NULL,         -- waited past max_wait in the assignee's queue
  published    INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE IF NOT EXISTS beliefs (
  trustee      TEXT PRIMARY KEY,
  lower        TEXT    NOT NULL,         -- JSON array, one per dimension
  upper        TEXT    NOT NULL,
  observations INTEGER NOT NULL,
  version      INTEGER NOT NULL          -- outcomes processed when written
);
)sql";

}  // namespace

struct AgentStore::Impl {
  Impl(const std::string& path, const Scenario& s, AgentIndex me)
      : db(path), scenario(s), self(me) {
    db.exec(kCommonSchema);
    db.exec(kSchema);
    // A database belongs to one agent of one team: refuse to mix another's evidence in.
    check_meta(db, {{"role", "agent"},
                    {"agent", s.agents[me].id},
                    {"team", team_ids(s)},
                    {"dimensions", std::to_string(s.dimensions)},
                    {"schema", "2"}});
  }

  AgentIndex index_of(const std::string& id) const {
    const std::size_t a = scenario.agent_index(id);
    if (a == scenario.agents.size())
      throw StoreError(db.path() + ": unknown agent '" + id + "' in the state database");
    return a;
  }

  sql::Database db;
  const Scenario& scenario;
  AgentIndex self;
};

AgentStore::AgentStore(const std::string& path, const Scenario& scenario, AgentIndex self)
    : impl_(std::make_unique<Impl>(path, scenario, self)), path_(path) {}

AgentStore::~AgentStore() = default;

AgentStore::Saved AgentStore::load() const {
  Saved saved;
  sql::Statement a(impl_->db,
                   "SELECT task_id, assignee, requirements, agreed, sequence_number, arrival FROM "
                   "assignments ORDER BY seq");
  while (a.step()) {
    Assignment x;
    x.task_id = static_cast<std::uint64_t>(a.integer(0));
    x.assignee = impl_->index_of(a.text(1));
    x.requirements = from_json(a.text(2), path_);
    x.agreed = a.integer(3) != 0;
    x.sequence_number = static_cast<std::uint64_t>(a.integer(4));
    x.arrival = a.real(5);
    saved.accepted.push_back(std::move(x));
  }
  sql::Statement o(impl_->db,
                   "SELECT task_id, assignee, requirements, success, own, observed, published, "
                   "missed FROM outcomes ORDER BY seq");
  while (o.step()) {
    LearnedOutcome x;
    x.task_id = static_cast<std::uint64_t>(o.integer(0));
    x.assignee = impl_->index_of(o.text(1));
    x.requirements = from_json(o.text(2), path_);
    x.success = o.integer(3) != 0;
    x.own = o.integer(4) != 0;
    x.observed = o.integer(5) != 0;
    x.missed = o.integer(7) != 0;
    if (x.own && o.integer(6) == 0) saved.unpublished.push_back(x.task_id);
    saved.learned.push_back(std::move(x));
  }
  return saved;
}

void AgentStore::save(const std::vector<Assignment>& accepted,
                      const std::vector<LearnedOutcome>& learned, const BeliefUpdate& changed) {
  const auto& agents = impl_->scenario.agents;
  sql::Transaction tx(impl_->db);
  sql::Statement a(impl_->db,
                   "INSERT OR REPLACE INTO assignments (task_id, assignee, requirements, agreed, "
                   "sequence_number, arrival) "
                   "VALUES (?, ?, ?, ?, ?, ?)");
  for (const auto& x : accepted) {
    a.bind(1, static_cast<std::int64_t>(x.task_id))
        .bind(2, agents[x.assignee].id)
        .bind(3, to_json(x.requirements))
        .bind(4, std::int64_t{x.agreed})
        .bind(5, static_cast<std::int64_t>(x.sequence_number))
        .bind(6, x.arrival)
        .run();
  }
  sql::Statement o(impl_->db,
                   "INSERT INTO outcomes (task_id, assignee, requirements, success, own, observed, "
                   "missed) VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const auto& x : learned) {
    o.bind(1, static_cast<std::int64_t>(x.task_id))
        .bind(2, agents[x.assignee].id)
        .bind(3, to_json(x.requirements))
        .bind(4, std::int64_t{x.success})
        .bind(5, std::int64_t{x.own})
        .bind(6, std::int64_t{x.observed})
        .bind(7, std::int64_t{x.missed})
        .run();
  }
  sql::Statement b(impl_->db,
                   "INSERT OR REPLACE INTO beliefs (trustee, lower, upper, observations, version) "
                   "VALUES (?, ?, ?, ?, ?)");
  for (const auto& belief : changed.beliefs) {
    b.bind(1, agents[belief.peer].id)
        .bind(2, to_json(belief.bounds.lower))
        .bind(3, to_json(belief.bounds.upper))
        .bind(4, static_cast<std::int64_t>(belief.observations))
        .bind(5, static_cast<std::int64_t>(changed.version))
        .run();
  }
  tx.commit();
}

void AgentStore::mark_published(const std::vector<std::uint64_t>& task_ids) {
  if (task_ids.empty()) return;
  sql::Transaction tx(impl_->db);
  sql::Statement s(impl_->db, "UPDATE outcomes SET published = 1 WHERE task_id = ?");
  for (auto id : task_ids) s.bind(1, static_cast<std::int64_t>(id)).run();
  tx.commit();
}

}  // namespace trustalloc::store
