#include "trustalloc/core/convergence.hpp"

#include <algorithm>

namespace trustalloc {

Vector bound_offset(const Bounds& bounds, const Vector& truth) {
  return (bounds.lower - truth).cwiseAbs() + (bounds.upper - truth).cwiseAbs();
}

ConvergenceResult converge(const Scenario& scenario, int tasks, std::uint64_t seed) {
  const std::size_t index = scenario.convergence ? scenario.convergence->trustee : 0;
  const AgentSpec& agent = scenario.agents.at(index);
  TrustModelSpec spec = agent.model;
  if (spec.update == UpdateRule::None) spec.update = UpdateRule::Fit;
  TrusteeModel model(agent.belief, spec);

  TaskGenerator generator = scenario.tasks;
  generator.reset();
  Rng task_rng(Rng::derive(seed, 0));
  Rng outcome_rng(Rng::derive(seed, 1));

  ConvergenceResult result;
  result.trustee = agent.id;
  result.truth = agent.capabilities;
  result.trajectory.reserve(tasks);
  std::vector<int> marks =
      scenario.convergence ? scenario.convergence->checkpoints : std::vector<int>{};
  for (int t = 1; t <= tasks; ++t) {
    const Vector task = generator.next(task_rng);
    const bool success = scenario.outcome.succeeds(agent.capabilities, task, outcome_rng.uniform());
    model.observe(task, success);
    result.trajectory.push_back({t, model.bounds(), model.loss()});
    if (std::find(marks.begin(), marks.end(), t) != marks.end()) {
      result.checkpoints.push_back(result.trajectory.back());
    }
  }
  result.bounds = model.bounds();
  result.loss = model.loss();
  result.offset = bound_offset(result.bounds, result.truth);
  return result;
}

}  // namespace trustalloc
