#pragma once
/// Learning a trustee's capability bounds from its binned outcomes.
///
/// `fit_bounds` minimises the bin objective exactly, one dimension at a time: with the other
/// dimensions fixed, each bin column's ψ is linear in (p, s) = (u/(u−ℓ), 1/(u−ℓ)) on every piece
/// where the set of bin centres between ℓ and u is fixed, so each piece is a two-variable convex
/// quadratic over a quadrilateral, solved in closed form. Prefix sums make each piece O(1).
///
/// Usage:
///   OutcomeBins bins(2, 25);
///   bins.add(task, success);
///   FitResult fit = fit_bounds(bins, previous.bounds);   // warm start, O(cells), not O(history)

#include "trustalloc/core/outcome_bins.hpp"

namespace trustalloc {

/// A fitted belief and its bin objective.
struct FitResult {
  Bounds bounds;    ///< the fitted bounds
  double loss = 0;  ///< binned_loss at `bounds`
  int sweeps = 0;   ///< passes over the dimensions (exact fit) or iterations (Adam)
};

/// Options of the exact fit.
struct FitOptions {
  int max_sweeps = 50;             ///< upper bound on block-coordinate passes
  double tolerance = 1e-12;        ///< a pass improving the loss by less than this ends the fit
  bool restart_from_prior = true;  ///< also descend from [0,1]^n and keep the better result
};

/// Fits the bounds to `bins`, descending from `start` (and from the uninformed prior when
/// `options.restart_from_prior`). With no outcomes, returns `start` unchanged.
/// Where the objective cannot tell bounds apart (no bin centre with data between ℓ and u, or
/// one), the widest of the equally good intervals is kept: what the data does not say stays
/// unknown.
FitResult fit_bounds(const OutcomeBins& bins, const Bounds& start, const FitOptions& options = {});

/// The published optimiser, as a baseline: Adam on sigmoid-parametrised bounds.
struct AdamOptions {
  double learning_rate = 0.01;  ///< [BTM] 0.01, [ATTA] 0.001
  int max_iterations = 1520;    ///< [BTM] 1520, [ATTA] 2200
  double weight_decay = 0.0;    ///< L2 on the raw parameters, PyTorch style; [ATTA] 1e-4
  double stop_loss = 5e-4;      ///< stop once the loss falls below this
  double initial_lower = 0.01;  ///< ℓ starts near 0
  double initial_upper = 0.99;  ///< u starts near 1

  /// The [BTM] settings.
  static AdamOptions btm() { return {}; }
  /// The [ATTA] settings (run after every new outcome).
  static AdamOptions atta() { return {0.001, 2200, 1e-4, 5e-4, 0.01, 0.99}; }
};

/// Runs Adam from the options' initial bounds, or from `start` when given (a warm start).
FitResult adam_fit(const OutcomeBins& bins, const AdamOptions& options,
                   const Bounds* start = nullptr);

}  // namespace trustalloc
