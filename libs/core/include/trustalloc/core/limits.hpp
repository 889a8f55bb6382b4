#pragma once
/// Sizes every layer agrees on. The DDS types bound their sequences with the same numbers
/// (idl/trustalloc.idl), so a hostile sample cannot make a reader allocate without limit.

#include <cstddef>

namespace trustalloc {

/// Team members at most: a message with one entry per member (an E per candidate, a belief
/// per peer) holds this many.
inline constexpr std::size_t kMaxAgents = 128;
/// Capability dimensions at most.
inline constexpr std::size_t kMaxDimensions = 64;
/// Entries in one batch sample (decisions, outcomes); a longer batch goes in several samples.
inline constexpr std::size_t kMaxBatch = 64;
/// An open-ended team (Scenario::open_ended): the final tasks the coordinator and each agent
/// keep in memory, the latest ones (older ones are in the SQLite ledger, and remembered by id
/// only: IdRanges); and the result samples the coordinator's writer keeps for a late joiner.
inline constexpr std::size_t kOpenEndedKeptTasks = 1024;
inline constexpr int kOpenEndedResultsDepth = 1024;

}  // namespace trustalloc
