#include "trustalloc/core/natural_update.hpp"

#include <algorithm>

namespace trustalloc {

void natural_update(Bounds& belief, const Vector& requirements, bool success) {
  for (Eigen::Index i = 0; i < requirements.size(); ++i) {
    const double r = requirements[i];
    double& l = belief.lower[i];
    double& u = belief.upper[i];
    if (success) {
      if (r > u) {
        u = r;
      } else if (r > l) {
        l = r;
      }
    } else {
      if (r < l) {
        l = r;
      } else if (r < u) {
        u = r;
      }
    }
    if (u - l < kMinNaturalWidth) {
      // Keep a usable interval: widen around the midpoint, shifted back inside [0, 1].
      const double mid =
          std::clamp(0.5 * (l + u), 0.5 * kMinNaturalWidth, 1.0 - 0.5 * kMinNaturalWidth);
      l = mid - 0.5 * kMinNaturalWidth;
      u = mid + 0.5 * kMinNaturalWidth;
    }
  }
}

}  // namespace trustalloc
