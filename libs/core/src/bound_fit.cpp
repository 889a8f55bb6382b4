#include "trustalloc/core/bound_fit.hpp"

#include "trustalloc/core/trust.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace trustalloc {
namespace {

// One dimension's bounds and the block objective Σ_k A_k x_k² − 2 B_k x_k they reach.
struct BlockSolution {
  double lower;
  double upper;
  double value;
};

// Exact minimiser of Σ_k A_k ψ(c_k)² − 2 B_k ψ(c_k) over 0 ≤ ℓ ≤ u ≤ 1, where c_k are the bin
// centres and ψ the step-form trust of one dimension.
//
// Points P_0 = 0, P_{k+1} = c_k, P_{nb+1} = 1 cut [0,1] into gaps. With ℓ in gap g and u in gap
// h ≥ g, bins k < g have ψ = 1, bins k ≥ h have ψ = 0 and bins g..h−1 ramp: ψ_k = p − c_k s with
// s = 1/(u−ℓ), p = u s. On that piece the objective is a convex quadratic in (p, s) and the piece
// is the quadrilateral with corners (ℓ, u) ∈ {P_g, P_{g+1}} × {P_h, P_{h+1}} — straight edges in
// (p, s). The objective is continuous across pieces, so the minimum is an interior stationary
// point of a piece or lies on a piece edge.
class BlockSolver {
 public:
  explicit BlockSolver(int bins) : nb_(bins), w_(1.0 / bins) {
    point_.resize(nb_ + 2);
    point_[0] = 0.0;
    for (int k = 0; k < nb_; ++k) point_[k + 1] = (k + 0.5) * w_;
    point_[nb_ + 1] = 1.0;
    for (auto* v : {&sa_, &sac_, &sacc_, &sb_, &sbc_, &ones_}) v->assign(nb_ + 1, 0.0);
  }

  // `incumbent` is where the dimension is now and what it is worth: a bound that lets most
  // pieces be dismissed by their unconstrained minimum alone.
  BlockSolution solve(const std::vector<double>& a, const std::vector<double>& b,
                      const BlockSolution& incumbent) {
    for (int k = 0; k < nb_; ++k) {
      const double c = point_[k + 1];
      sa_[k + 1] = sa_[k] + a[k];
      sac_[k + 1] = sac_[k] + a[k] * c;
      sacc_[k + 1] = sacc_[k] + a[k] * c * c;
      sb_[k + 1] = sb_[k] + b[k];
      sbc_[k + 1] = sbc_[k] + b[k] * c;
      ones_[k + 1] = ones_[k] + a[k] - 2.0 * b[k];
    }
    best_ = incumbent;
    // The O(nb) pieces first: they give a good best, against which most of the O(nb²) ramp
    // pieces are dismissed by their unconstrained minimum.
    for (int g = 0; g <= nb_; ++g) {
      // No ramp bin: a pure step somewhere in gap g; take the whole gap.
      consider(point_[g], point_[g + 1], ones_[g]);
      if (g < nb_) single_ramp(g, ones_[g], a[g], b[g]);
    }
    for (int g = 0; g + 2 <= nb_; ++g) {
      for (int h = g + 2; h <= nb_; ++h) ramp_piece(g, h, ones_[g]);
    }
    return best_;
  }

 private:
  struct Z {
    double p;
    double s;
  };

  // Values this close are ties: the objective cannot tell the bounds apart.
  double tie_tolerance() const {
    return std::isfinite(best_.value) ? 1e-11 * (1.0 + std::abs(best_.value)) : 0.0;
  }
  bool may_beat(double value) const { return value <= best_.value + tie_tolerance(); }

  // Keeps the lowest value; among ties, the widest interval — the least committal belief the
  // data allows, so that regions without outcomes stay unknown instead of guessed.
  void consider(double lower, double upper, double value) {
    const double tol = tie_tolerance();
    if (value < best_.value - tol ||
        (value <= best_.value + tol && upper - lower > best_.upper - best_.lower + 1e-12)) {
      best_ = {lower, upper, std::min(value, best_.value)};
    }
  }

  // One bin centre c between ℓ and u: only ψ(c) = x matters. Take x* and the widest interval
  // of the piece with ψ(c) = x*: ℓ = c − (1−x)W, u = c + xW.
  void single_ramp(int k, double ones, double a, double b) {
    if (a <= 0.0) {
      consider(point_[k], point_[k + 2], ones);  // no data at c: the whole piece is flat
      return;
    }
    const double x = std::clamp(b / a, 0.0, 1.0);
    const double value = ones + a * x * x - 2.0 * b * x;
    if (!may_beat(value)) return;
    const double c = point_[k + 1];
    double width = std::numeric_limits<double>::infinity();
    if (x < 1.0) width = std::min(width, (c - point_[k]) / (1.0 - x));
    if (x > 0.0) width = std::min(width, (point_[k + 2] - c) / x);
    consider(c - (1.0 - x) * width, c + x * width, value);
  }

  void ramp_piece(int g, int h, double ones) {
    const double sa = sa_[h] - sa_[g];
    if (sa <= 0.0) {
      consider(point_[g], point_[h + 1], ones);  // no data in the ramp: the piece is flat
      return;
    }
    const double sac = sac_[h] - sac_[g];
    const double sacc = sacc_[h] - sacc_[g];
    const double sb = sb_[h] - sb_[g];
    const double sbc = sbc_[h] - sbc_[g];
    // Q(z) = zᵀMz − 2rᵀz, M = [[sa, −sac], [−sac, sacc]], r = [sb, −sbc].
    const double det = sa * sacc - sac * sac;
    if (det > 1e-13 * sa * sacc) {
      const double p = (sb * sacc - sac * sbc) / det;
      const double s = (sac * sb - sa * sbc) / det;
      const double floor_value = ones - (sb * p - sbc * s);  // Q at the unconstrained optimum
      if (!may_beat(floor_value)) return;                    // the piece cannot beat the best
      if (s > 0.0) {
        const double lower = (p - 1.0) / s;
        const double upper = p / s;
        const double eps = 1e-12;
        if (lower >= point_[g] - eps && lower <= point_[g + 1] + eps && upper >= point_[h] - eps &&
            upper <= point_[h + 1] + eps) {
          consider(std::clamp(lower, point_[g], point_[g + 1]),
                   std::clamp(upper, point_[h], point_[h + 1]), floor_value);
          return;
        }
      }
    }
    auto q = [&](Z z) {
      return sa * z.p * z.p - 2.0 * sac * z.p * z.s + sacc * z.s * z.s - 2.0 * sb * z.p +
             2.0 * sbc * z.s;
    };
    auto to_z = [](double lower, double upper) {
      const double s = 1.0 / (upper - lower);
      return Z{upper * s, s};
    };
    const double l0 = point_[g], l1 = point_[g + 1], u0 = point_[h], u1 = point_[h + 1];
    const Z corner[4] = {to_z(l0, u0), to_z(l0, u1), to_z(l1, u1), to_z(l1, u0)};
    for (int e = 0; e < 4; ++e) {
      const Z z1 = corner[e];
      const Z z2 = corner[(e + 1) % 4];
      const Z d{z2.p - z1.p, z2.s - z1.s};
      // Along z1 + t d: Q = Q(z1) + 2t (M z1 − r)·d + t² dᵀMd.
      const double grad_p = sa * z1.p - sac * z1.s - sb;
      const double grad_s = -sac * z1.p + sacc * z1.s + sbc;
      const double slope = grad_p * d.p + grad_s * d.s;
      const double curve = sa * d.p * d.p - 2.0 * sac * d.p * d.s + sacc * d.s * d.s;
      double t = 0.0;
      if (curve > 0.0) {
        t = std::clamp(-slope / curve, 0.0, 1.0);
      } else {
        t = q(z2) < q(z1) ? 1.0 : 0.0;
      }
      const Z z{z1.p + t * d.p, z1.s + t * d.s};
      const double value = ones + q(z);
      if (may_beat(value)) {
        const double lower = std::clamp((z.p - 1.0) / z.s, l0, l1);
        const double upper = std::clamp(z.p / z.s, u0, u1);
        consider(lower, upper, value);
      }
    }
  }

  int nb_;
  double w_;
  std::vector<double> point_;
  std::vector<double> sa_, sac_, sacc_, sb_, sbc_, ones_;
  BlockSolution best_{};
};

// Block-coordinate descent from `start`; returns the fitted bounds.
class CoordinateDescent {
 public:
  explicit CoordinateDescent(const OutcomeBins& bins)
      : bins_(bins), n_(bins.dimensions()), nb_(bins.bins_per_dimension()), solver_(nb_) {
    a_.resize(nb_);
    b_.resize(nb_);
    psi_.resize(static_cast<std::size_t>(n_) * nb_);
  }

  // Solves the blocks in the order first, first + 1, ... (mod n).
  FitResult run(const Bounds& start, const FitOptions& options, int first = 0) {
    Bounds bounds = start;
    for (int i = 0; i < n_; ++i) refresh_psi(bounds, i);
    // A block needs solving again only when another dimension moved since its last solve.
    std::vector<bool> stale(n_, true);
    double loss = current_loss();
    int sweep = 0;
    for (; sweep < options.max_sweeps; ++sweep) {
      const double before = loss;
      bool moved = false;
      for (int step = 0; step < n_; ++step) {
        const int i = (first + step) % n_;
        if (!stale[i]) continue;
        stale[i] = false;
        gather_column(i);
        double current = 0.0;
        bool informative = false;
        for (int k = 0; k < nb_; ++k) {
          const double x = psi_[idx(i, k)];
          current += a_[k] * x * x - 2.0 * b_[k] * x;
          informative = informative || a_[k] > 0.0;
        }
        if (!informative) continue;  // nothing observed constrains this dimension
        const BlockSolution s = solver_.solve(a_, b_, {bounds.lower[i], bounds.upper[i], current});
        if (s.lower != bounds.lower[i] || s.upper != bounds.upper[i]) {
          bounds.lower[i] = s.lower;
          bounds.upper[i] = s.upper;
          refresh_psi(bounds, i);
          moved = true;
          for (int j = 0; j < n_; ++j) stale[j] = stale[j] || j != i;
        }
      }
      loss = current_loss();
      if (!moved || before - loss < options.tolerance) {
        ++sweep;
        break;
      }
    }
    return {bounds, loss, sweep};
  }

 private:
  std::size_t idx(int i, int k) const { return static_cast<std::size_t>(i) * nb_ + k; }

  void refresh_psi(const Bounds& bounds, int i) {
    for (int k = 0; k < nb_; ++k) {
      psi_[idx(i, k)] = psi_step(bins_.centre(k), bounds.lower[i], bounds.upper[i]);
    }
  }

  // A_k = Σ a_b², B_k = Σ a_b τ̂_b over the cells of column k, a_b = Π_{j≠i} ψ_j.
  void gather_column(int i) {
    std::fill(a_.begin(), a_.end(), 0.0);
    std::fill(b_.begin(), b_.end(), 0.0);
    for (const auto& cell : bins_.cells()) {
      double other = 1.0;
      for (int j = 0; j < n_; ++j) {
        if (j != i) other *= psi_[idx(j, cell.index[j])];
      }
      if (other == 0.0) continue;
      const int k = cell.index[i];
      a_[k] += cell.weight() * other * other;
      b_[k] += cell.weight() * other * cell.rate();
    }
  }

  double current_loss() const {
    const auto& cells = bins_.cells();
    double sum = 0.0;
    for (const auto& cell : cells) {
      double t = 1.0;
      for (int j = 0; j < n_; ++j) t *= psi_[idx(j, cell.index[j])];
      const double e = t - cell.rate();
      sum += cell.weight() * e * e;
    }
    return sum / static_cast<double>(cells.size());
  }

  const OutcomeBins& bins_;
  int n_;
  int nb_;
  BlockSolver solver_;
  std::vector<double> a_, b_, psi_;
};

}  // namespace

namespace {

double volume(const Bounds& b) {
  return (b.upper - b.lower).prod();
}

// Lower loss wins; equal losses go to the larger box, the least committal explanation.
bool better(const FitResult& a, const FitResult& b) {
  const double tol = 1e-12 * (1.0 + b.loss);
  if (a.loss < b.loss - tol) return true;
  return a.loss <= b.loss + tol && volume(a.bounds) > volume(b.bounds) + 1e-15;
}

}  // namespace

FitResult fit_bounds(const OutcomeBins& bins, const Bounds& start, const FitOptions& options) {
  if (bins.cells().empty()) return {start, 0.0, 0};
  CoordinateDescent descent(bins);
  FitResult best = descent.run(start, options);
  const Bounds prior = Bounds::uninformed(bins.dimensions());
  const bool started_at_prior = start.lower == prior.lower && start.upper == prior.upper;
  int sweeps = best.sweeps;
  auto keep_better = [&](FitResult candidate) {
    sweeps += candidate.sweeps;
    if (better(candidate, best)) best = std::move(candidate);
  };
  if (options.restart_from_prior && !started_at_prior) keep_better(descent.run(prior, options));
  // A perfect fit usually has many: a failure can be blamed on any dimension, and whichever
  // block is solved first takes the blame. Let each dimension go first and keep the largest box.
  if (best.loss <= 1e-12) {
    for (int first = 1; first < bins.dimensions(); ++first) {
      keep_better(descent.run(prior, options, first));
    }
  }
  best.sweeps = sweeps;
  return best;
}

}  // namespace trustalloc
