#include "trustalloc/core/exploration.hpp"

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trustalloc {

namespace {

ExplorationSpec with_rule(ExplorationSpec spec, ExplorationRule rule) {
  spec.rule = rule;
  return spec;
}

}  // namespace

Explorer::Explorer(const Scenario& scenario, ExplorationRule rule, std::uint64_t seed)
    : Explorer(scenario, with_rule(scenario.exploration, rule), seed) {}

Explorer::Explorer(const Scenario& scenario, const ExplorationSpec& spec, std::uint64_t seed)
    : scenario_(scenario), spec_(spec), rule_(spec.rule), rng_(seed) {
  const ExplorationSpec& x = spec_;
  for (const AgentSpec& agent : scenario.agents) {
    learned_.push_back(agent.model.update != UpdateRule::None);
    posteriors_.emplace_back(agent.belief, x.binned ? agent.model.bins : 0, x.cells, x.eta);
    if (x.sweeps > 0) refined_.emplace_back(posteriors_.back());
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
  } else if (rule_ == ExplorationRule::Opportunistic) {
    opportunistic(task, e, trust);
  }
}

void Explorer::value_of_information(
    const Vector& task, std::vector<double>& e,
    const std::function<double(std::size_t, const Vector&)>& trust) {
  const std::size_t n = learned_.size();
  // The future: the latest tasks seen (this one included), each worth tasks_left / |future|.
  remember(task);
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
    auto r = [&](const Vector& x, double q) { return reward(a, x, q); };
    double value = value_of_trial(posteriors_[a], task, seen_, others, r);
    for (int m = 2; m <= spec_.trials; m *= 2)
      value = std::max(value, value_of_trials(posteriors_[a], task, m, seen_, others, r) / m);
    e[a] += weight * value;
  }
}

std::size_t Explorer::remember(const Vector& task) {
  std::size_t slot = seen_.size();
  if (seen_.size() < static_cast<std::size_t>(std::max(1, spec_.future))) {
    seen_.push_back(task);
  } else {
    slot = seen_next_;
    seen_[slot] = task;
    seen_next_ = (seen_next_ + 1) % seen_.size();
  }
  return slot;
}

void Explorer::opportunistic(const Vector& task, std::vector<double>& e,
                             const std::function<double(std::size_t, const Vector&)>& trust) {
  const std::size_t n = learned_.size();
  const std::size_t slot = remember(task);
  const std::size_t m = seen_.size();
  tables_.resize(n);
  // E on each sample task is slope·q + intercept; a learned agent's q its posterior's.
  std::vector<std::vector<double>> slope(n, std::vector<double>(m));
  std::vector<std::vector<double>> intercept(n, std::vector<double>(m));
  std::vector<std::vector<double>> now(n, std::vector<double>(m));
  std::vector<std::vector<double>> others(n, std::vector<double>(m));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t k = 0; k < m; ++k) {
      const double rs = scenario_.reward.success(seen_[k]);
      const double rf = scenario_.reward.failure(seen_[k]);
      slope[a][k] = rs - rf;
      intercept[a][k] = rf - scenario_.agents[a].cost(seen_[k]);
    }
    if (!learned_[a]) {
      for (std::size_t k = 0; k < m; ++k)
        now[a][k] = slope[a][k] * trust(a, seen_[k]) + intercept[a][k];
      continue;
    }
    std::vector<LikelihoodTable>& t = tables_[a];
    if (slot < t.size()) {
      t[slot] = likelihood_table(posteriors_[a], task);
    } else {
      t.push_back(likelihood_table(posteriors_[a], task));
    }
  }
  // The E of now and of the future under the same model: a learned agent's posterior.
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    for (std::size_t k = 0; k < m; ++k) {
      double q = 1;
      for (int i = 0; i < posteriors_[a].dimensions(); ++i)
        q *= posteriors_[a].marginal(i).dot(tables_[a][k].predict[i]);
      now[a][k] = slope[a][k] * q + intercept[a][k];
    }
    e[a] = now[a][slot];
  }
  // Each sample task stands for 1/`future` of the tasks left, also while fewer have been seen.
  const double weight = std::max(0, tasks_left_ - 1) /
                        std::max(static_cast<double>(m), static_cast<double>(spec_.future));
  std::vector<double> net(m);
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    for (std::size_t k = 0; k < m; ++k) {
      others[a][k] = -std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < n; ++b) {
        if (b != a) others[a][k] = std::max(others[a][k], now[b][k]);
      }
    }
    const TrialValues v(posteriors_[a], tables_[a], slope[a], intercept[a], others[a]);
    const double here = weight * v.value(slot);
    // What the best trial among `patience` tasks to come would net (trial value less what it
    // costs against the best other), with the sample as their distribution: E[max of W draws].
    double wait = 0;
    if (spec_.patience > 0 && here > 0) {
      for (std::size_t k = 0; k < m; ++k) {
        const double cost = others[a][k] - now[a][k];
        net[k] = cost > 0 ? std::max(0.0, (k == slot ? here : weight * v.value(k)) - cost) : 0.0;
      }
      std::sort(net.begin(), net.end());
      const double w = spec_.patience, size = static_cast<double>(m);
      for (std::size_t j = 0; j < m; ++j) {
        const double below = std::pow(static_cast<double>(j + 1) / size, w) -
                             std::pow(static_cast<double>(j) / size, w);
        wait += net[j] * below;
      }
    }
    e[a] += std::max(0.0, here - wait);
  }
}

void Explorer::observe(std::size_t agent, const Vector& task, bool success) {
  if (agent >= learned_.size() || !learned_[agent]) return;
  if (refined_.empty()) {
    posteriors_[agent].observe(task, success);
  } else {
    refined_[agent].observe(task, success, posteriors_[agent], spec_.sweeps);
  }
}

}  // namespace trustalloc
