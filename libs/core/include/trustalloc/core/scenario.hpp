#pragma once
/// A simulation scenario: team, tasks, rewards, truth, and the methods to compare.
/// Built and validated by libs/config from YAML; plain values here.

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
  Vector threshold_capabilities;  ///< what the threshold baseline takes this agent's capabilities
                                  ///< to be
  /// In a team: how this agent judges every peer. Unset: humans use TeamSpec::natural (natural
  /// trust) unless humans_use_natural_trust is off; robots use each peer's `model`.
  std::optional<TrustModelSpec> judgement;
  /// In a team: the peers whose outcomes this agent observes and learns from (its own always).
  /// Unset: every peer. Partial observation is one way that agents come to disagree.
  std::optional<std::vector<std::string>> observes;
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
  double decision_timeout = 2.0;          ///< seconds to wait for every agent before deciding
  /// Seconds after an agent's liveliness is lost before the tasks it holds are reallocated.
  double reallocation_grace = 1.0;
  /// When the agents' preferred assignees differ: negotiate (enabled) or apply the fallback rule.
  negotiation::Settings negotiation;
  /// `team run` also starts a hot-standby coordinator (it always does when a fault kills the
  /// coordinator).
  bool standby_coordinator = false;
};

/// An allocation method to compare.
enum class MethodKind {
  Trust,      ///< expected total reward with the allocator's belief
  Random,     ///< uniformly at random
  Threshold,  ///< capability threshold (Tsarouchi et al. 2017)
  Oracle,     ///< expected total reward with the true success probabilities
};

/// A named method and its options.
struct MethodSpec {
  std::string name;                      ///< as reported
  MethodKind kind = MethodKind::Trust;   ///< the rule
  std::vector<Vector> threshold_offset;  ///< Threshold: offset per agent added to its capabilities
  /// Trust: replaces the learning rule of every agent that learns from bins (Fit or Adam), so
  /// that the published Adam procedure can run beside the exact fit on the same draws.
  std::optional<UpdateRule> learning;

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
  std::string name;                                 ///< short name, reported in results
  std::string description;                          ///< one line for people
  int dimensions = 2;                               ///< n
  int tasks_per_run = 500;                          ///< tasks in each run
  int runs = 10;                                    ///< default number of runs
  std::uint64_t seed = 1;                           ///< default seed
  TaskGenerator tasks = TaskGenerator::uniform(2);  ///< task distribution
  OutcomeModel outcome;                             ///< the truth
  RewardModel reward;                               ///< r_s, r_f
  double tolerance = 0.0;                           ///< α
  std::vector<AgentSpec> agents;                    ///< the team
  std::vector<MethodSpec> methods;                  ///< what `simulate` compares
  std::optional<ConvergenceSpec> convergence;       ///< what `converge` learns
  TeamSpec team;                                    ///< what `team run` and the services use

  /// Index of the agent called `id`, or agents.size() when there is none.
  std::size_t agent_index(const std::string& id) const;
};

}  // namespace trustalloc
