#pragma once
/// Observed outcomes of one trustee, counted in a regular grid of bins over [0,1]^n.
/// The bound fit sees only the non-empty bins, so its cost does not grow with the history.

#include "trustalloc/core/types.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace trustalloc {

/// A regular grid of `bins_per_dimension`^n cells; each non-empty cell counts executions and
/// successes. Adding one outcome is O(n).
class OutcomeBins {
 public:
  /// One non-empty cell.
  struct Cell {
    std::vector<int> index;  ///< cell index per dimension, in [0, bins_per_dimension)
    /// Tasks observed in this cell, and of which succeeded. Whole numbers unless outcomes were
    /// added with a weight (a failure that was probably a lapse counts for less: capacity.hpp).
    double executions = 0;
    double successes = 0;
    /// Empirical success rate τ̂ = successes / executions.
    double rate() const { return successes / executions; }
    /// The cell's weight in the bin objective: 1 once it holds a whole observation, less for a
    /// cell of fractional evidence only (for whole counts every cell weighs 1, as in [BTM]).
    double weight() const { return executions < 1.0 ? executions : 1.0; }
  };

  /// An empty grid. Throws std::invalid_argument when the grid is empty or would overflow 2^63
  /// cells.
  OutcomeBins(int dimensions, int bins_per_dimension);

  /// Counts one outcome of a task with `requirements` (a valid point of [0,1]^n).
  void add(const Vector& requirements, bool success);
  /// Counts an outcome as `weight` executions (and as many successes when it succeeded); a
  /// weight ≤ 0 adds nothing.
  void add(const Vector& requirements, bool success, double weight);
  /// Forgets every outcome.
  void clear();

  /// Number of capability dimensions.
  int dimensions() const { return dimensions_; }
  /// Bins per dimension.
  int bins_per_dimension() const { return bins_; }
  /// Centre of bin k along any dimension: (k + 0.5) / bins.
  double centre(int k) const { return (k + 0.5) / bins_; }
  /// The non-empty cells, in the order they were first filled.
  const std::vector<Cell>& cells() const { return cells_; }
  /// Outcomes added so far.
  long total() const { return total_; }

 private:
  int dimensions_;
  int bins_;
  long total_ = 0;
  std::vector<Cell> cells_;
  std::unordered_map<std::uint64_t, std::size_t> slot_;
};

/// The bin objective of [BTM]/[ATTA]: mean over non-empty cells of (τ_step(cell centre) − τ̂)²,
/// each cell's term times its weight (1 for whole counts).
double binned_loss(const OutcomeBins& bins, const Bounds& bounds);

}  // namespace trustalloc
