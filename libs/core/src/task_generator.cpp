#include "trustalloc/core/task_generator.hpp"

#include <cmath>
#include <stdexcept>

namespace trustalloc {

TaskGenerator TaskGenerator::uniform(int dimensions) {
  TaskGenerator g;
  g.kind_ = Kind::Uniform;
  g.dimensions_ = dimensions;
  return g;
}

TaskGenerator TaskGenerator::half_normal(Vector sigma) {
  TaskGenerator g;
  g.kind_ = Kind::HalfNormal;
  g.dimensions_ = static_cast<int>(sigma.size());
  g.sigma_ = std::move(sigma);
  return g;
}

TaskGenerator TaskGenerator::list(std::vector<Vector> tasks) {
  if (tasks.empty()) throw std::invalid_argument("TaskGenerator::list needs at least one task");
  TaskGenerator g;
  g.kind_ = Kind::List;
  g.dimensions_ = static_cast<int>(tasks.front().size());
  g.tasks_ = std::move(tasks);
  return g;
}

Vector TaskGenerator::next(Rng& rng) {
  Vector task(dimensions_);
  switch (kind_) {
    case Kind::Uniform:
      for (int i = 0; i < dimensions_; ++i) task[i] = rng.uniform();
      return task;
    case Kind::HalfNormal:
      // Truncated to [0, 1]^n by redrawing the whole vector: the stream every published setup
      // uses (it accepts within a few tries).
      for (int attempt = 0; attempt < 64; ++attempt) {
        bool inside = true;
        for (int i = 0; i < dimensions_; ++i) {
          task[i] = std::abs(rng.normal()) * sigma_[i];
          inside = inside && task[i] <= 1.0;
        }
        if (inside) return task;
      }
      // A wide σ in many dimensions would almost never accept (found by fuzzing: σ = 100 in 8
      // dimensions, p ≈ 1e-17). The same distribution, dimension by dimension, with samplers that
      // accept at least 61 % of the time: |N(0, σ²)| redrawn until ≤ 1 when σ ≤ 1; else uniform
      // on [0, 1] accepted with probability exp(−x² / 2σ²).
      for (int i = 0; i < dimensions_; ++i) {
        for (;;) {
          if (sigma_[i] <= 1.0) {
            task[i] = std::abs(rng.normal()) * sigma_[i];
            if (task[i] <= 1.0) break;
          } else {
            task[i] = rng.uniform();
            if (rng.uniform() <= std::exp(-task[i] * task[i] / (2.0 * sigma_[i] * sigma_[i])))
              break;
          }
        }
      }
      return task;
    case Kind::List:
      task = tasks_[cursor_];
      cursor_ = (cursor_ + 1) % tasks_.size();
      return task;
  }
  return task;
}

}  // namespace trustalloc
