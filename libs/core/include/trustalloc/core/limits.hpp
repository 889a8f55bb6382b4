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

}  // namespace trustalloc
