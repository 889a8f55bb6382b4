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
      for (;;) {
        bool inside = true;
        for (int i = 0; i < dimensions_; ++i) {
          task[i] = std::abs(rng.normal()) * sigma_[i];
          inside = inside && task[i] <= 1.0;
        }
        if (inside) return task;
      }
    case Kind::List:
      task = tasks_[cursor_];
      cursor_ = (cursor_ + 1) % tasks_.size();
      return task;
  }
  return task;
}

}  // namespace trustalloc
