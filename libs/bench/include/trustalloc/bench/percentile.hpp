#pragma once
/// The quantiles the benches report (p50, p99).

#include <vector>

namespace trustalloc::bench {

/// The q-quantile of `v` (nearest rank; 0 when empty).
double percentile(std::vector<double> v, double q);

}  // namespace trustalloc::bench
