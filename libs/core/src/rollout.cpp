#include "trustalloc/core/rollout.hpp"

#include "trustalloc/core/trial_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trustalloc {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// One grid index per dimension, drawn from the marginals (as CapabilityPosterior::sample does).
std::vector<int> draw_cells(const CapabilityPosterior& p, Rng& rng) {
  std::vector<int> cells(p.dimensions());
  for (int i = 0; i < p.dimensions(); ++i) cells[i] = draw_cell(p.marginal(i), rng);
  return cells;
}

// The team's state along one draw: copies of the learned agents' marginals, and what the base
// policy reads from them (each cached with the version of the marginals it was computed from).
class Play {
 public:
  Play(const RolloutTeam& team, const std::vector<Vector>& tasks,
       const std::vector<std::vector<LikelihoodTable>>& tables, const RolloutBase& base)
      : team_(team), tasks_(tasks), tables_(tables), base_(base) {
    const std::size_t n = team.posterior.size(), m = tasks.size();
    w_.resize(n);
    high_.resize(n);
    mean_.assign(n, std::vector<double>(m));
    up_.assign(n, std::vector<double>(m));
    mean_at_.assign(n, std::vector<long>(m, -1));
    up_at_.assign(n, std::vector<long>(m, -1));
    high_at_.assign(n, -1);
    prices_.assign(n, std::vector<double>(m));
    sorted_.assign(n, std::vector<double>(m));
    prices_at_.assign(n, -1);
    version_.assign(n, 0);
  }

  // Back to the posteriors' marginals.
  void reset() {
    for (std::size_t a = 0; a < w_.size(); ++a) {
      if (!team_.posterior[a]) continue;
      w_[a].clear();
      for (int i = 0; i < team_.posterior[a]->dimensions(); ++i)
        w_[a].push_back(team_.posterior[a]->marginal(i));
      ++version_[a];
    }
    ++clock_;
  }

  void learn_outcome(std::size_t a, std::size_t k, bool success) {
    tabled_observe(w_[a], tables_[a][k], success);
    ++version_[a];
    ++clock_;
  }

  // The base policy's choice for task k.
  std::size_t choose(std::size_t k) {
    const std::size_t n = w_.size();
    std::size_t best = 0;
    double best_e = -kNone;
    for (std::size_t a = 0; a < n; ++a) {
      double e = 0;
      if (!team_.posterior[a]) {
        e = team_.fixed[a][k];
      } else if (base_.quantile <= 0) {
        e = mean(a, k);
      } else {
        e = up(a, k);
        if (base_.patience > 0 && waits(a, k)) e = mean(a, k);
      }
      if (e > best_e) {
        best_e = e;
        best = a;
      }
    }
    return best;
  }

 private:
  double mean(std::size_t a, std::size_t k) {
    if (!team_.posterior[a]) return team_.fixed[a][k];
    if (mean_at_[a][k] != version_[a]) {
      const double q = tabled_predictive(w_[a], tables_[a][k]);
      mean_[a][k] = team_.slope[a][k] * q + team_.intercept[a][k];
      mean_at_[a][k] = version_[a];
    }
    return mean_[a][k];
  }

  double up(std::size_t a, std::size_t k) {
    if (!team_.posterior[a]) return team_.fixed[a][k];
    if (up_at_[a][k] != version_[a]) {
      const CapabilityPosterior& p = *team_.posterior[a];
      if (high_at_[a] != version_[a]) {
        high_[a].resize(w_[a].size());
        for (std::size_t i = 0; i < w_[a].size(); ++i)
          high_[a][i] = marginal_quantile(p.grid(static_cast<int>(i)), w_[a][i], base_.quantile);
        high_at_[a] = version_[a];
      }
      double q = 1;
      for (std::size_t i = 0; i < w_[a].size(); ++i) q *= p.sigma(high_[a][i], tasks_[k][i]);
      up_[a][k] = team_.slope[a][k] * q + team_.intercept[a][k];
      up_at_[a][k] = version_[a];
    }
    return up_[a][k];
  }

  // exploration.cpp's price of a trial of learned agent a on task k.
  double price(std::size_t a, std::size_t k) {
    double other = -kNone;
    for (std::size_t b = 0; b < w_.size(); ++b) {
      if (b != a) other = std::max(other, up(b, k));
    }
    const double high = up(a, k), low = mean(a, k), gap = high - low;
    if (high <= other || !(gap > 0)) return kNone;
    return std::max(0.0, other - low) / gap;
  }

  // Whether learned agent a waits at task k for a cheaper trial (patient Bayes-UCB).
  bool waits(std::size_t a, std::size_t k) {
    const std::size_t m = tasks_.size();
    if (prices_at_[a] != clock_) {
      for (std::size_t j = 0; j < m; ++j) prices_[a][j] = price(a, j);
      sorted_[a] = prices_[a];
      std::sort(sorted_[a].begin(), sorted_[a].end());
      prices_at_[a] = clock_;
    }
    const double here = prices_[a][k];
    if (!std::isfinite(here) || !(here > 0)) return false;
    // Tasks with a lower price (task k itself is not among them).
    const auto cheaper =
        std::lower_bound(sorted_[a].begin(), sorted_[a].end(), here) - sorted_[a].begin();
    const double f = static_cast<double>(cheaper) / static_cast<double>(m);
    return std::pow(1.0 - f, base_.patience) < 0.5;
  }

  const RolloutTeam& team_;
  const std::vector<Vector>& tasks_;
  const std::vector<std::vector<LikelihoodTable>>& tables_;
  RolloutBase base_;
  std::vector<std::vector<Vector>> w_;  // per learned agent, per dimension
  std::vector<Vector> high_;            // per learned agent: the quantile point
  std::vector<std::vector<double>> mean_, up_, prices_, sorted_;
  std::vector<std::vector<long>> mean_at_, up_at_;
  std::vector<long> high_at_, prices_at_, version_;
  long clock_ = 0;  // any agent's marginals changed
};

}  // namespace

std::vector<double> rollout_values(const RolloutTeam& team, const std::vector<Vector>& tasks,
                                   std::size_t here, const std::vector<std::size_t>& candidates,
                                   int horizon, int samples, Rng& rng, RolloutBase base,
                                   std::vector<std::vector<double>>* totals) {
  const std::size_t n = team.posterior.size(), m = tasks.size();
  std::vector<double> values(candidates.size(), 0.0);
  if (totals) totals->assign(candidates.size(), std::vector<double>(std::max(0, samples)));
  if (samples <= 0 || m == 0) return values;
  // The likelihood of each sample task at each grid point, per learned agent.
  std::vector<std::vector<LikelihoodTable>> tables(n);
  for (std::size_t a = 0; a < n; ++a) {
    if (!team.posterior[a]) continue;
    for (const Vector& x : tasks) tables[a].push_back(likelihood_table(*team.posterior[a], x));
  }
  std::vector<std::vector<double>> truth(n, std::vector<double>(m));    // E at the drawn λ
  std::vector<std::vector<double>> success(n, std::vector<double>(m));  // P(success | drawn λ)
  std::vector<std::size_t> future(static_cast<std::size_t>(std::max(0, horizon)));
  std::vector<double> u(future.size() + 1);
  Play play(team, tasks, tables, base);
  for (int s = 0; s < samples; ++s) {
    for (std::size_t a = 0; a < n; ++a) {
      if (!team.posterior[a]) {
        truth[a] = team.fixed[a];
        continue;
      }
      const std::vector<int> cells = draw_cells(*team.posterior[a], rng);
      for (std::size_t k = 0; k < m; ++k) {
        double q = 1;
        for (std::size_t i = 0; i < cells.size(); ++i) q *= tables[a][k].predict[i][cells[i]];
        success[a][k] = q;
        truth[a][k] = team.slope[a][k] * q + team.intercept[a][k];
      }
    }
    for (std::size_t& k : future) k = rng.index(m);
    for (double& v : u) v = rng.uniform();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      play.reset();
      auto give = [&](std::size_t a, std::size_t k, double draw) {
        if (team.posterior[a]) play.learn_outcome(a, k, draw < success[a][k]);
        return truth[a][k];
      };
      double total = give(candidates[c], here, u[0]);
      for (std::size_t t = 0; t < future.size(); ++t)
        total += give(play.choose(future[t]), future[t], u[t + 1]);
      values[c] += total / samples;
      if (totals) (*totals)[c][s] = total;
    }
  }
  return values;
}

}  // namespace trustalloc
