#include "trustalloc/core/exploration.hpp"

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/rollout.hpp"
#include "trustalloc/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trustalloc {

namespace {

// An E no real one reaches: IDS's choice (or, negated, every learned agent but it).
constexpr double kChosen = 1e12;

// Per sample task k, the largest and the second largest of value(b, k) over the agents b, and
// whose the largest is: the best E of every agent but a in O(1), the same maximum as a loop over
// b ≠ a (−∞ with no other agent).
class BestOthers {
 public:
  template <class Value>
  BestOthers(std::size_t n, std::size_t m, Value value)
      : first_(m, -kInf), second_(m, -kInf), leader_(m, n) {
    for (std::size_t k = 0; k < m; ++k) {
      for (std::size_t b = 0; b < n; ++b) {
        const double v = value(b, k);
        if (v > first_[k]) {
          second_[k] = first_[k];
          first_[k] = v;
          leader_[k] = b;
        } else if (v > second_[k]) {
          second_[k] = v;
        }
      }
    }
  }
  double except(std::size_t a, std::size_t k) const {
    return leader_[k] == a ? second_[k] : first_[k];
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> first_, second_;
  std::vector<std::size_t> leader_;
};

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
    if (x.sweeps > 0) refined_.emplace_back(posteriors_.back(), x.window);
  }
  tasks_left_ = x.horizon > 0 ? x.horizon : scenario.tasks_per_run;
}

double Explorer::reward(std::size_t agent, const Vector& task, double q) const {
  return expected_total_reward(q, scenario_.reward.success(task), scenario_.reward.failure(task),
                               scenario_.agents[agent].cost(task));
}

void Explorer::adjust(const Vector& task, std::vector<double>& e,
                      const std::function<double(std::size_t, const Vector&)>& given) {
  // `known: predictive`: a known agent judged by its belief's predictive, here and on the sample
  // tasks the rules look at, instead of the caller's trust.
  const std::function<double(std::size_t, const Vector&)> predictive = [&](std::size_t a,
                                                                           const Vector& x) {
    return learned_[a] ? given(a, x) : posteriors_[a].predictive(x);
  };
  const auto& trust = spec_.known_predictive ? predictive : given;
  if (spec_.known_predictive) {
    for (std::size_t a = 0; a < learned_.size(); ++a) {
      if (!learned_[a]) e[a] = reward(a, task, posteriors_[a].predictive(task));
    }
  }
  if (rule_ == ExplorationRule::Thompson) {
    for (std::size_t a = 0; a < learned_.size(); ++a) {
      if (!learned_[a]) continue;
      e[a] = reward(a, task, posteriors_[a].likelihood(posteriors_[a].sample(rng_), task));
    }
  } else if (rule_ == ExplorationRule::Voi) {
    value_of_information(task, e, trust);
  } else if (rule_ == ExplorationRule::Opportunistic) {
    opportunistic(task, e, trust);
  } else if (rule_ == ExplorationRule::BayesUcb) {
    bayes_ucb(task, e, trust);
    if (spec_.rollout.horizon > 0) rollout(task, e, trust);
  } else if (rule_ == ExplorationRule::Ids) {
    ids(task, e);
  }
}

double Explorer::ucb_level() const {
  double level = spec_.quantile;
  if (level <= 0) {
    const double t = tasks_seen_ + 1.0;
    const double n = std::max(3, scenario_.tasks_per_run);
    level = 1.0 - 1.0 / (t * std::pow(std::log(n), spec_.log_power));
  }
  return std::clamp(level, 0.0, 1.0);
}

void Explorer::bayes_ucb(const Vector& task, std::vector<double>& e,
                         const std::function<double(std::size_t, const Vector&)>& trust) {
  const std::size_t n = learned_.size();
  const double level = ucb_level();
  if (spec_.patience <= 0) {
    for (std::size_t a = 0; a < n; ++a) {
      if (!learned_[a]) continue;
      const CapabilityPosterior& p = posteriors_[a];
      e[a] = reward(a, task, p.likelihood(p.quantile(level), task));
    }
    return;
  }
  // On every sample task (the latest seen, this one included): each agent's optimistic E and its
  // predictive E (a known agent's E both; at this task the caller's). They are kept from task to
  // task: an agent's row changes only when it learns an outcome (or the quantile moves), a
  // column only when its slot takes a new task, so a decision reads n + m predictives, not n·m.
  const std::size_t slot = remember(task);
  const std::size_t m = seen_.size();
  if (level != ucb_cache_.level) {
    ucb_cache_.level = level;
    ucb_cache_.stale.assign(n, true);
  }
  ucb_cache_.up.resize(n);
  ucb_cache_.mean.resize(n);
  ucb_cache_.high.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<double>& up = ucb_cache_.up[a];
    std::vector<double>& mean = ucb_cache_.mean[a];
    up.resize(m);
    mean.resize(m);
    const CapabilityPosterior& p = posteriors_[a];
    const bool whole = learned_[a] && ucb_cache_.stale[a];
    if (whole) {
      ucb_cache_.high[a] = p.quantile(level);
      ucb_cache_.stale[a] = false;
    }
    for (std::size_t k = whole ? 0 : slot; k < (whole ? m : slot + 1); ++k) {
      const Vector& x = seen_[k];
      if (learned_[a]) {
        up[k] = reward(a, x, p.likelihood(ucb_cache_.high[a], x));
        mean[k] = reward(a, x, p.predictive(x));
      } else {  // what it is once this is no longer the task at hand
        up[k] = mean[k] = reward(a, x, trust(a, x));
      }
    }
  }
  auto up = [&](std::size_t a, std::size_t k) {
    return !learned_[a] && k == slot ? e[a] : ucb_cache_.up[a][k];
  };
  auto mean = [&](std::size_t a, std::size_t k) {
    return !learned_[a] && k == slot ? e[a] : ucb_cache_.mean[a][k];
  };
  const BestOthers best_up(n, m, up);
  // Agent a on task k is tried when its optimistic E is the best. The trial's price: what its
  // predictive E falls short of the best other's optimistic one, per unit of its optimism (what
  // it costs for what it may show); 0 where it is the best even by its predictive; infinite
  // where it is not tried or nothing is uncertain.
  const double none = std::numeric_limits<double>::infinity();
  auto price = [&](std::size_t a, std::size_t k) {
    const double other = best_up.except(a, k);
    const double gap = up(a, k) - mean(a, k);
    if (up(a, k) <= other || !(gap > 0)) return none;
    return std::max(0.0, other - mean(a, k)) / gap;
  };
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    e[a] = up(a, slot);
    const double here = price(a, slot);
    if (!std::isfinite(here) || !(here > 0)) continue;
    // Wait (judge by the predictive) when a cheaper trial is more likely than not among
    // `patience` tasks to come, the sample as their distribution.
    int cheaper = 0;
    for (std::size_t k = 0; k < m; ++k) {
      if (k != slot && price(a, k) < here) ++cheaper;
    }
    const double f = static_cast<double>(cheaper) / static_cast<double>(m);
    if (std::pow(1.0 - f, spec_.patience) < 0.5) e[a] = mean(a, slot);
  }
}

void Explorer::rollout(const Vector& task, std::vector<double>& e,
                       const std::function<double(std::size_t, const Vector&)>& trust) {
  const int from = spec_.rollout.start, to = spec_.rollout.start + spec_.rollout.tasks;
  if (tasks_seen_ < from || (spec_.rollout.tasks > 0 && tasks_seen_ >= to)) return;
  const int horizon = std::min(spec_.rollout.horizon, tasks_left_ - 1);
  if (horizon <= 0) return;
  const std::size_t n = learned_.size();
  // Each agent's predictive E and optimistic E (a known agent's E both).
  std::vector<double> mean(n), up(n);
  const double level = ucb_level();
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) {
      mean[a] = up[a] = e[a];
      continue;
    }
    const CapabilityPosterior& p = posteriors_[a];
    mean[a] = reward(a, task, p.predictive(task));
    up[a] = reward(a, task, p.likelihood(p.quantile(level), task));
  }
  std::size_t greedy = 0, chosen = 0;
  for (std::size_t a = 1; a < n; ++a) {
    if (mean[a] > mean[greedy]) greedy = a;
    if (e[a] > e[chosen]) chosen = a;
  }
  // The candidates, the rule's own choice first: the greedy agent (the largest predictive E) and
  // every learned agent whose optimistic E is above it (with `veto`: the greedy agent only). The
  // rollout takes another than the rule's only where it is better by more than `rollout.margin`
  // standard errors of the difference.
  std::vector<std::size_t> candidates = {chosen};
  for (std::size_t a = 0; a < n; ++a) {
    if (a == chosen) continue;
    if (a == greedy || (!spec_.rollout.veto && learned_[a] && up[a] > mean[greedy]))
      candidates.push_back(a);
  }
  if (candidates.size() < 2) return;
  // The sample of the future, this task in it (patient Bayes-UCB has put it there).
  const std::size_t slot = spec_.patience > 0 ? slot_ : remember(task);
  const std::size_t m = seen_.size();
  RolloutTeam team;
  team.posterior.resize(n, nullptr);
  team.slope.assign(n, std::vector<double>(m));
  team.intercept.assign(n, std::vector<double>(m));
  team.fixed.assign(n, std::vector<double>(m));
  for (std::size_t a = 0; a < n; ++a) {
    if (learned_[a]) team.posterior[a] = &posteriors_[a];
    for (std::size_t k = 0; k < m; ++k) {
      const Vector& x = seen_[k];
      const double rs = scenario_.reward.success(x), rf = scenario_.reward.failure(x);
      team.slope[a][k] = rs - rf;
      team.intercept[a][k] = rf - scenario_.agents[a].cost(x);
      if (!learned_[a]) team.fixed[a][k] = k == slot ? mean[a] : reward(a, x, trust(a, x));
    }
  }
  RolloutBase base;
  if (!spec_.rollout.greedy) base = {level, spec_.patience};
  std::vector<std::vector<double>> totals;
  const std::vector<double> values = rollout_values(team, seen_, slot, candidates, horizon,
                                                    spec_.rollout.samples, rng_, base, &totals);
  const int draws = spec_.rollout.samples;
  std::size_t best = 0;
  for (std::size_t c = 1; c < candidates.size(); ++c) {
    double sum = 0, squares = 0;
    for (int k = 0; k < draws; ++k) {
      const double d = totals[c][k] - totals[0][k];
      sum += d;
      squares += d * d;
    }
    const double mean_d = sum / draws;
    const double se = std::sqrt(std::max(0.0, squares / draws - mean_d * mean_d) / draws);
    if (!(mean_d > 0)) continue;
    const double z = se > 0 ? mean_d / se : std::numeric_limits<double>::infinity();
    if (z > spec_.rollout.margin && values[c] > values[best]) best = c;
  }
  if (best == 0) return;  // the rule's choice stands
  chosen = candidates[best];
  for (std::size_t a = 0; a < n; ++a) {
    if (learned_[a]) e[a] = a == chosen ? kChosen : -kChosen;
  }
}

namespace {

// The p in [0, 1] minimising (p Δi + (1 − p) Δj)² / (p gi + (1 − p) gj) and that ratio: an end,
// or where the derivative vanishes, p = Δj / (Δi − Δj) − 2 gj / (gi − gj).
std::pair<double, double> best_mix(double di, double dj, double gi, double gj) {
  auto ratio = [&](double p) {
    const double d = p * di + (1 - p) * dj, g = p * gi + (1 - p) * gj;
    return g > 0 ? d * d / g : std::numeric_limits<double>::infinity();
  };
  std::pair<double, double> best{1.0, ratio(1.0)};
  std::vector<double> at = {0.0};
  if (di != dj && gi != gj) at.push_back(std::clamp(dj / (di - dj) - 2 * gj / (gi - gj), 0.0, 1.0));
  for (double p : at) {
    if (const double r = ratio(p); r < best.second) best = {p, r};
  }
  return best;
}

}  // namespace

void Explorer::ids(const Vector& task, std::vector<double>& e) {
  const std::size_t n = learned_.size();
  const int m = std::max(2, spec_.samples);
  // Each agent's E at each joint draw (a known agent's is its E), and which agent is best there.
  std::vector<std::vector<double>> draws(n, std::vector<double>(m));
  for (std::size_t a = 0; a < n; ++a) {
    for (int s = 0; s < m; ++s) {
      const CapabilityPosterior& p = posteriors_[a];
      draws[a][s] = learned_[a] ? reward(a, task, p.likelihood(p.sample(rng_), task)) : e[a];
    }
  }
  std::vector<std::size_t> best(m, 0);
  double best_mean = 0;
  for (int s = 0; s < m; ++s) {
    for (std::size_t a = 1; a < n; ++a) {
      if (draws[a][s] > draws[best[s]][s]) best[s] = a;
    }
    best_mean += draws[best[s]][s] / m;
  }
  // Δ_a = E[max_b E_b] − E[E_a]; g_a = Σ_{a*} P(a*) (E[E_a | a*] − E[E_a])² (variance-based).
  std::vector<double> regret(n), gain(n, 0.0), mean(n, 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    for (int s = 0; s < m; ++s) mean[a] += draws[a][s] / m;
    regret[a] = std::max(0.0, best_mean - mean[a]);
    for (std::size_t star = 0; star < n; ++star) {
      double sum = 0;
      int count = 0;
      for (int s = 0; s < m; ++s) {
        if (best[s] != star) continue;
        sum += draws[a][s];
        ++count;
      }
      if (count == 0) continue;
      const double d = sum / count - mean[a];
      gain[a] += static_cast<double>(count) / m * d * d;
    }
  }
  // The choice: the greedy one (the largest mean) unless a mix of two has a finite ratio.
  std::size_t chosen = 0;
  for (std::size_t a = 1; a < n; ++a) {
    if (mean[a] > mean[chosen]) chosen = a;
  }
  double ratio = regret[chosen] <= 0 ? 0.0 : std::numeric_limits<double>::infinity();
  std::size_t first = chosen, second = chosen;
  double p_first = 1;
  for (std::size_t i = 0; i < n && ratio > 0; ++i) {
    for (std::size_t j = i; j < n; ++j) {
      const auto [p, r] = best_mix(regret[i], regret[j], gain[i], gain[j]);
      if (r < ratio) {
        ratio = r;
        first = i;
        second = j;
        p_first = p;
      }
    }
  }
  if (std::isfinite(ratio)) {
    chosen = first == second || rng_.uniform() < p_first ? first : second;
  }
  // The allocation then takes `chosen`: a learned agent far above the rest, or all far below.
  for (std::size_t a = 0; a < n; ++a) {
    if (learned_[a]) e[a] = a == chosen ? kChosen : -kChosen;
  }
}

void Explorer::value_of_information(
    const Vector& task, std::vector<double>& e,
    const std::function<double(std::size_t, const Vector&)>& trust) {
  const std::size_t n = learned_.size();
  // The future: the latest tasks seen (this one included), each worth tasks_left / |future|.
  const std::size_t slot = remember(task);
  const std::size_t m = seen_.size();
  // A learned agent's sigma tables of the sample tasks, on its grid: a slot's computed once, when
  // it takes its task; the posteriors before and after a trial all read them.
  voi_tables_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    voi_tables_[a].resize(m);
    voi_tables_[a][slot] = posteriors_[a].sigma_table(task);
  }
  std::vector<std::vector<double>> now(n, std::vector<double>(m));
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t k = 0; k < m; ++k) {
      const double q =
          learned_[a] ? posteriors_[a].predictive_from(voi_tables_[a][k]) : trust(a, seen_[k]);
      now[a][k] = reward(a, seen_[k], q);
    }
  }
  // The E of now and of the future under the same model: a learned agent's posterior.
  for (std::size_t a = 0; a < n; ++a) {
    if (learned_[a]) e[a] = now[a][slot];
  }
  const double weight = std::max(0, tasks_left_ - 1) / static_cast<double>(m);
  const BestOthers best_now(n, m, [&](std::size_t b, std::size_t k) { return now[b][k]; });
  std::vector<double> others(m);
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    for (std::size_t k = 0; k < m; ++k) others[k] = best_now.except(a, k);
    auto r = [&](const Vector& x, double q) { return reward(a, x, q); };
    const auto* tables = &voi_tables_[a];
    double value = value_of_trial(posteriors_[a], task, seen_, others, r, tables);
    for (int t = 2; t <= spec_.trials; t *= 2) {
      value =
          std::max(value, value_of_trials(posteriors_[a], task, t, seen_, others, r, tables) / t);
    }
    e[a] += weight * value;
  }
}

std::size_t Explorer::remember(const Vector& task) {
  if (seen_.size() < static_cast<std::size_t>(std::max(1, spec_.future))) {
    slot_ = seen_.size();
    seen_.push_back(task);
  } else {
    slot_ = seen_next_;
    seen_[slot_] = task;
    seen_next_ = (seen_next_ + 1) % seen_.size();
  }
  return slot_;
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
  const BestOthers best_now(n, m, [&](std::size_t b, std::size_t k) { return now[b][k]; });
  for (std::size_t a = 0; a < n; ++a) {
    if (!learned_[a]) continue;
    for (std::size_t k = 0; k < m; ++k) others[a][k] = best_now.except(a, k);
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
  if (agent < ucb_cache_.stale.size()) ucb_cache_.stale[agent] = true;
  if (refined_.empty()) {
    posteriors_[agent].observe(task, success);
  } else {
    refined_[agent].observe(task, success, posteriors_[agent], spec_.sweeps);
  }
}

}  // namespace trustalloc
