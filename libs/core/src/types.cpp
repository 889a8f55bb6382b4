#include "trustalloc/core/types.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc {

const char* to_string(AgentKind kind) {
  return kind == AgentKind::Human ? "human" : "robot";
}

std::optional<std::string> check_point(const Vector& point, int dimensions) {
  if (point.size() != dimensions) {
    return "has " + std::to_string(point.size()) + " components, expected " +
           std::to_string(dimensions);
  }
  for (int i = 0; i < dimensions; ++i) {
    const double v = point[i];
    if (!std::isfinite(v)) return "component " + std::to_string(i) + " is not a finite number";
    if (v < 0.0 || v > 1.0) {
      return "component " + std::to_string(i) + " = " + std::to_string(v) + " is outside [0, 1]";
    }
  }
  return std::nullopt;
}

Bounds Bounds::uninformed(int dimensions) {
  return {Vector::Zero(dimensions), Vector::Ones(dimensions)};
}

Bounds Bounds::around(const Vector& centre, double halfwidth) {
  Bounds b{centre.array() - halfwidth, centre.array() + halfwidth};
  b.lower = b.lower.cwiseMax(0.0);
  b.upper = b.upper.cwiseMin(1.0);
  return b;
}

std::optional<std::string> check_bounds(const Bounds& bounds, int dimensions) {
  if (auto e = check_point(bounds.lower, dimensions)) return "lower bound " + *e;
  if (auto e = check_point(bounds.upper, dimensions)) return "upper bound " + *e;
  for (int i = 0; i < dimensions; ++i) {
    if (bounds.lower[i] > bounds.upper[i]) {
      return "lower bound exceeds upper bound in component " + std::to_string(i);
    }
  }
  return std::nullopt;
}

}  // namespace trustalloc
