#pragma once
/// The exploring allocation rules (docs/model.md, "Exploration") as one piece: `simulate`'s trust
/// methods and the team's coordinator run the same code on the same draws, so that a team
/// explores as the simulator does. It holds a capability posterior per agent the scenario learns
/// (an update rule other than none) and replaces those agents' E before the choice: Thompson
/// sampling judges each at one draw of its capability; Bayes-UCB at an upper quantile of each
/// dimension's marginal (by its predictive where a trial cheaper for its optimism is likely
/// soon); value of information by its posterior's predictive plus what trying it
/// on this task is worth over the tasks left (opportunistic: only by what that beats the best
/// trial soon to come); with `known: predictive` a known agent by its belief's predictive under
/// the same likelihood rather than by its trust; IDS makes its own choice, from draws of every
/// posterior, and sets the learned agents' E so that the allocation takes it.
///
/// Usage:
///   Explorer x(scenario, ExplorationRule::Thompson, exploration_seed(seed, run));
///   x.adjust(task, e, [&](std::size_t a, const Vector& t) { return trust_in(a, t); });
///   ... allocate on e ...;  x.decided();  x.observe(chosen, task, success);

#include "trustalloc/core/capability_ep.hpp"
#include "trustalloc/core/capability_posterior.hpp"
#include "trustalloc/core/random.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/core/trial_values.hpp"

#include <functional>
#include <vector>

namespace trustalloc {

class Explorer {
 public:
  /// `scenario` is referenced and must outlive this; `seed` fixes Thompson sampling's draws.
  /// The rule's parameters are the scenario's allocation.exploration.
  Explorer(const Scenario& scenario, ExplorationRule rule, std::uint64_t seed);
  /// The same with the rule and its parameters given (a method's own).
  Explorer(const Scenario& scenario, const ExplorationSpec& spec, std::uint64_t seed);

  ExplorationRule rule() const { return rule_; }
  bool learned(std::size_t agent) const { return learned_[agent]; }
  /// Whether adjust() writes agent `agent`'s E: a learned agent's, and with `known: predictive`
  /// every agent's.
  bool judges(std::size_t agent) const { return learned_[agent] || spec_.known_predictive; }
  /// Writes the rule's E of each agent it judges for `task` into `e` (one per agent; the others
  /// keep theirs). `trust(a, x)`: today's trust in a known agent a on task x (for the future
  /// tasks the rules look at; with `known: predictive` its belief's predictive instead).
  void adjust(const Vector& task, std::vector<double>& e,
              const std::function<double(std::size_t, const Vector&)>& trust);
  /// A task was decided: one fewer left.
  void decided() {
    --tasks_left_;
    ++tasks_seen_;
  }
  /// Agent `agent`'s outcome on `task` (ignored for an agent the scenario does not learn).
  void observe(std::size_t agent, const Vector& task, bool success);
  /// The posterior about agent `agent`'s capability (meaningful for a learned agent).
  const CapabilityPosterior& posterior(std::size_t agent) const { return posteriors_[agent]; }

 private:
  double reward(std::size_t agent, const Vector& task, double q) const;
  void value_of_information(const Vector& task, std::vector<double>& e,
                            const std::function<double(std::size_t, const Vector&)>& trust);
  void opportunistic(const Vector& task, std::vector<double>& e,
                     const std::function<double(std::size_t, const Vector&)>& trust);
  void bayes_ucb(const Vector& task, std::vector<double>& e,
                 const std::function<double(std::size_t, const Vector&)>& trust);
  double ucb_level() const;
  /// Rollout (`rollout.horizon` > 0): where the choice is contested, the candidate with the
  /// larger rollout value takes the task (rollout.hpp).
  void rollout(const Vector& task, std::vector<double>& e,
               const std::function<double(std::size_t, const Vector&)>& trust);
  void ids(const Vector& task, std::vector<double>& e);
  /// Adds `task` to the sample of the future (a ring of the latest); returns its slot.
  std::size_t remember(const Vector& task);

  const Scenario& scenario_;
  ExplorationSpec spec_;
  ExplorationRule rule_;
  Rng rng_;
  std::vector<bool> learned_;
  std::vector<CapabilityPosterior> posteriors_;       // per agent
  std::vector<CapabilityEp> refined_;                 // per agent, with spec_.sweeps > 0
  std::vector<Vector> seen_;                          // the latest tasks (a ring)
  std::vector<std::vector<LikelihoodTable>> tables_;  // Opportunistic: per agent, per seen_
  /// Patient Bayes-UCB's optimistic and predictive E per agent and sample slot, between tasks
  /// (a known agent's from `trust`, which must not change while the agent is known).
  struct UcbCache {
    double level = -1;         // the quantile the rows were computed at
    std::vector<bool> stale;   // per agent: its posterior moved since its row was computed
    std::vector<Vector> high;  // per agent: its optimistic point
    std::vector<std::vector<double>> up, mean;  // per agent, per slot of seen_
  } ucb_cache_;
  /// Value of information: per learned agent, the sigma table of each sample slot on its grid.
  std::vector<std::vector<std::vector<Vector>>> voi_tables_;
  std::size_t seen_next_ = 0;
  std::size_t slot_ = 0;  // where remember() put the latest task
  int tasks_left_ = 0;
  int tasks_seen_ = 0;
};

}  // namespace trustalloc
