#pragma once
/// A posterior over where an agent's capability lies, for allocation rules that explore
/// (docs/model.md, "Exploration"): the trust belief's bounds collapsed to a point λ (l = u = λ),
/// each λ_i on a grid of `cells` points inside the prior bounds, updated from the same binned
/// evidence the bound fit learns from (each task at its bin's centre) with the likelihood
/// P(success | λ) = Π_i σ((λ_i − λ̄_i)/η). The posterior is kept as a product of per-dimension
/// marginals: exact for a success (its likelihood factorises); for a failure each dimension takes
/// its likelihood with the other dimensions averaged over their current marginals (mean field).
/// Seeded draws only through the caller's Rng.
///
/// Usage:
///   CapabilityPosterior p(belief, bins, 50, 0.02);
///   p.observe(task, success);
///   Vector lambda = p.sample(rng);             // Thompson sampling
///   double q = p.predictive(task);             // P(success) under the posterior

#include "trustalloc/core/random.hpp"
#include "trustalloc/core/types.hpp"

#include <functional>
#include <vector>

namespace trustalloc {

/// One marginal, weights `w` (summing to 1) on grid `g`: the index of a grid point drawn from it
/// (one uniform from `rng`), and its `level` quantile, the mass spread evenly over each grid
/// point's cell so that the CDF is continuous (linear between grid points).
int draw_cell(const Vector& w, Rng& rng);
double marginal_quantile(const Vector& g, const Vector& w, double level);

class CapabilityPosterior {
 public:
  /// Uniform over `prior` (per dimension [lower, upper]); tasks are read at the centres of
  /// `bins` bins per dimension (0: where they are); `cells` grid points per dimension;
  /// likelihood width `eta`.
  CapabilityPosterior(const Bounds& prior, int bins, int cells, double eta);

  void observe(const Vector& requirements, bool success);
  /// P(success | λ) for a point λ.
  double likelihood(const Vector& lambda, const Vector& requirements) const;
  /// P(success) averaged over the posterior (per-dimension marginals).
  double predictive(const Vector& requirements) const;
  /// Per dimension, σ((λ_i − x_i)/η) at each grid point: what predictive(x) reads of task x. A
  /// task looked at on every decision (a rule's sample of the future) pays its exponentials once.
  std::vector<Vector> sigma_table(const Vector& requirements) const;
  /// predictive(x) from x's sigma_table on this posterior's grid: the same value, to the last bit.
  double predictive_from(const std::vector<Vector>& table) const;
  /// One λ from the posterior.
  Vector sample(Rng& rng) const;
  /// Per dimension: the marginal's mean and standard deviation.
  Vector mean() const;
  Vector sd() const;
  /// Per dimension: the marginal's `level` quantile (linear between grid points).
  Vector quantile(double level) const;
  /// Whether every marginal sits on one grid point (nothing left to learn).
  bool exact() const;

  int dimensions() const { return dims_; }
  int cells() const { return cells_; }
  /// Dimension i's grid points and its marginal (summing to 1).
  const Vector& grid(int i) const { return grid_[i]; }
  const Vector& marginal(int i) const { return weights_[i]; }
  /// Replaces dimension i's marginal (non-negative, one weight per grid point; normalised here).
  void set_marginal(int i, const Vector& weights);
  /// Where a task is read: its bin's centre, or the task itself with `bins` 0.
  Vector binned(const Vector& requirements) const;
  double sigma(double lambda, double requirement) const;

 private:
  /// E over dimension i's marginal of σ((λ_i − x)/η).
  double expected_sigma(int i, double x) const;

  int dims_, cells_, bins_;
  double eta_;
  std::vector<Vector> grid_;     // per dimension: the λ_i of each cell
  std::vector<Vector> weights_;  // per dimension: the marginal, summing to 1
};

/// The value of trying an agent on task x (the knowledge gradient over a finite horizon): how much
/// more the allocation of `future` tasks (a sample of what is to come) is expected to earn after
/// seeing the outcome of x, with the agent's posterior `p` updated on it, than now:
///   Σ_y P(y | x) Σ_{x'} max(E_y(x'), others(x')) − Σ_{x'} max(E(x'), others(x')),
/// where E(x') = `reward(x', q)` at the agent's predictive q, and others(x') the best E of the
/// other agents. Never negative; zero when the posterior is exact.
/// `tables`, when given: each future task's sigma_table on p's grid, which the posteriors after
/// the trial share with p (the same value, without their exponentials).
double value_of_trial(const CapabilityPosterior& p, const Vector& x,
                      const std::vector<Vector>& future, const std::vector<double>& others,
                      const std::function<double(const Vector&, double)>& reward,
                      const std::vector<std::vector<Vector>>* tables = nullptr);

/// The same for `m` trials of the agent on task x (KG(*): a single trial may change no later
/// choice where a few would): Σ_k P(k successes of m) Σ_{x'} max(E_k(x'), others(x')) − Σ_{x'}
/// max(E(x'), others(x')), E_k the agent's E after the posterior has seen the k successes and
/// then the m − k failures. With m = 1 it is value_of_trial.
double value_of_trials(const CapabilityPosterior& p, const Vector& x, int m,
                       const std::vector<Vector>& future, const std::vector<double>& others,
                       const std::function<double(const Vector&, double)>& reward,
                       const std::vector<std::vector<Vector>>* tables = nullptr);

}  // namespace trustalloc
