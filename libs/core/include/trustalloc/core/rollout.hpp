#pragma once
/// Rollout (Bertsekas' one-step lookahead over a base policy) for an exploring allocation rule
/// (docs/model.md, "Exploration"): what giving this task to each candidate agent is expected to
/// earn, this task and the next `horizon` ones together, when the allocation afterwards is greedy
/// on the posteriors as they will have learned. By Monte Carlo: each of `samples` draws takes every
/// learned agent's capability from its posterior (one grid point per dimension, from the
/// marginals) as the truth, a sequence of future tasks from the sample of tasks (uniformly, with
/// replacement), and the outcomes' uniforms; every candidate meets the same draws (common random
/// numbers). Along a draw the candidate takes this task, its outcome (drawn at the drawn
/// capability) is learned by a copy of the posteriors (the one-pass update,
/// CapabilityPosterior::observe), and each future task goes to the agent whose E under the
/// copies' predictive is the largest, whose outcome is learned in turn. The score is the sum of
/// the chosen agents' E at the drawn capabilities (not the drawn outcomes: the same mean, less
/// noise). A known agent's E is fixed per task. Pure; randomness only through the caller's Rng.
///
/// Usage:
///   RolloutTeam team{posteriors, slope, intercept, fixed};   // per agent, per sample task
///   std::vector<double> v = rollout_values(team, tasks, here, {0, 1}, 100, 32, rng);

#include "trustalloc/core/capability_posterior.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/types.hpp"

#include <cstddef>
#include <vector>

namespace trustalloc {

/// The team as a rollout sees it, over a sample of tasks.
struct RolloutTeam {
  /// Per agent: its capability posterior, or null for a known agent (its E fixed per task).
  std::vector<const CapabilityPosterior*> posterior;
  /// Per agent, per sample task: a learned agent's E at success probability q is
  /// slope·q + intercept; a known agent's E is `fixed`.
  std::vector<std::vector<double>> slope, intercept, fixed;
};

/// The policy a rollout follows after this task: greedy on the posteriors' predictive
/// (`quantile` 0), or patient Bayes-UCB as exploration.hpp's rule (a learned agent judged at the
/// `quantile` quantile of each marginal, by its predictive where a trial cheaper for its optimism
/// is likely among `patience` tasks to come, the sample of tasks as their distribution).
struct RolloutBase {
  double quantile = 0;
  int patience = 0;
};

/// Per candidate (agents' indices), the mean over `samples` draws of the E earned on task
/// `tasks[here]` given to it and on `horizon` future tasks drawn from `tasks`, allocated by
/// `base` on the posteriors as they learn along the draw (see above). `totals`, if given, gets
/// each candidate's E per draw (the means' terms, times `samples`).
std::vector<double> rollout_values(const RolloutTeam& team, const std::vector<Vector>& tasks,
                                   std::size_t here, const std::vector<std::size_t>& candidates,
                                   int horizon, int samples, Rng& rng, RolloutBase base = {},
                                   std::vector<std::vector<double>>* totals = nullptr);

}  // namespace trustalloc
