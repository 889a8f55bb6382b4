#pragma once
/// Summaries over runs.

#include <vector>

namespace trustalloc {

/// Mean, median and sample standard deviation of the finite values of a sample.
struct Summary {
  double mean = 0.0;    ///< arithmetic mean
  double median = 0.0;  ///< middle value (mean of the two middle values for even counts)
  double sd = 0.0;      ///< sample standard deviation (n − 1); 0 for one value
  int count = 0;        ///< finite values summarised; 0 means the metric was undefined in every run
};

/// Summarises `values`, ignoring NaN (an undefined metric in a run, e.g. no human task).
Summary summarize(const std::vector<double>& values);

}  // namespace trustalloc
