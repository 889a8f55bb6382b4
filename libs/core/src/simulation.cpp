#include "trustalloc/core/simulation.hpp"

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/exploration.hpp"
#include "trustalloc/core/peer_learners.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace trustalloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Independent random streams of one run; every method sees the same tasks and draws.
enum Stream : std::uint64_t { kTasks = 0, kOutcomes = 1, kRandomMethod = 2, kDiscards = 3 };
std::uint64_t stream_seed(std::uint64_t seed, int run, Stream s) {
  return Rng::derive(seed, static_cast<std::uint64_t>(run) * 4 + s);
}
// The drawn capabilities' stream of a run: apart from the four above (run * 4 + 4 would be the
// next run's tasks).
std::uint64_t capability_seed(std::uint64_t seed, int run) {
  constexpr std::uint64_t kCapabilities = 0x6361706162696c69;  // "capabili"
  return Rng::derive(Rng::derive(seed, kCapabilities), static_cast<std::uint64_t>(run));
}

double percent(double part, double whole) {
  return whole > 0 ? 100.0 * part / whole : kNaN;
}

// One method's state during one run.
class MethodRun {
 public:
  MethodRun(const Scenario& scenario, const MethodSpec& method, int run, std::uint64_t seed)
      : scenario_(scenario),
        method_(method),
        random_(stream_seed(seed, run, kRandomMethod)),
        discards_(stream_seed(seed, run, kDiscards)) {
    const std::size_t n = scenario.agents.size();
    metrics_.tasks.assign(n, 0);
    metrics_.successes.assign(n, 0);
    executed_.assign(n, 0);
    candidates_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const AgentSpec& agent = scenario.agents[a];
      TrustModelSpec spec = agent.model;
      const bool binned = spec.update == UpdateRule::Fit || spec.update == UpdateRule::Adam;
      if (method.learning && binned) spec.update = *method.learning;
      models_.emplace_back(agent.belief, spec);
      candidates_[a].kind = agent.kind;
      Vector guess = agent.threshold_capabilities.value_or(agent.capabilities);
      if (a < method.threshold_offset.size()) guess += method.threshold_offset[a];
      guesses_.push_back(std::move(guess));
      learned_.push_back(agent.model.update != UpdateRule::None);
      if (method.kind == MethodKind::Logistic || method.kind == MethodKind::LogisticTs)
        logistic_.emplace_back(scenario.dimensions);
    }
    beta_.resize(n);
    const ExplorationRule rule = method.kind == MethodKind::Trust
                                     ? method.exploration.value_or(scenario.exploration.rule)
                                     : ExplorationRule::None;
    if (rule != ExplorationRule::None) {
      ExplorationSpec spec = method.exploration_spec.value_or(scenario.exploration);
      spec.rule = rule;
      explorer_.emplace(scenario, spec, stream_seed(seed, run, kRandomMethod));
      if (method.full_information)
        others_.emplace(Rng::derive(stream_seed(seed, run, kRandomMethod), 1));
    }
  }

  // Allocates one task whose true success probabilities and true E are given, and whose
  // outcome draw is x.
  void step(const Vector& task, const std::vector<double>& true_p,
            const std::vector<double>& true_e, double best_e, double x, TaskRecord* record) {
    const double rs = scenario_.reward.success(task);
    const double rf = scenario_.reward.failure(task);
    const std::size_t n = scenario_.agents.size();
    std::size_t chosen = 0;
    bool discarded = false;
    switch (method_.kind) {
      case MethodKind::Trust:
        if (explorer_) {
          expected_rewards(scenario_, models_, task, e_);
          explorer_->adjust(task, e_,
                            [&](std::size_t a, const Vector& t) { return models_[a].trust(t); });
          chosen = choose(e_);
          break;
        }
        [[fallthrough]];
      case MethodKind::Queue:  // the capacity methods need time (shift_simulation.hpp):
      case MethodKind::CapacityPopulation:  // without it they are Trust
      case MethodKind::Capacity:
      case MethodKind::CapacityShadow:
      case MethodKind::CapacityReported:
      case MethodKind::OracleLookahead:
        expected_rewards(scenario_, models_, task, e_);
        chosen = choose(e_);
        break;
      case MethodKind::Oracle:
        chosen = choose(true_e);
        break;
      case MethodKind::Beta:
      case MethodKind::Logistic:
      case MethodKind::LogisticTs:
        peer_rewards(task, rs, rf);
        chosen = choose(e_);
        break;
      case MethodKind::Random:
        chosen = random_.index(n);
        break;
      case MethodKind::Threshold: {
        double cheapest = std::numeric_limits<double>::infinity();
        for (std::size_t a = 0; a < n; ++a) {
          if ((task.array() <= guesses_[a].array()).all()) {
            const double c = scenario_.agents[a].cost(task);
            if (c < cheapest) {
              cheapest = c;
              chosen = a;
            }
          }
        }
        if (!std::isfinite(cheapest)) {
          discarded = true;
          chosen = discards_.index(n);
        }
        break;
      }
    }
    const double cost = scenario_.agents[chosen].cost(task);
    const bool success = !discarded && x <= true_p[chosen];
    earned_ += (success ? rs : rf) - cost;
    maximum_ += rs - cost;
    regret_ += best_e - (discarded ? rf - cost : true_e[chosen]);
    metrics_.cumulative_regret.push_back(regret_);
    ++metrics_.tasks[chosen];
    if (success) {
      ++metrics_.successes[chosen];
      ++team_successes_;
    }
    if (!discarded) {
      ++executed_[chosen];
      ++candidates_[chosen].assigned;
      models_[chosen].observe(task, success);
      if (learned_[chosen]) {
        if (explorer_) explorer_->observe(chosen, task, success);
        beta_[chosen].observe(success);
        if (!logistic_.empty()) logistic_[chosen].observe(task, success);
      }
    }
    for (std::size_t a = 0; others_ && a < n; ++a) {
      if (a != chosen && learned_[a]) explorer_->observe(a, task, others_->uniform() <= true_p[a]);
    }
    ++count_;
    if (explorer_) explorer_->decided();
    if (record) *record = {task, chosen, success, discarded};
  }

  RunMetrics finish() {
    double hs = 0, ht = 0, rs = 0, rt = 0, human_exec = 0;
    for (std::size_t a = 0; a < scenario_.agents.size(); ++a) {
      if (scenario_.agents[a].kind == AgentKind::Human) {
        hs += metrics_.successes[a];
        ht += metrics_.tasks[a];
        human_exec += executed_[a];
      } else {
        rs += metrics_.successes[a];
        rt += metrics_.tasks[a];
      }
    }
    metrics_.team_performance = percent(team_successes_, count_);
    metrics_.team_total_reward = percent(earned_, maximum_);
    metrics_.human_performance = percent(hs, ht);
    metrics_.robot_performance = percent(rs, rt);
    metrics_.human_share = percent(human_exec, count_);
    metrics_.total_reward = earned_;
    metrics_.regret = regret_;
    return metrics_;
  }

  std::vector<Bounds> beliefs() const {
    std::vector<Bounds> b;
    for (const auto& m : models_) b.push_back(m.bounds());
    return b;
  }

 private:
  // E per agent as a peer method sees it: its own estimate for the agents the scenario learns,
  // the scenario's belief for the others.
  void peer_rewards(const Vector& task, double rs, double rf) {
    const std::size_t n = scenario_.agents.size();
    e_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      double tau = models_[a].trust(task);
      if (learned_[a]) {
        if (method_.kind == MethodKind::Beta) {
          tau = beta_[a].trust();
        } else if (method_.kind == MethodKind::Logistic) {
          tau = logistic_[a].trust(task);
        } else {
          tau = logistic_[a].trust_with(logistic_[a].sample(random_), task);
        }
      }
      e_[a] = expected_total_reward(tau, rs, rf, scenario_.agents[a].cost(task));
    }
  }

  std::size_t choose(const std::vector<double>& e) {
    for (std::size_t a = 0; a < e.size(); ++a) candidates_[a].expected_reward = e[a];
    return allocate(candidates_, scenario_.tolerance).agent;
  }

  const Scenario& scenario_;
  const MethodSpec& method_;
  Rng random_;
  Rng discards_;
  std::vector<TrusteeModel> models_;
  std::vector<Vector> guesses_;
  std::vector<bool> learned_;  // the scenario learns this agent (its update rule is not none)
  std::vector<BetaReputation> beta_;
  std::vector<LogisticLearner> logistic_;  // per agent, for the logistic methods only
  std::optional<Explorer> explorer_;       // an exploring trust method
  std::optional<Rng> others_;  // with full information: the other learned agents' outcomes
  std::vector<Candidate> candidates_;
  std::vector<int> executed_;
  std::vector<double> e_;
  RunMetrics metrics_;
  double earned_ = 0, maximum_ = 0, regret_ = 0;
  int team_successes_ = 0, count_ = 0;
};

}  // namespace

std::uint64_t task_stream_seed(std::uint64_t seed, int run) {
  return stream_seed(seed, run, kTasks);
}

std::uint64_t exploration_seed(std::uint64_t seed, int run) {
  return stream_seed(seed, run, kRandomMethod);
}

double outcome_draw(std::uint64_t seed, int run, std::uint64_t index) {
  // Counter-based: the draw of task i does not depend on how many draws came before it.
  const std::uint64_t bits = Rng::derive(stream_seed(seed, run, kOutcomes), index);
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

const char* metric_key(Metric metric) {
  switch (metric) {
    case Metric::TeamPerformance:
      return "team_performance";
    case Metric::TeamTotalReward:
      return "team_total_reward";
    case Metric::HumanPerformance:
      return "human_performance";
    case Metric::RobotPerformance:
      return "robot_performance";
    case Metric::HumanShare:
      return "human_share";
    case Metric::TotalReward:
      return "total_reward";
    case Metric::Regret:
      return "regret";
  }
  return "";
}

double metric_value(const RunMetrics& run, Metric metric) {
  switch (metric) {
    case Metric::TeamPerformance:
      return run.team_performance;
    case Metric::TeamTotalReward:
      return run.team_total_reward;
    case Metric::HumanPerformance:
      return run.human_performance;
    case Metric::RobotPerformance:
      return run.robot_performance;
    case Metric::HumanShare:
      return run.human_share;
    case Metric::TotalReward:
      return run.total_reward;
    case Metric::Regret:
      return run.regret;
  }
  return kNaN;
}

Summary summarize(const MethodResult& method, Metric metric) {
  std::vector<double> values;
  for (const auto& run : method.runs) values.push_back(metric_value(run, metric));
  return summarize(values);
}

void expected_rewards(const Scenario& scenario, const std::vector<TrusteeModel>& models,
                      const Vector& requirements, std::vector<double>& out) {
  const double rs = scenario.reward.success(requirements);
  const double rf = scenario.reward.failure(requirements);
  out.resize(models.size());
  for (std::size_t a = 0; a < models.size(); ++a) {
    out[a] = expected_total_reward(models[a].trust(requirements), rs, rf,
                                   scenario.agents[a].cost(requirements));
  }
}

std::vector<Vector> run_capabilities(const Scenario& scenario, std::uint64_t seed, int run,
                                     const SimulationOptions& options) {
  std::vector<Vector> out;
  Rng rng(capability_seed(seed, run));
  for (const AgentSpec& agent : scenario.agents) {
    Vector c = agent.capabilities;
    if (options.draw_capabilities) {
      for (Eigen::Index i = 0; i < c.size(); ++i) {
        const double lo = agent.belief.lower[i], hi = agent.belief.upper[i];
        c[i] = lo + (hi - lo) * rng.uniform();
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

SimulationResult simulate(const Scenario& given, int runs, std::uint64_t seed,
                          const ProgressFn& progress, const SimulationOptions& options) {
  SimulationResult result;
  result.runs = runs;
  result.seed = seed;
  result.drawn_capabilities = options.draw_capabilities;
  for (const auto& m : given.methods) result.methods.push_back({m.name, m.kind, {}, {}, {}});

  const std::size_t n = given.agents.size();
  std::vector<double> true_p(n), true_e(n);
  Scenario drawn = options.draw_capabilities ? given : Scenario{};  // each run's truth in it
  for (int run = 0; run < runs; ++run) {
    const std::vector<Vector> truth = run_capabilities(given, seed, run, options);
    if (run == 0) result.first_run_capabilities = truth;
    if (options.draw_capabilities) {
      for (std::size_t a = 0; a < n; ++a) drawn.agents[a].capabilities = truth[a];
    }
    const Scenario& scenario = options.draw_capabilities ? drawn : given;
    TaskGenerator generator = scenario.tasks;
    generator.reset();
    Rng task_rng(task_stream_seed(seed, run));

    std::vector<MethodRun> method_runs;
    method_runs.reserve(scenario.methods.size());
    for (const auto& m : scenario.methods) method_runs.emplace_back(scenario, m, run, seed);
    if (run == 0) {
      for (auto& m : result.methods) m.first_run.resize(scenario.tasks_per_run);
    }

    for (int t = 0; t < scenario.tasks_per_run; ++t) {
      const Vector task = generator.next(task_rng);
      const double x = outcome_draw(seed, run, static_cast<std::uint64_t>(t));
      const double rs = scenario.reward.success(task);
      const double rf = scenario.reward.failure(task);
      double best_e = -std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < n; ++a) {
        true_p[a] = scenario.outcome.success_probability(scenario.agents[a].capabilities, task);
        true_e[a] = expected_total_reward(true_p[a], rs, rf, scenario.agents[a].cost(task));
        best_e = std::max(best_e, true_e[a]);
      }
      for (std::size_t m = 0; m < method_runs.size(); ++m) {
        TaskRecord* record = run == 0 ? &result.methods[m].first_run[t] : nullptr;
        method_runs[m].step(task, true_p, true_e, best_e, x, record);
      }
    }
    for (std::size_t m = 0; m < method_runs.size(); ++m) {
      result.methods[m].runs.push_back(method_runs[m].finish());
      if (run == 0) result.methods[m].final_beliefs = method_runs[m].beliefs();
    }
    if (progress) progress(run + 1, runs);
  }
  return result;
}

}  // namespace trustalloc
