#pragma once
/// A set of task ids held as disjoint ranges: what an open-ended coordinator or agent remembers
/// of the tasks that left its memory, so that one of them heard again is still known. Ids a
/// source numbers one after another (0, 1, 2, …; the Cyclone client's 1,000,000 up) merge into
/// one range per source, whatever order they finish in once the gaps between them close; only
/// ids with gaps that never close (a source that skips numbers) cost a range each.
///
/// Usage:
///   IdRanges seen;
///   seen.insert(7);
///   if (seen.contains(7)) ...

#include <cstdint>
#include <iterator>
#include <map>

namespace trustalloc {

class IdRanges {
 public:
  /// Adds `id` (nothing when it is there already).
  void insert(std::uint64_t id) {
    // The range that starts after `id`, and the one before it (if any).
    auto next = ranges_.upper_bound(id);
    if (next != ranges_.begin()) {
      auto prev = std::prev(next);
      if (id < prev->second) return;  // inside [first, last)
      if (id == prev->second) {       // extends prev, perhaps up to next
        prev->second = id + 1;
        if (next != ranges_.end() && next->first == prev->second) {
          prev->second = next->second;
          ranges_.erase(next);
        }
        ++size_;
        return;
      }
    }
    if (next != ranges_.end() && next->first == id + 1) {  // extends next downwards
      const std::uint64_t last = next->second;
      ranges_.erase(next);
      ranges_.emplace(id, last);
    } else {
      ranges_.emplace(id, id + 1);
    }
    ++size_;
  }
  /// Whether `id` was inserted.
  bool contains(std::uint64_t id) const {
    auto next = ranges_.upper_bound(id);
    return next != ranges_.begin() && id < std::prev(next)->second;
  }
  std::uint64_t size() const { return size_; }           ///< ids held
  std::size_t ranges() const { return ranges_.size(); }  ///< what they cost in memory

 private:
  std::map<std::uint64_t, std::uint64_t> ranges_;  // first → one past the last
  std::uint64_t size_ = 0;
};

}  // namespace trustalloc
