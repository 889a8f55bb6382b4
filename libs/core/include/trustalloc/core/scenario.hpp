#pragma once
/// A simulation scenario: team, tasks, rewards, truth, and the methods to compare.
/// Built and validated by libs/config from YAML; plain values here.

#include "trustalloc/core/capacity.hpp"
#include "trustalloc/core/negotiation.hpp"
#include "trustalloc/core/outcome_model.hpp"
#include "trustalloc/core/reward.hpp"
#include "trustalloc/core/task_generator.hpp"
#include "trustalloc/core/trustee_model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace trustalloc {

/// One team member.
struct AgentSpec {
  std::string id;                     ///< unique name
  AgentKind kind = AgentKind::Robot;  ///< human or robot
  Vector capabilities;                ///< true capabilities λ (hidden from the allocator)
  LinearForm cost;                    ///< c^a = f_c(a, λ̄)
  Bounds belief;                      ///< the allocator's initial belief about this agent
  TrustModelSpec model;               ///< how that belief is read and learned
  /// What the threshold baseline takes this agent's capabilities to be; unset, its true
  /// capabilities (those of the run, when `simulate` draws them).
  std::optional<Vector> threshold_capabilities;
  /// In a team: how this agent judges every peer. Unset: humans use TeamSpec::natural (natural
  /// trust) unless humans_use_natural_trust is off; robots use each peer's `model`.
  std::optional<TrustModelSpec> judgement;
  /// In a team: the peers whose outcomes this agent observes and learns from (its own always).
  /// Unset: every peer. Partial observation is one way that agents come to disagree.
  std::optional<std::vector<std::string>> observes;
  /// With time (Scenario::time): this person's fatigue rates and starting fatigue; unset, they
  /// are drawn per run from the population (CapacityParams::rate_spread, f0_max). Humans only.
  std::optional<PersonTraits> person;
  /// With time: the nominal duration of this agent's tasks; unset, its kind's (TimeSpec).
  std::optional<DurationForm> duration;
};

/// One stretch of a shift with its own task rate.
struct LoadPhase {
  double minutes = 480.0;  ///< how long it lasts
  double mean_gap = 0.4;   ///< mean minutes between tasks (a Poisson stream); 0: none (a break)
};

/// Time and human capacity (docs/capacity.md). A scenario without it has instant tasks and
/// nobody tires, exactly as before time existed.
struct TimeSpec {
  std::vector<LoadPhase> phases = {LoadPhase{}};  ///< the shift, phase after phase
  double max_wait = 5.0;  ///< a task not started this many minutes after it arrived is missed
  DurationForm human{0.4, 1.2};    ///< nominal durations of humans' tasks
  DurationForm robot{0.15, 0.30};  ///< and robots'
  CapacityParams capacity;         ///< the capacity model
  int particles = 300;             ///< of each person's capacity filter
  double shadow_price = 0.5;       ///< φ of `capacity-shadow` methods without their own
  /// ρ: what a minute of an agent's time is worth (reward units). A queue-aware E is charged
  /// ρ × d₀, the nominal minutes the task claims of its assignee (a Lagrangian price on each
  /// agent's time: the opportunity cost of a queue under overload). 0: the myopic rule. Methods
  /// may set their own.
  double time_price = 0.0;
  double u_cap = 1.0;      ///< a human above this predicted workload is offered a task only when
  double f_cap = 1.0;      ///< every other E is negative; likewise above this fatigue (1: no cap)
  double u_target = 0.55;  ///< ties go to the human whose predicted U is closest to this
  double report_period = 0.0;      ///< minutes between a person's self-reports (0: none)
  double report_sd = 0.15;         ///< their noise
  double belief_offset_at = -1.0;  ///< minute of the belief-offset metric (< 0: shift's end)
  double tired_at = 0.5;  ///< a person counts as tired from this F on (detection-delay metric)
  /// The team's coordinator allocates with the queues it knows and the capacity its people
  /// report (`simulate`'s capacity-reported), or capacity-blind (`trust`).
  bool team_uses_capacity = true;

  /// The shift's length: the phases' sum.
  double shift_minutes() const {
    double t = 0;
    for (const auto& p : phases) t += p.minutes;
    return t;
  }
};

/// How agents exchange what they know before the coordinator decides.
enum class Protocol {
  Predict,  ///< agents publish belief snapshots; the coordinator evaluates their preferences
  Ask,      ///< every agent answers every announced task with its preference
};

/// Settings of a distributed team (ignored by `simulate`).
struct TeamSpec {
  bool humans_use_natural_trust = true;  ///< humans judge by natural trust (Algorithm 1)
  NaturalTrustParams natural;            ///< β, ζ of human trustors without their own judgement
  int max_in_flight = 1;                 ///< decided, unfinished tasks at once (1 = lockstep)
  /// Outcomes an agent's view may lag behind the ledger when a task is decided (0: none, so
  /// with max_in_flight = 1 the team decides exactly as the central simulator).
  int staleness = 0;
  Protocol protocol = Protocol::Predict;  ///< how preferences reach the coordinator
  /// Lockstep (replicates_beliefs): the coordinator learns every agent's beliefs from the
  /// results itself and the agents' published beliefs check it (true), or every decision waits
  /// for every agent's published beliefs (false).
  bool replicate_beliefs = true;
  double decision_timeout = 2.0;  ///< seconds to wait for every agent before deciding
  /// Seconds after an agent's liveliness is lost before the tasks it holds are reallocated.
  double reallocation_grace = 1.0;
  /// When the agents' preferred assignees differ: negotiate (enabled) or apply the fallback rule.
  negotiation::Settings negotiation;
  /// `team run` also starts a hot-standby coordinator (it always does when a fault kills the
  /// coordinator).
  bool standby_coordinator = false;
};

/// How an allocation rule over trust explores (docs/model.md, "Exploration").
enum class ExplorationRule {
  None,      ///< greedy: the largest E with today's trust
  Thompson,  ///< posterior sampling: each learned agent judged at a draw of its capability
  Voi,       ///< greedy E plus the value of the trial's information over the tasks left
  /// Voi where a trial is cheapest: its value counts only by how much it beats the best trial
  /// of the agent among `patience` tasks to come
  Opportunistic,
  /// Bayes-UCB: each learned agent judged at an upper quantile of its capability posterior,
  /// unless a trial cheaper for its optimism is likely among `patience` tasks to come
  BayesUcb,
  /// information-directed sampling: the choice (a mix of two agents) minimising
  /// (expected regret)² / information about which agent is best for the task
  Ids,
};

/// BayesUcb's `rollout:` (rollout.hpp). Where the choice is contested (a learned agent's
/// optimistic E above the best predictive E of another), the candidates are compared by rollout:
/// each one's E on this task and on `horizon` tasks to come, allocated by the base policy on the
/// posteriors as they learn, over `samples` draws; on tasks [`start`, `start` + `tasks`) of a
/// run (`tasks` 0: to the end).
struct RolloutSpec {
  int horizon = 0;  ///< 0: no rollout
  int samples = 32;
  int start = 0;
  int tasks = 0;
  /// The policy the rollout follows after this task: this rule (patient Bayes-UCB, false) or
  /// greedy on the predictive (true).
  bool greedy = false;
  /// The rollout replaces the rule's choice only by a candidate better by more than this many
  /// standard errors of the difference (over the draws).
  double margin = 0;
  /// The rollout only weighs the rule's choice against the greedy one (a trial may be vetoed,
  /// none added).
  bool veto = false;
};

/// `allocation.exploration`: the rule and its parameters.
struct ExplorationSpec {
  ExplorationRule rule = ExplorationRule::None;
  int cells = 50;     ///< grid points per dimension of a capability posterior
  double eta = 0.02;  ///< its likelihood's width, P(success | λ) = Π σ((λ_i − λ̄_i)/η)
  int future = 50;    ///< Voi: tasks sampled (the latest seen) to value a trial over
  int horizon = 0;    ///< Voi: tasks left at the start (0: the scenario's tasks per run)
  /// The posterior reads a task at its bin's centre (the bound fit's evidence), or where it is.
  bool binned = true;
  /// Passes of expectation propagation over the failures after each outcome (0: one pass,
  /// each failure's blame fixed when it is seen; capability_ep.hpp).
  int sweeps = 0;
  /// With sweeps: the failures revisited, the latest (an older one's blame kept as it last was;
  /// capability_ep.hpp), so that an outcome costs the same however long the team works; 0: all.
  int window = 256;
  /// Voi: the most trials a trial's value is taken over (KG(*)): the best of
  /// value(m trials) / m over m = 1, 2, 4, … up to this (1: one trial, the knowledge gradient).
  int trials = 1;
  /// Opportunistic and BayesUcb: how many tasks a trial may wait for a cheaper one (0: none;
  /// Opportunistic is then Voi).
  int patience = 10;
  /// BayesUcb: the quantile of each dimension's marginal an agent is judged at (0: Kaufmann's
  /// schedule 1 − 1/(t (log N)^`log_power`), t the task's number from 1, N the tasks per run).
  double quantile = 0.8;
  double log_power = 0;
  /// How a known agent (update none) is judged: by its trust, as greedy allocation judges it
  /// (false), or by the predictive of its belief under the rules' likelihood (true: its bounds a
  /// uniform prior on the grid, P(success | λ) = Π σ((λ_i − λ̄_i)/η)), so that the agents the
  /// rule learns and those it does not are weighed by one model (`known: predictive`).
  bool known_predictive = false;
  /// Ids: draws from the posteriors per task.
  int samples = 200;
  /// BayesUcb: where the choice is contested, the candidates compared by rollout (RolloutSpec).
  RolloutSpec rollout;
};

/// An allocation method to compare.
enum class MethodKind {
  Trust,      ///< expected total reward with the allocator's belief
  Random,     ///< uniformly at random
  Threshold,  ///< capability threshold (Tsarouchi et al. 2017)
  Oracle,     ///< expected total reward with the true success probabilities
  // Peers (docs/model.md), for the agents the scenario learns (the others keep their belief):
  Beta,        ///< Beta reputation: successes and failures per agent, requirements ignored
  Logistic,    ///< Bayesian logistic regression of success on [1, λ̄], Laplace, plug-in
  LogisticTs,  ///< the same with Thompson sampling (a posterior draw per task and agent)
  // With time only (Scenario::time):
  Queue,               ///< Trust that knows queues and waits: E = 0 past max_wait
  CapacityPopulation,  ///< Queue with fatigue estimated at the population's rates
  Capacity,            ///< Queue with each person's capacity filter (F, m_λ, m_μ)
  CapacityShadow,      ///< Capacity with a shadow price on the fatigue a task adds
  /// The team's coordinator: allocates with what each person's filter reports after each task
  /// (U, F̂ and its spread) and the queues it knows of (WorkView); learns from outcomes raw.
  CapacityReported,
  /// The oracle that rolls each choice out over the next tasks (the actual ones) with the true
  /// model, expected durations and outcomes, the myopic oracle deciding them.
  OracleLookahead,
};

/// True for the methods that estimate human capacity.
inline bool estimates_capacity(MethodKind k) {
  return k == MethodKind::CapacityPopulation || k == MethodKind::Capacity ||
         k == MethodKind::CapacityShadow || k == MethodKind::CapacityReported;
}

/// True for the queue-aware methods, which charge the time price (TimeSpec::time_price).
inline bool prices_time(MethodKind k) {
  return k == MethodKind::Queue || k == MethodKind::Oracle || estimates_capacity(k);
}

/// True for the methods that learn from fatigue-normalised evidence (docs/capacity.md).
inline bool normalises_evidence(MethodKind k) {
  return k == MethodKind::CapacityPopulation || k == MethodKind::Capacity ||
         k == MethodKind::CapacityShadow;
}

/// A named method and its options.
struct MethodSpec {
  std::string name;                      ///< as reported
  MethodKind kind = MethodKind::Trust;   ///< the rule
  std::vector<Vector> threshold_offset;  ///< Threshold: offset per agent added to its capabilities
  /// Trust: replaces the learning rule of every agent that learns from bins (Fit or Adam), so
  /// that the published Adam procedure can run beside the exact fit on the same draws.
  std::optional<UpdateRule> learning;
  /// CapacityShadow: φ (default TimeSpec::shadow_price).
  std::optional<double> shadow_price;
  /// The queue-aware methods (queue, capacity…, oracle): ρ (default TimeSpec::time_price).
  std::optional<double> time_price;
  /// OracleLookahead: how many of the next tasks each choice is rolled out over.
  int horizon = 20;
  /// Trust: how it explores (unset: the scenario's allocation.exploration).
  std::optional<ExplorationRule> exploration;
  /// Trust: the rule's parameters when the method gives any (`exploration: {rule, …}`), the
  /// scenario's allocation.exploration for those it does not (unset: allocation.exploration's).
  std::optional<ExplorationSpec> exploration_spec;
  /// Trust, exploring: its posteriors also see every other learned agent's outcome on every task
  /// (drawn apart from the chosen one's), as if trials cost nothing — a reference, not a method
  /// a team could run (`information: full`; docs/model.md, "Exploration").
  bool full_information = false;

  /// A method with default options.
  static MethodSpec of(std::string name, MethodKind kind) {
    MethodSpec m;
    m.name = std::move(name);
    m.kind = kind;
    return m;
  }
};

/// Settings of `trustalloc converge`.
struct ConvergenceSpec {
  std::size_t trustee = 0;       ///< index of the agent whose bounds are learned
  int tasks = 800;               ///< default number of observed tasks
  std::vector<int> checkpoints;  ///< task counts to report (e.g. 5, 15, 400, 800)
};

/// A complete scenario.
struct Scenario {
  std::string name;                          ///< short name, reported in results
  std::string description;                   ///< one line for people
  int dimensions = 2;                        ///< n
  std::vector<std::string> dimension_names;  ///< optional: what each dimension measures
  /// The task sources the coordinator takes requests from (TaskRequest::source); a request from
  /// any other is rejected (Rejection::UnknownSource). The team's own task-source by default.
  std::vector<std::string> task_sources{"task-source"};
  /// Optional, with a task list: what each task of the list is (shown to a person), by position.
  std::vector<std::string> task_descriptions;
  /// Tasks in each run; 0: open-ended (`tasks.count` left out), a team that takes tasks until it
  /// is stopped (open_ended()).
  int tasks_per_run = 500;
  int runs = 10;                                    ///< default number of runs
  std::uint64_t seed = 1;                           ///< default seed
  TaskGenerator tasks = TaskGenerator::uniform(2);  ///< task distribution
  OutcomeModel outcome;                             ///< the truth
  RewardModel reward;                               ///< r_s, r_f
  double tolerance = 0.0;                           ///< α
  ExplorationSpec exploration;                      ///< allocation.exploration
  std::vector<AgentSpec> agents;                    ///< the team
  std::vector<MethodSpec> methods;                  ///< what `simulate` compares
  std::optional<ConvergenceSpec> convergence;       ///< what `converge` learns
  TeamSpec team;                                    ///< what `team run` and the services use
  std::optional<TimeSpec> time;                     ///< tasks take time, people tire

  /// Index of the agent called `id`, or agents.size() when there is none.
  std::size_t agent_index(const std::string& id) const;
  /// No task count: the team runs until it is stopped, and finished tasks leave memory.
  bool open_ended() const { return tasks_per_run == 0; }
};

}  // namespace trustalloc
