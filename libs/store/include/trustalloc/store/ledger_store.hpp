#pragma once
/// The coordinator's task ledger in SQLite: every task it accepted, its state and the decision
/// in force. Written in one transaction per burst of inputs, before the coordinator publishes what
/// the burst decided, so that a coordinator killed at any moment restarts with at least every
/// decision and final state it ever announced.
///
/// Usage:
///   store::LedgerStore db("coordinator.db", scenario);
///   coordination.restore(db.load(), now, out);            // previous incarnation, if any
///   db.save(coordination.records(coordination.take_changed()));   // after every burst

#include "trustalloc/core/coordination.hpp"
#include "trustalloc/store/agent_store.hpp"  // StoreError

#include <memory>
#include <string>
#include <vector>

namespace trustalloc::store {

/// One coordinator's ledger database.
class LedgerStore {
 public:
  /// Opens (or creates) `path` for `scenario`'s team; a database of another team or dimension
  /// count, or an agent's, is refused with a StoreError that says which.
  LedgerStore(const std::string& path, const Scenario& scenario);
  ~LedgerStore();
  LedgerStore(const LedgerStore&) = delete;
  LedgerStore& operator=(const LedgerStore&) = delete;

  /// Every task saved, in arrival order.
  std::vector<LedgerRecord> load() const;
  /// Inserts or replaces these tasks, in one transaction.
  void save(const std::vector<LedgerRecord>& changed);

  const std::string& path() const { return path_; }  ///< the file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace trustalloc::store
