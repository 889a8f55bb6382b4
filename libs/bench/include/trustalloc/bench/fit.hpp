#pragma once
/// `trustalloc bench fit`: one full bound fit against the published Adam procedure on the same
/// bins, each timed over repetitions.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace trustalloc::bench {

/// What `bench fit` measures.
struct FitOptions {
  std::string scenario;      ///< the scenario the outcomes are drawn from (its convergence trustee)
  int outcomes = 800;        ///< outcomes in the data set
  int bins = 25;             ///< bins per dimension
  std::uint64_t seed = 1;    ///< seed of the data set
  double min_seconds = 0.5;  ///< least time spent timing each method (and 3 repetitions)
};

/// The median time of each method (µs), their losses, the speed-up and the data set's size.
nlohmann::json run_fit(const FitOptions& options);

/// The result as the text `bench fit` prints.
std::string fit_text(const nlohmann::json& result);

}  // namespace trustalloc::bench
