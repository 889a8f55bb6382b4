#include "trustalloc/store/ledger_store.hpp"

#include "sqlite.hpp"
#include "store_common.hpp"

namespace trustalloc::store {
namespace {

// The schema (docs/reliability.md). One row per task; `arrival` keeps the ledger's order.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS tasks (
  arrival            INTEGER PRIMARY KEY,   -- arrival order
  task_id            INTEGER NOT NULL UNIQUE,
  requirements       TEXT    NOT NULL,      -- JSON array
  state              TEXT    NOT NULL,      -- queued | deciding | assigned | succeeded | failed
  assignee           TEXT,                  -- from assigned on
  agreed             INTEGER NOT NULL,
  negotiation_rounds INTEGER NOT NULL,
  sequence_number    INTEGER NOT NULL,      -- of the decision in force (0: none yet)
  arrived_at         REAL    NOT NULL,      -- shift minute it arrived (a scenario with time)
  missed             INTEGER NOT NULL       -- failed: it waited past max_wait in a queue
);
)sql";

const char* state_name(TaskState s) {
  switch (s) {
    case TaskState::Queued:
      return "queued";
    case TaskState::Deciding:
      return "deciding";
    case TaskState::Assigned:
      return "assigned";
    case TaskState::Succeeded:
      return "succeeded";
    case TaskState::Failed:
      return "failed";
  }
  return "queued";
}

TaskState state_of(const std::string& name, const std::string& path) {
  for (TaskState s : {TaskState::Queued, TaskState::Deciding, TaskState::Assigned,
                      TaskState::Succeeded, TaskState::Failed}) {
    if (name == state_name(s)) return s;
  }
  throw StoreError(path + ": damaged task state '" + name + "'");
}

}  // namespace

struct LedgerStore::Impl {
  Impl(const std::string& path, const Scenario& s) : db(path), scenario(s) {
    db.exec(kCommonSchema);
    db.exec(kSchema);
    check_meta(db, {{"role", "coordinator"},
                    {"team", team_ids(s)},
                    {"dimensions", std::to_string(s.dimensions)},
                    {"schema", "2"}});
  }
  sql::Database db;
  const Scenario& scenario;
};

LedgerStore::LedgerStore(const std::string& path, const Scenario& scenario)
    : impl_(std::make_unique<Impl>(path, scenario)), path_(path) {}

LedgerStore::~LedgerStore() = default;

std::vector<LedgerRecord> LedgerStore::load() const {
  std::vector<LedgerRecord> out;
  sql::Statement q(
      impl_->db,
      "SELECT task_id, requirements, state, assignee, agreed, negotiation_rounds, sequence_number, "
      "arrived_at, missed FROM tasks ORDER BY arrival");
  while (q.step()) {
    LedgerRecord r;
    r.task_id = static_cast<std::uint64_t>(q.integer(0));
    r.entry.requirements = from_json(q.text(1), path_);
    r.entry.state = state_of(q.text(2), path_);
    if (r.entry.state != TaskState::Queued && r.entry.state != TaskState::Deciding) {
      const std::size_t a = impl_->scenario.agent_index(q.text(3));
      if (a == impl_->scenario.agents.size())
        throw StoreError(path_ + ": unknown agent '" + q.text(3) + "' in the ledger");
      r.entry.assignee = a;
    }
    r.entry.agreed = q.integer(4) != 0;
    r.entry.negotiation_rounds = static_cast<int>(q.integer(5));
    r.entry.sequence = static_cast<std::uint64_t>(q.integer(6));
    r.entry.arrival = q.real(7);
    r.entry.missed = q.integer(8) != 0;
    out.push_back(std::move(r));
  }
  return out;
}

void LedgerStore::save(const std::vector<LedgerRecord>& changed) {
  if (changed.empty()) return;
  const auto& agents = impl_->scenario.agents;
  sql::Transaction tx(impl_->db);
  // An upsert keeps the row (and so the arrival order) of a task seen before.
  sql::Statement s(
      impl_->db,
      "INSERT INTO tasks (task_id, requirements, state, assignee, agreed, negotiation_rounds, "
      "sequence_number, arrived_at, missed) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT(task_id) DO UPDATE SET state = "
      "excluded.state, assignee = excluded.assignee, agreed = excluded.agreed, "
      "negotiation_rounds = excluded.negotiation_rounds, sequence_number = "
      "excluded.sequence_number, missed = excluded.missed");
  for (const LedgerRecord& r : changed) {
    const bool decided = r.entry.state != TaskState::Queued && r.entry.state != TaskState::Deciding;
    s.bind(1, static_cast<std::int64_t>(r.task_id))
        .bind(2, to_json(r.entry.requirements))
        .bind(3, std::string(state_name(r.entry.state)))
        .bind(4, decided ? agents[r.entry.assignee].id : std::string())
        .bind(5, std::int64_t{r.entry.agreed})
        .bind(6, static_cast<std::int64_t>(r.entry.negotiation_rounds))
        .bind(7, static_cast<std::int64_t>(r.entry.sequence))
        .bind(8, r.entry.arrival)
        .bind(9, std::int64_t{r.entry.missed})
        .run();
  }
  tx.commit();
}

}  // namespace trustalloc::store
