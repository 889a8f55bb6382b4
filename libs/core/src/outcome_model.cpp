#include "trustalloc/core/outcome_model.hpp"

#include "trustalloc/core/trust.hpp"

#include <cmath>

namespace trustalloc {

double OutcomeModel::success_probability(const Vector& capabilities,
                                         const Vector& requirements) const {
  if (kind == Kind::UniformBelief) {
    return trust_logistic(Bounds::around(capabilities, halfwidth), requirements, beta);
  }
  double p = 1.0;
  for (Eigen::Index i = 0; i < requirements.size(); ++i) {
    p *= 1.0 / (1.0 + std::exp((requirements[i] - capabilities[i]) / eta));
  }
  return p;
}

}  // namespace trustalloc
