#include "trustalloc/core/bound_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

// The published procedure of [BTM]/[ATTA], kept as the baseline that the exact fit is measured
// against: Adam (PyTorch semantics, coupled L2 weight decay) on θ with ℓ_i = σ(θ_ℓi), u_i =
// σ(θ_ui).

namespace trustalloc {
namespace {

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}
double logit(double p) {
  return std::log(p / (1.0 - p));
}

}  // namespace

FitResult adam_fit(const OutcomeBins& bins, const AdamOptions& options, const Bounds* start) {
  const int n = bins.dimensions();
  // θ = [θ_ℓ0, θ_u0, θ_ℓ1, θ_u1, ...]
  std::vector<double> theta(2 * n), m(2 * n, 0.0), v(2 * n, 0.0), grad(2 * n);
  for (int i = 0; i < n; ++i) {
    const double l = start ? start->lower[i] : options.initial_lower;
    const double u = start ? start->upper[i] : options.initial_upper;
    theta[2 * i] = logit(std::clamp(l, 1e-6, 1.0 - 1e-6));
    theta[2 * i + 1] = logit(std::clamp(u, 1e-6, 1.0 - 1e-6));
  }
  const auto& cells = bins.cells();
  Bounds bounds = Bounds::uninformed(n);
  auto decode = [&] {
    for (int i = 0; i < n; ++i) {
      bounds.lower[i] = sigmoid(theta[2 * i]);
      bounds.upper[i] = sigmoid(theta[2 * i + 1]);
    }
  };
  decode();
  if (cells.empty()) return {bounds, 0.0, 0};

  const double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  const double scale = 2.0 / static_cast<double>(cells.size());
  std::vector<double> psi(n), dpsi_dl(n), dpsi_du(n);
  double loss = 0.0;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    std::fill(grad.begin(), grad.end(), 0.0);
    loss = 0.0;
    for (const auto& cell : cells) {
      double t = 1.0;
      for (int i = 0; i < n; ++i) {
        const double c = bins.centre(cell.index[i]);
        const double l = bounds.lower[i], u = bounds.upper[i];
        if (c <= l) {
          psi[i] = 1.0;
          dpsi_dl[i] = dpsi_du[i] = 0.0;
        } else if (c >= u) {
          psi[i] = 0.0;
          dpsi_dl[i] = dpsi_du[i] = 0.0;
        } else {
          const double w = u - l;
          psi[i] = (u - c) / w;
          dpsi_dl[i] = (u - c) / (w * w);
          dpsi_du[i] = (c - l) / (w * w);
        }
        t *= psi[i];
      }
      const double e = cell.weight() * (t - cell.rate());  // the gradient's weight; whole: 1
      loss += e * (t - cell.rate());
      for (int i = 0; i < n; ++i) {
        if (dpsi_dl[i] == 0.0 && dpsi_du[i] == 0.0) continue;
        double other = 1.0;
        for (int j = 0; j < n; ++j) {
          if (j != i) other *= psi[j];
        }
        grad[2 * i] += scale * e * other * dpsi_dl[i];
        grad[2 * i + 1] += scale * e * other * dpsi_du[i];
      }
    }
    loss /= static_cast<double>(cells.size());
    if (loss < options.stop_loss) break;
    const double bc1 = 1.0 - std::pow(beta1, it + 1);
    const double bc2 = 1.0 - std::pow(beta2, it + 1);
    for (int k = 0; k < 2 * n; ++k) {
      // Chain rule through the sigmoid: dℓ/dθ = ℓ(1 − ℓ).
      const double y = sigmoid(theta[k]);
      double g = grad[k] * y * (1.0 - y) + options.weight_decay * theta[k];
      m[k] = beta1 * m[k] + (1.0 - beta1) * g;
      v[k] = beta2 * v[k] + (1.0 - beta2) * g * g;
      theta[k] -= options.learning_rate * (m[k] / bc1) / (std::sqrt(v[k] / bc2) + eps);
    }
    decode();
  }
  return {bounds, binned_loss(bins, bounds), it};
}

}  // namespace trustalloc
