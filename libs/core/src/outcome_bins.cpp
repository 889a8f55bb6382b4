#include "trustalloc/core/outcome_bins.hpp"

#include "trustalloc/core/trust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace trustalloc {

OutcomeBins::OutcomeBins(int dimensions, int bins_per_dimension)
    : dimensions_(dimensions), bins_(bins_per_dimension) {
  if (dimensions < 1 || bins_per_dimension < 1) {
    throw std::invalid_argument("OutcomeBins needs at least one dimension and one bin");
  }
  const double cells = std::pow(static_cast<double>(bins_per_dimension), dimensions);
  if (cells > static_cast<double>(std::numeric_limits<std::int64_t>::max())) {
    throw std::invalid_argument("OutcomeBins: bins_per_dimension^dimensions overflows 2^63");
  }
}

void OutcomeBins::add(const Vector& requirements, bool success) {
  add(requirements, success, 1.0);
}

void OutcomeBins::add(const Vector& requirements, bool success, double weight) {
  if (!(weight > 0)) return;
  std::uint64_t key = 0;
  std::vector<int> index(dimensions_);
  for (int i = 0; i < dimensions_; ++i) {
    // A requirement of exactly 1 belongs to the last bin.
    const int k = std::min(static_cast<int>(requirements[i] * bins_), bins_ - 1);
    index[i] = std::max(k, 0);
    key = key * static_cast<std::uint64_t>(bins_) + static_cast<std::uint64_t>(index[i]);
  }
  auto [it, inserted] = slot_.try_emplace(key, cells_.size());
  if (inserted) cells_.push_back(Cell{std::move(index), 0, 0});
  Cell& cell = cells_[it->second];
  cell.executions += weight;
  if (success) cell.successes += weight;
  ++total_;
}

void OutcomeBins::clear() {
  cells_.clear();
  slot_.clear();
  total_ = 0;
}

double binned_loss(const OutcomeBins& bins, const Bounds& bounds) {
  const auto& cells = bins.cells();
  if (cells.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& cell : cells) {
    double t = 1.0;
    for (int i = 0; i < bins.dimensions(); ++i) {
      t *= psi_step(bins.centre(cell.index[i]), bounds.lower[i], bounds.upper[i]);
    }
    const double e = t - cell.rate();
    sum += cell.weight() * e * e;
  }
  return sum / static_cast<double>(cells.size());
}

}  // namespace trustalloc
