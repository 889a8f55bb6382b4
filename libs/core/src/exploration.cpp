#include "trustalloc/core/exploration.hpp"

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/types.hpp"

#include <algorithm>
#include <limits>

namespace trustalloc {

Explorer::Explorer(const Scenario& scenario, ExplorationRule rule, std::uint64_t seed)
    : scenario_(scenario), rule_(rule), rng_(seed) {
  const ExplorationSpec& x = scenario.exploration;
  for (const AgentSpec& agent : scenario.agents) {
    learned_.push_back(agent.model.update != UpdateRule::None);
    posteriors_.emplace_back(agent.belief, agent.model.bins, x.cells, x.eta);
  }
  tasks_left_ = x.horizon > 0 ? x.horizon : scenario.tasks_per_run;
}

double Explorer::reward(std::size_t agent, const Vector& task, double q) const {
  return expected_total_reward(q, scenario_.reward.success(task), scenario_.reward.failure(task),
                               scenario_.agents[agent].cost(task));
}

void Explorer::adjust(const Vector& task, std::vector<double>& e,
                      const std::function<double(std::size_t, const Vector&)>& trust) {
  if (rule_ == ExplorationRule::Thompson) {
    for (std::size_t a = 0; a < learned_.size(); ++a) {
      if (!learned_[a]) continue;
      e[a] = reward(a, task, posteriors_[a].likelihood(posteriors_[a].sample(rng_), task));
    }
  } else if (rule_ == ExplorationRule::Voi) {
    value_of_information(task, e, trust);
  }
}

void Explorer::value_of_information(
    const Vector& task, std::vector<double>& e,
    const std::function<double(std::size_t, const Vector&)>& trust) {
  const std::size_t n = learned_.size();
  // The future: the latest tasks seen (this one included), each worth tasks_left / |future|.
  if (seen_.size() < static_cast<std::size_t>(scenario_.exploration.future)) {
    seen_.push_back(task);
  } else {
    seen_[seen_next_] = task;
    seen_next_ = (seen_next_ + 1) % seen_.size();
  }
  std::vector<std::vector<double>> now(n, std::vector<double>(seen_.size()));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t k = 0; k < seen_.size(); ++k) {
      const double q = learned_[a] ? posteriors_[a].predictive(seen_[k]) : trust(a, seen_[k]);
      now[a][k] = reward(a, seen_[k], q);
    }
  }
  // The E of now and of the future under the same model: a learned agent's posterior.
  for (std::size_t a = 0; a < n; ++a) {
    if (learned_[a]) e[a] = reward(a, task, posteriors_[a].predictive(task));
  }
  const double weight = std::max(0, tasks_left_ - 1) / static_cast<double>(seen_.size());
  std::vector<double> others(seen_.size());
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    for (std::size_t k = 0; k < seen_.size(); ++k) {
      others[k] = -std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < n; ++b) {
        if (b != a) others[k] = std::max(others[k], now[b][k]);
      }
    }
    e[a] += weight * value_of_trial(posteriors_[a], task, seen_, others,
                                    [&](const Vector& x, double q) { return reward(a, x, q); });
  }
}

void Explorer::observe(std::size_t agent, const Vector& task, bool success) {
  if (agent < learned_.size() && learned_[agent]) posteriors_[agent].observe(task, success);
}

}  // namespace trustalloc
