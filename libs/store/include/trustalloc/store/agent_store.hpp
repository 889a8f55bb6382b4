#pragma once
/// An agent's durable state in SQLite: the assignments it accepted and the outcomes it processed
/// (its evidence, in order), plus its current beliefs for people to query. Written in one
/// transaction per burst of inputs, before the agent publishes what the burst produced, so a
/// process killed at any moment restarts with exactly what it had told the team.
///
/// Usage:
///   store::AgentStore db("arm.db", scenario, arm);
///   auto saved = db.load();                      // previous incarnation, if any
///   agent.restore(saved.accepted, saved.learned, out);
///   db.save(out.accepted, out.learned, changed_beliefs);   // after every burst

#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/scenario.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace trustalloc::store {

/// A database that cannot be opened, is not this agent's, or is damaged: names the file.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One agent's database.
class AgentStore {
 public:
  /// What a previous incarnation left.
  struct Saved {
    std::vector<Assignment> accepted;        ///< in acceptance order
    std::vector<LearnedOutcome> learned;     ///< in processing order
    std::vector<std::uint64_t> unpublished;  ///< own outcomes saved but perhaps never published
  };

  /// Opens (or creates) `path` for agent `self` of `scenario`. A database made for another agent,
  /// team or dimension count is refused with a StoreError that says which.
  AgentStore(const std::string& path, const Scenario& scenario, AgentIndex self);
  ~AgentStore();
  AgentStore(const AgentStore&) = delete;
  AgentStore& operator=(const AgentStore&) = delete;

  /// Everything saved so far.
  Saved load() const;
  /// Appends a burst and replaces the beliefs it changed (`changed`: those about the members whose
  /// outcomes it learned from, TeamBeliefs::beliefs_of), in one transaction.
  void save(const std::vector<Assignment>& accepted, const std::vector<LearnedOutcome>& learned,
            const BeliefUpdate& changed);
  /// Marks own outcomes as published (after the publish returned).
  void mark_published(const std::vector<std::uint64_t>& task_ids);

  const std::string& path() const { return path_; }  ///< the file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace trustalloc::store
