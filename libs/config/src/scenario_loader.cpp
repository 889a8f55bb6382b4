#include "trustalloc/config/scenario_loader.hpp"

#include "trustalloc/core/limits.hpp"

#include "parsers.hpp"
#include "trustalloc/config/yaml_node.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace trustalloc::config {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "", "a readable file", "it cannot be opened");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

LinearForm parse_form(const YamlNode& node, int n) {
  node.expect_map();
  node.allow_only({"weights", "bias"});
  LinearForm f = LinearForm::zero(n);
  f.weights = node.required("weights", "a list of " + std::to_string(n) + " numbers")
                  .vector(n, -1e300, 1e300, true);
  if (auto b = node.optional("bias")) f.bias = b->number();
  return f;
}

// Tasks from a CSV-like file: one task a line, numbers separated by commas or spaces, then
// optionally '|' and what the task is; '#' starts a comment. `descriptions`: one per task ("" for
// none).
std::vector<Vector> read_task_list(const YamlNode& at, const std::string& path, int n,
                                   std::vector<std::string>& descriptions) {
  std::ifstream in(path);
  if (!in) at.fail("a readable task list file", "'" + path + "' cannot be opened");
  std::vector<Vector> tasks;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::string description;
    if (auto bar = line.find('|'); bar != std::string::npos) {
      description = line.substr(bar + 1);
      line.resize(bar);
      const auto first = description.find_first_not_of(" \t");
      const auto last = description.find_last_not_of(" \t\r");
      description = first == std::string::npos ? "" : description.substr(first, last - first + 1);
    }
    for (char& c : line) {
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    }
    std::istringstream fields(line);
    std::vector<double> values;
    std::string field;
    while (fields >> field) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(field, &used));
        if (used != field.size()) throw std::invalid_argument(field);
      } catch (const std::exception&) {
        throw ConfigError(path, number, 1, "task", "numbers", "'" + field + "'");
      }
    }
    if (values.empty()) continue;
    Vector task = Eigen::Map<Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
    if (auto e = check_point(task, n)) {
      throw ConfigError(path, number, 1, "task", "a point of [0,1]^" + std::to_string(n),
                        "a task that " + *e);
    }
    tasks.push_back(std::move(task));
    descriptions.push_back(std::move(description));
  }
  if (tasks.empty()) at.fail("a task list file with at least one task", "an empty file");
  return tasks;
}

// A list of distinct names of 1 to 63 characters: `what` ("a name"), and what a repeat breaks.
std::vector<std::string> parse_distinct_names(const YamlNode& node, const std::string& what,
                                              const std::string& distinct) {
  std::vector<std::string> names;
  for (const YamlNode& item : node.items()) {
    std::string name = item.text();
    if (name.empty() || name.size() > 63) item.fail(what + " of 1 to 63 characters");
    if (std::find(names.begin(), names.end(), name) != names.end())
      item.fail(distinct, "'" + name + "' again");
    names.push_back(std::move(name));
  }
  return names;
}

// sources: the task sources whose requests the coordinator takes, each id once.
std::vector<std::string> parse_sources(const YamlNode& node) {
  std::vector<std::string> ids =
      parse_distinct_names(node, "a source id", "a source not listed before");
  if (ids.empty()) node.fail("a list of at least one source id", "an empty list");
  return ids;
}

// dimension_names: one short, distinct name per dimension.
std::vector<std::string> parse_dimension_names(const YamlNode& node, int n) {
  const std::vector<std::string> names =
      parse_distinct_names(node, "a name", "a name not used by another dimension");
  if (static_cast<int>(names.size()) != n)
    node.fail("a list of " + std::to_string(n) + " names", std::to_string(names.size()) + " names");
  return names;
}

TaskGenerator parse_tasks(const YamlNode& node, int n, const std::string& base_dir, int& count,
                          std::vector<std::string>& descriptions) {
  node.allow_only({"count", "distribution", "sigma", "file"});
  // Without a count the scenario is open-ended: the team takes tasks until it is stopped.
  auto c = node.optional("count");
  count = c ? static_cast<int>(c->integer(1, 10000000)) : 0;
  const std::string kind = node.required("distribution", "uniform | half_normal | list")
                               .choice({"uniform", "half_normal", "list"});
  if (kind == "half_normal") {
    // σ ≤ 0 would never draw inside [0,1] in a useful way; an enormous σ would loop forever.
    return TaskGenerator::half_normal(
        node.required("sigma", "σ per dimension").vector(n, 1e-6, 100.0, true));
  }
  if (node.optional("sigma"))
    node.required("sigma", "").fail("no sigma unless distribution is half_normal");
  if (kind == "list") {
    const YamlNode file = node.required("file", "a task list file, relative to the scenario");
    fs::path p = file.text();
    if (p.is_relative()) p = fs::path(base_dir) / p;
    auto tasks = read_task_list(file, p.string(), n, descriptions);
    if (std::all_of(descriptions.begin(), descriptions.end(),
                    [](const std::string& d) { return d.empty(); }))
      descriptions.clear();
    return TaskGenerator::list(std::move(tasks));
  }
  if (node.optional("file")) node.required("file", "").fail("no file unless distribution is list");
  return TaskGenerator::uniform(n);
}

OutcomeModel parse_outcome(const YamlNode& node) {
  node.allow_only({"model", "eta", "beta", "halfwidth"});
  OutcomeModel m;
  const std::string kind =
      node.required("model", "logistic | uniform_belief").choice({"logistic", "uniform_belief"});
  if (kind == "logistic") {
    m.kind = OutcomeModel::Kind::Logistic;
    if (auto e = node.optional("eta")) m.eta = e->number(1e-9, 1e9);
  } else {
    m.kind = OutcomeModel::Kind::UniformBelief;
    if (auto b = node.optional("beta")) m.beta = b->number(1e-9, 1e9);
    if (auto h = node.optional("halfwidth")) m.halfwidth = h->number(0.0, 0.5);
  }
  return m;
}

struct KindDefaults {
  LinearForm cost;
  TrustModelSpec trust;
  bool has_cost = false;
};

std::vector<Vector> parse_offsets(const YamlNode& node, const std::vector<AgentSpec>& agents,
                                  int n) {
  std::vector<Vector> offsets(agents.size(), Vector::Zero(n));
  for (const auto& [id, value] : node.entries()) {
    std::size_t index = agents.size();
    for (std::size_t a = 0; a < agents.size(); ++a) {
      if (agents[a].id == id) index = a;
    }
    if (index == agents.size()) value.fail("an agent id of this scenario", "'" + id + "'");
    offsets[index] = value.vector(n, -1.0, 1.0, true);
  }
  return offsets;
}

void parse_team(const YamlNode& node, int n, TeamSpec& team) {
  node.allow_only({"human_trust", "natural", "max_in_flight", "staleness", "protocol", "beliefs",
                   "decision_timeout", "negotiation", "reallocation_grace", "standby_coordinator"});
  if (auto b = node.optional("beliefs"))
    team.replicate_beliefs = b->choice({"replicated", "published"}) == "replicated";
  if (auto s = node.optional("standby_coordinator")) team.standby_coordinator = s->boolean();
  if (auto g = node.optional("reallocation_grace"))
    team.reallocation_grace = g->number(0.0, 3600.0);
  if (auto g = node.optional("negotiation")) team.negotiation = detail::parse_negotiation(*g);
  if (auto h = node.optional("human_trust")) {
    team.humans_use_natural_trust = h->choice({"natural", "artificial"}) == "natural";
  }
  if (auto nat = node.optional("natural")) {
    nat->allow_only({"beta", "zeta", "parts"});
    if (auto b = nat->optional("beta")) team.natural.beta = b->vector(n, 1e-9, 1e9, true);
    if (auto z = nat->optional("zeta")) team.natural.zeta = z->vector(n, 1e-9, 1e9, true);
    if (auto p = nat->optional("parts"))
      team.natural.parts = static_cast<int>(p->integer(1, 10000));
  }
  if (auto m = node.optional("max_in_flight"))
    team.max_in_flight = static_cast<int>(m->integer(1, 100000));
  if (auto m = node.optional("staleness")) team.staleness = static_cast<int>(m->integer(0, 100000));
  if (auto p = node.optional("protocol")) {
    team.protocol = p->choice({"predict", "ask"}) == "predict" ? Protocol::Predict : Protocol::Ask;
  }
  if (auto d = node.optional("decision_timeout")) team.decision_timeout = d->number(0.0, 3600.0);
}

MethodKind method_kind(const YamlNode& at, const std::string& name) {
  if (name == "trust") return MethodKind::Trust;
  if (name == "random") return MethodKind::Random;
  if (name == "threshold") return MethodKind::Threshold;
  if (name == "oracle") return MethodKind::Oracle;
  if (name == "beta") return MethodKind::Beta;
  if (name == "logistic") return MethodKind::Logistic;
  if (name == "logistic-ts") return MethodKind::LogisticTs;
  if (name == "queue") return MethodKind::Queue;
  if (name == "capacity-population") return MethodKind::CapacityPopulation;
  if (name == "capacity") return MethodKind::Capacity;
  if (name == "capacity-shadow") return MethodKind::CapacityShadow;
  if (name == "capacity-reported") return MethodKind::CapacityReported;
  if (name == "oracle-lookahead") return MethodKind::OracleLookahead;
  at.fail(
      "trust | random | threshold | oracle | beta | logistic | logistic-ts | queue | "
      "capacity-population | capacity | "
      "capacity-shadow | capacity-reported | oracle-lookahead",
      "'" + name + "'");
}

ExplorationRule exploration_rule(const YamlNode& node) {
  const std::string rule = node.choice(
      {"none", "thompson", "value-of-information", "opportunistic", "bayes-ucb", "ids"});
  if (rule == "thompson") return ExplorationRule::Thompson;
  if (rule == "bayes-ucb") return ExplorationRule::BayesUcb;
  if (rule == "ids") return ExplorationRule::Ids;
  if (rule == "opportunistic") return ExplorationRule::Opportunistic;
  if (rule == "value-of-information") return ExplorationRule::Voi;
  return ExplorationRule::None;
}

// allocation.exploration: a rule, or a map of the rule and its parameters; the parameters not
// given are `defaults`'.
ExplorationSpec parse_exploration(const YamlNode& node, ExplorationSpec defaults = {}) {
  ExplorationSpec e = defaults;
  if (!node.raw().IsMap()) {
    e.rule = exploration_rule(node);
    return e;
  }
  node.allow_only({"rule", "cells", "eta", "future", "horizon", "binned", "sweeps", "window",
                   "trials", "patience", "quantile", "log_power", "known", "samples", "rollout"});
  e.rule = exploration_rule(node.required(
      "rule", "none | thompson | value-of-information | opportunistic | bayes-ucb | ids"));
  if (auto c = node.optional("cells")) e.cells = static_cast<int>(c->integer(2, 10000));
  if (auto h = node.optional("eta")) e.eta = h->number(1e-6, 1.0);
  if (auto f = node.optional("future")) e.future = static_cast<int>(f->integer(1, 100000));
  if (auto h = node.optional("horizon")) e.horizon = static_cast<int>(h->integer(0, 10000000));
  if (auto b = node.optional("binned")) e.binned = b->boolean();
  if (auto w = node.optional("sweeps")) e.sweeps = static_cast<int>(w->integer(0, 100));
  if (auto w = node.optional("window")) e.window = static_cast<int>(w->integer(0, 1000000));
  if (auto t = node.optional("trials")) e.trials = static_cast<int>(t->integer(1, 1000));
  if (auto w = node.optional("patience")) e.patience = static_cast<int>(w->integer(0, 100000));
  if (auto q = node.optional("quantile")) e.quantile = q->number(0.0, 1.0);
  if (auto c = node.optional("log_power")) e.log_power = c->number(-10.0, 10.0);
  if (auto k = node.optional("known"))
    e.known_predictive = k->choice({"trust", "predictive"}) == "predictive";
  if (auto m = node.optional("samples")) e.samples = static_cast<int>(m->integer(2, 100000));
  if (auto r = node.optional("rollout")) {
    r->allow_only({"horizon", "samples", "start", "tasks", "base", "margin", "veto"});
    e.rollout.horizon =
        static_cast<int>(r->required("horizon", "tasks to look ahead").integer(1, 100000));
    if (auto m = r->optional("samples"))
      e.rollout.samples = static_cast<int>(m->integer(1, 100000));
    if (auto t = r->optional("start")) e.rollout.start = static_cast<int>(t->integer(0, 10000000));
    if (auto t = r->optional("tasks")) e.rollout.tasks = static_cast<int>(t->integer(0, 10000000));
    if (auto b = r->optional("base")) e.rollout.greedy = b->choice({"rule", "greedy"}) == "greedy";
    if (auto z = r->optional("margin")) e.rollout.margin = z->number(0.0, 100.0);
    if (auto v = r->optional("veto")) e.rollout.veto = v->boolean();
  }
  return e;
}

DurationForm parse_duration(const YamlNode& node, DurationForm d) {
  node.allow_only({"base", "slope"});
  if (auto b = node.optional("base")) d.base = b->number(0.0, 1e6);
  if (auto s = node.optional("slope")) d.slope = s->number(0.0, 1e6);
  if (d.base + d.slope <= 0) node.fail("a duration above 0 for some task", "base + slope = 0");
  return d;
}

PersonTraits parse_person(const YamlNode& node) {
  node.allow_only({"m_lambda", "m_mu", "f0"});
  PersonTraits p;
  if (auto m = node.optional("m_lambda")) p.m_lambda = m->number(1e-3, 1e3);
  if (auto m = node.optional("m_mu")) p.m_mu = m->number(1e-3, 1e3);
  if (auto f = node.optional("f0")) p.f0 = f->number(0.0, 1.0);
  return p;
}

void parse_capacity(const YamlNode& node, CapacityParams& c) {
  node.allow_only({"lambda_f", "mu_f", "tau_u", "kappa_d", "sigma_d", "kappa_f", "epsilon0",
                   "epsilon_max", "u_hi", "u_lo", "a_over", "a_under", "a_f", "intensity_base",
                   "intensity_slope", "rate_spread", "f0_max"});
  const std::pair<const char*, double*> positive[] = {
      {"lambda_f", &c.lambda_f}, {"mu_f", &c.mu_f}, {"tau_u", &c.tau_u}};
  for (auto [key, value] : positive) {
    if (auto v = node.optional(key)) *value = v->number(1e-9, 1e6);
  }
  const std::pair<const char*, double*> fractions[] = {{"kappa_f", &c.kappa_f},
                                                       {"epsilon0", &c.epsilon0},
                                                       {"epsilon_max", &c.epsilon_max},
                                                       {"f0_max", &c.f0_max}};
  for (auto [key, value] : fractions) {
    if (auto v = node.optional(key)) *value = v->number(0.0, 1.0);
  }
  if (auto v = node.optional("u_hi")) c.u_hi = v->number(0.0, 0.999);
  if (auto v = node.optional("u_lo")) c.u_lo = v->number(0.001, 1.0);
  const std::pair<const char*, double*> others[] = {{"kappa_d", &c.kappa_d},
                                                    {"sigma_d", &c.sigma_d},
                                                    {"a_over", &c.a_over},
                                                    {"a_under", &c.a_under},
                                                    {"a_f", &c.a_f},
                                                    {"intensity_base", &c.intensity_base},
                                                    {"intensity_slope", &c.intensity_slope},
                                                    {"rate_spread", &c.rate_spread}};
  for (auto [key, value] : others) {
    if (auto v = node.optional(key)) *value = v->number(0.0, 1e3);
  }
}

std::vector<LoadPhase> parse_phases(const YamlNode& node) {
  std::vector<LoadPhase> phases;
  for (const YamlNode& p : node.items()) {
    p.allow_only({"minutes", "mean_gap"});
    LoadPhase phase;
    phase.minutes = p.required("minutes", "the phase's length in minutes").number(1e-6, 1e6);
    phase.mean_gap = 0.0;  // a phase without tasks unless it says otherwise: a break
    if (auto g = p.optional("mean_gap")) phase.mean_gap = g->number(0.0, 1e6);
    phases.push_back(phase);
  }
  if (phases.empty()) node.fail("at least one phase", "an empty list");
  return phases;
}

TimeSpec parse_time(const YamlNode& node) {
  node.allow_only({"shift_minutes", "mean_gap", "phases", "max_wait", "durations", "capacity",
                   "particles", "shadow_price", "time_price", "caps", "workload_target",
                   "self_report", "belief_offset_at", "tired_at", "team_allocation"});
  TimeSpec t;
  if (auto p = node.optional("phases")) {
    if (node.optional("shift_minutes") || node.optional("mean_gap"))
      p->fail("either phases or shift_minutes and mean_gap, not both");
    t.phases = parse_phases(*p);
  } else {
    if (auto m = node.optional("shift_minutes")) t.phases[0].minutes = m->number(1e-6, 1e6);
    if (auto g = node.optional("mean_gap")) t.phases[0].mean_gap = g->number(1e-6, 1e6);
  }
  if (auto w = node.optional("max_wait")) t.max_wait = w->number(0.0, 1e6);
  if (auto d = node.optional("durations")) {
    d->allow_only({"human", "robot"});
    if (auto h = d->optional("human")) t.human = parse_duration(*h, t.human);
    if (auto r = d->optional("robot")) t.robot = parse_duration(*r, t.robot);
  }
  if (auto c = node.optional("capacity")) parse_capacity(*c, t.capacity);
  if (auto p = node.optional("particles")) t.particles = static_cast<int>(p->integer(1, 100000));
  if (auto s = node.optional("shadow_price")) t.shadow_price = s->number(0.0, 1e6);
  if (auto s = node.optional("time_price")) t.time_price = s->number(0.0, 1e6);
  if (auto c = node.optional("caps")) {
    c->allow_only({"workload", "fatigue"});
    if (auto u = c->optional("workload")) t.u_cap = u->number(0.0, 1.0);
    if (auto f = c->optional("fatigue")) t.f_cap = f->number(0.0, 1.0);
  }
  if (auto u = node.optional("workload_target")) t.u_target = u->number(0.0, 1.0);
  if (auto r = node.optional("self_report")) {
    r->allow_only({"period", "sd"});
    t.report_period = r->required("period", "minutes between reports").number(1e-3, 1e6);
    if (auto sd = r->optional("sd")) t.report_sd = sd->number(1e-3, 1.0);
  }
  if (auto b = node.optional("belief_offset_at")) t.belief_offset_at = b->number(0.0, 1e6);
  if (auto f = node.optional("tired_at")) t.tired_at = f->number(0.0, 1.0);
  if (auto a = node.optional("team_allocation"))
    t.team_uses_capacity = a->choice({"capacity", "blind"}) == "capacity";
  return t;
}

// Which methods need time, and which time cannot run.
void check_methods_against_time(const YamlNode& root, const Scenario& s) {
  for (const MethodSpec& m : s.methods) {
    const bool needs_time = m.kind == MethodKind::Queue || m.kind == MethodKind::OracleLookahead ||
                            estimates_capacity(m.kind);
    const bool no_time = m.kind == MethodKind::Random || m.kind == MethodKind::Threshold ||
                         m.kind == MethodKind::Beta || m.kind == MethodKind::Logistic ||
                         m.kind == MethodKind::LogisticTs;
    auto methods = root.optional("methods");
    const YamlNode at =
        methods ? methods->optional(m.name).value_or(*methods) : root;  // the method's entry
    if (needs_time && !s.time)
      at.fail("a time block for method '" + m.name + "'", "a scenario without time");
    if (no_time && s.time)
      at.fail(
          "trust | oracle | queue | capacity-population | capacity | capacity-shadow | "
          "oracle-lookahead with time",
          "method '" + m.name + "'");
  }
}

}  // namespace

namespace detail {

// A trust block merged over `base` (the kind's defaults): only the keys present change.
TrustModelSpec parse_trust(const YamlNode& node, int n, TrustModelSpec spec) {
  node.allow_only({"form", "update", "bins", "beta", "natural", "adam"});
  if (auto f = node.optional("form")) {
    const std::string v = f->choice({"step", "logistic", "natural"});
    spec.form = v == "step"       ? TrustForm::Step
                : v == "logistic" ? TrustForm::Logistic
                                  : TrustForm::Natural;
  }
  if (auto u = node.optional("update")) {
    const std::string v = u->choice({"none", "fit", "adam", "natural"});
    spec.update = v == "none"   ? UpdateRule::None
                  : v == "fit"  ? UpdateRule::Fit
                  : v == "adam" ? UpdateRule::Adam
                                : UpdateRule::Natural;
  }
  if (auto b = node.optional("bins")) spec.bins = static_cast<int>(b->integer(1, 1000));
  if (auto b = node.optional("beta")) spec.beta = b->number(1e-9, 1e9);
  if (auto nat = node.optional("natural")) {
    nat->allow_only({"beta", "zeta", "parts"});
    if (auto b = nat->optional("beta")) spec.natural.beta = b->vector(n, 1e-9, 1e9, true);
    if (auto z = nat->optional("zeta")) spec.natural.zeta = z->vector(n, 1e-9, 1e9, true);
    if (auto p = nat->optional("parts"))
      spec.natural.parts = static_cast<int>(p->integer(1, 10000));
  }
  if (auto a = node.optional("adam")) {
    a->allow_only({"learning_rate", "max_iterations", "weight_decay", "stop_loss"});
    if (auto v = a->optional("learning_rate")) spec.adam.learning_rate = v->number(1e-12, 10.0);
    if (auto v = a->optional("max_iterations"))
      spec.adam.max_iterations = static_cast<int>(v->integer(1, 10000000));
    if (auto v = a->optional("weight_decay")) spec.adam.weight_decay = v->number(0.0, 10.0);
    if (auto v = a->optional("stop_loss")) spec.adam.stop_loss = v->number(0.0, 1.0);
  }
  // The bin grid must stay addressable: bins^n ≤ 2^62.
  double cells = 1.0;
  for (int i = 0; i < n; ++i) cells *= spec.bins;
  if ((spec.update == UpdateRule::Fit || spec.update == UpdateRule::Adam) && cells > 4.6e18) {
    node.fail("bins^dimensions ≤ 2^62",
              std::to_string(spec.bins) + " bins in " + std::to_string(n) + " dimensions");
  }
  return spec;
}

// A fixed belief read with the step form, until the scenario says otherwise.
TrustModelSpec default_trust(int n) {
  TrustModelSpec s;
  s.natural.beta = Vector::Constant(n, 50.0);
  s.natural.zeta = Vector::Ones(n);
  return s;
}

negotiation::Settings parse_negotiation(const YamlNode& node) {
  node.allow_only({"enabled", "strategy", "max_rounds", "round_timeout", "deadline", "drop_after",
                   "delegates"});
  negotiation::Settings n;
  n.enabled = true;
  if (auto e = node.optional("enabled")) n.enabled = e->boolean();
  if (auto st = node.optional("strategy")) {
    n.strategy = st->choice({"zeuthen", "evidence"}) == "zeuthen"
                     ? negotiation::StrategyKind::Zeuthen
                     : negotiation::StrategyKind::Evidence;
  }
  if (auto m = node.optional("max_rounds")) n.max_rounds = static_cast<int>(m->integer(1, 1000));
  if (auto t = node.optional("round_timeout")) n.round_timeout = t->number(1e-3, 3600.0);
  if (auto d = node.optional("deadline")) n.deadline = d->number(1e-3, 3600.0);
  if (auto d = node.optional("drop_after")) n.drop_after = static_cast<int>(d->integer(1, 1000));
  if (auto d = node.optional("delegates")) n.delegates = d->boolean();
  return n;
}

}  // namespace detail

namespace {

// The per-kind defaults (kinds:): a cost form and a trust model for humans and robots.
// Without tasks.count nothing may need to know how many tasks there are.
void check_open_ended(const YamlNode& root, const Scenario& s) {
  const YamlNode tasks = root.required("tasks", "");
  if (s.time) {
    tasks.fail("a count with time (a shift has its number of tasks)",
               "no count (an open-ended scenario)");
  }
  const ExplorationSpec& x = s.exploration;
  const bool needs_horizon =
      (x.rule == ExplorationRule::Voi || x.rule == ExplorationRule::Opportunistic) &&
      x.horizon == 0;
  const bool needs_count = x.rule == ExplorationRule::BayesUcb && x.quantile <= 0;
  if (needs_horizon || needs_count) {
    root.required("allocation", "")
        .required("exploration", "")
        .fail(needs_horizon ? "a horizon (the scenario has no tasks.count to take it from)"
                            : "a quantile (the scenario has no tasks.count to take it from)",
              "none");
  }
}

std::map<AgentKind, KindDefaults> parse_kinds(const YamlNode& root, int n) {
  std::map<AgentKind, KindDefaults> kinds;
  for (AgentKind k : {AgentKind::Human, AgentKind::Robot})
    kinds[k].trust = detail::default_trust(n);
  if (auto ks = root.optional("kinds")) {
    ks->allow_only({"human", "robot"});
    for (AgentKind k : {AgentKind::Human, AgentKind::Robot}) {
      if (auto kn = ks->optional(to_string(k))) {
        kn->allow_only({"cost", "trust"});
        if (auto c = kn->optional("cost")) {
          kinds[k].cost = parse_form(*c, n);
          kinds[k].has_cost = true;
        }
        if (auto t = kn->optional("trust"))
          kinds[k].trust = detail::parse_trust(*t, n, kinds[k].trust);
      }
    }
  }

  return kinds;
}

// One entry of agents:, over its kind's defaults; `team`: the agents read so far.
AgentSpec parse_agent(const YamlNode& a, int n, const std::vector<AgentSpec>& team,
                      const std::map<AgentKind, KindDefaults>& kinds) {
  a.allow_only({"id", "kind", "capabilities", "belief", "cost", "trust", "threshold_capabilities",
                "judgement", "observes", "person", "duration"});
  AgentSpec agent;
  const YamlNode id = a.required("id", "an agent id");
  agent.id = id.text();
  if (agent.id.size() > 63) id.fail("an id of at most 63 characters (the DDS messages bound it)");
  for (const auto& other : team) {
    if (other.id == agent.id)
      id.fail("an id not used by another agent", "'" + agent.id + "' again");
  }
  agent.kind = a.required("kind", "human | robot").choice({"human", "robot"}) == "human"
                   ? AgentKind::Human
                   : AgentKind::Robot;
  agent.capabilities = a.required("capabilities", "true capabilities").vector(n, 0.0, 1.0);
  if (auto t = a.optional("threshold_capabilities"))
    agent.threshold_capabilities = t->vector(n, 0.0, 1.0);
  const KindDefaults& defaults = kinds.at(agent.kind);
  if (auto c = a.optional("cost")) {
    agent.cost = parse_form(*c, n);
  } else if (defaults.has_cost) {
    agent.cost = defaults.cost;
  } else {
    a.required("cost",
               std::string("a cost form here or under kinds.") + to_string(agent.kind) + ".cost");
  }
  agent.model = defaults.trust;
  if (auto t = a.optional("trust")) agent.model = detail::parse_trust(*t, n, agent.model);
  if (auto j = a.optional("judgement"))
    agent.judgement = detail::parse_trust(*j, n, detail::default_trust(n));
  agent.belief = Bounds::uninformed(n);
  if (auto b = a.optional("belief")) {
    b->allow_only({"lower", "upper"});
    agent.belief.lower = b->required("lower", "lower bounds").vector(n, 0.0, 1.0, true);
    agent.belief.upper = b->required("upper", "upper bounds").vector(n, 0.0, 1.0, true);
    if (auto e = check_bounds(agent.belief, n)) b->fail("lower ≤ upper in every dimension", *e);
  }
  if (auto p = a.optional("person")) {
    if (agent.kind != AgentKind::Human) p->fail("person traits for a human only");
    agent.person = parse_person(*p);
  }
  if (auto d = a.optional("duration")) agent.duration = parse_duration(*d, DurationForm{});
  return agent;
}

// agents: every member, then whom each observes (ids of the whole team).
std::vector<AgentSpec> parse_agents(const YamlNode& agents, int n,
                                    const std::map<AgentKind, KindDefaults>& kinds) {
  std::vector<AgentSpec> team;
  for (const YamlNode& a : agents.items()) team.push_back(parse_agent(a, n, team, kinds));
  auto known = [&](const std::string& id) {
    return std::any_of(team.begin(), team.end(), [&](const AgentSpec& m) { return m.id == id; });
  };
  for (std::size_t i = 0; i < team.size(); ++i) {
    if (auto o = agents.items()[i].optional("observes")) {
      std::vector<std::string> peers;
      for (const YamlNode& peer : o->items()) {
        const std::string id = peer.text();
        if (!known(id)) peer.fail("an agent id of this scenario", "'" + id + "'");
        peers.push_back(id);
      }
      team[i].observes = peers;
    }
  }
  if (team.empty()) agents.fail("at least one agent", "an empty list");
  // The DDS messages carry one entry per team member, bounded (core/limits.hpp,
  // idl/trustalloc.idl).
  if (team.size() > kMaxAgents) {
    agents.fail("at most " + std::to_string(kMaxAgents) + " agents",
                std::to_string(team.size()) + " agents");
  }
  return team;
}

// methods: what `simulate` compares (all four rules when absent).
std::vector<MethodSpec> parse_methods(const YamlNode& root, const std::vector<AgentSpec>& agents,
                                      int n, bool with_time, const ExplorationSpec& exploration) {
  std::vector<MethodSpec> methods_out;
  if (auto methods = root.optional("methods")) {
    for (const auto& [method_name, options] : methods->entries()) {
      MethodSpec m;
      m.name = method_name;
      if (!options.raw().IsNull() && options.raw().IsDefined()) {
        options.allow_only({"kind", "offsets", "learning", "shadow_price", "time_price", "horizon",
                            "exploration", "information"});
        const auto kind = options.optional("kind");
        m.kind = kind ? method_kind(*kind, kind->text()) : method_kind(options, method_name);
        if (auto o = options.optional("offsets")) {
          if (m.kind != MethodKind::Threshold) o->fail("offsets only for a threshold method");
          m.threshold_offset = parse_offsets(*o, agents, n);
        }
        if (auto l = options.optional("learning")) {
          if (m.kind != MethodKind::Trust) l->fail("learning only for a trust method");
          m.learning = l->choice({"fit", "adam"}) == "fit" ? UpdateRule::Fit : UpdateRule::Adam;
        }
        if (auto e = options.optional("exploration")) {
          if (m.kind != MethodKind::Trust) e->fail("exploration only for a trust method");
          if (e->raw().IsMap()) {
            m.exploration_spec = parse_exploration(*e, exploration);
            m.exploration = m.exploration_spec->rule;
          } else {
            m.exploration = exploration_rule(*e);
          }
        }
        if (auto i = options.optional("information")) {
          if (m.kind != MethodKind::Trust || !m.exploration)
            i->fail("information only for an exploring trust method");
          m.full_information = i->choice({"chosen", "full"}) == "full";
        }
        if (auto sp = options.optional("shadow_price")) {
          if (m.kind != MethodKind::CapacityShadow)
            sp->fail("shadow_price only for a capacity-shadow method");
          m.shadow_price = sp->number(0.0, 1e6);
        }
        if (auto tp = options.optional("time_price")) {
          if (!prices_time(m.kind))
            tp->fail("time_price only for a queue, capacity or oracle method");
          m.time_price = tp->number(0.0, 1e6);
        }
        if (auto h = options.optional("horizon")) {
          if (m.kind != MethodKind::OracleLookahead)
            h->fail("horizon only for an oracle-lookahead method");
          m.horizon = static_cast<int>(h->integer(1, 1000));
        }
      } else {
        m.kind = method_kind(options, method_name);
      }
      methods_out.push_back(std::move(m));
    }
  } else {
    const std::vector<const char*> defaults =
        with_time ? std::vector<const char*>{"trust",    "queue",           "capacity-population",
                                             "capacity", "capacity-shadow", "capacity-reported",
                                             "oracle",   "oracle-lookahead"}
                  : std::vector<const char*>{"trust", "random", "threshold", "oracle"};
    for (const char* m : defaults) {
      MethodSpec spec;
      spec.name = m;
      spec.kind = method_kind(root, m);
      methods_out.push_back(spec);
    }
  }

  return methods_out;
}

// convergence: what `trustalloc converge` learns.
std::optional<ConvergenceSpec> parse_convergence(const YamlNode& root,
                                                 const std::vector<AgentSpec>& agents) {
  if (auto c = root.optional("convergence")) {
    c->allow_only({"trustee", "tasks", "checkpoints"});
    ConvergenceSpec spec;
    const YamlNode trustee = c->required("trustee", "the id of the agent to learn");
    const std::string id = trustee.text();
    spec.trustee = agents.size();
    for (std::size_t a = 0; a < agents.size(); ++a) {
      if (agents[a].id == id) spec.trustee = a;
    }
    if (spec.trustee == agents.size()) trustee.fail("an agent id of this scenario", "'" + id + "'");
    if (auto t = c->optional("tasks")) spec.tasks = static_cast<int>(t->integer(1, 10000000));
    if (auto cp = c->optional("checkpoints")) {
      for (const YamlNode& k : cp->items())
        spec.checkpoints.push_back(static_cast<int>(k.integer(1, 10000000)));
    }
    return spec;
  }
  return std::nullopt;
}

}  // namespace

ScenarioFile parse_scenario_file(const std::string& text, const std::string& name,
                                 const std::string& base_dir) {
  const YamlNode root = YamlNode::parse(text, name);
  root.expect_map();
  root.allow_only({"name",        "description", "dimensions",      "runs",
                   "seed",        "tasks",       "outcome",         "reward",
                   "allocation",  "kinds",       "agents",          "methods",
                   "convergence", "team",        "faults",          "adversaries",
                   "security",    "time",        "dimension_names", "sources"});
  ScenarioFile file;
  Scenario& s = file.scenario;
  Deployment& deployment = file.deployment;
  s.name = root.required("name", "a scenario name").text();
  if (auto d = root.optional("description")) s.description = d->text();
  s.dimensions = static_cast<int>(root.required("dimensions", "the number of capability dimensions")
                                      .integer(1, static_cast<long long>(kMaxDimensions)));
  const int n = s.dimensions;
  s.team.natural = detail::default_trust(n).natural;
  if (auto r = root.optional("runs")) s.runs = static_cast<int>(r->integer(1, 100000));
  if (auto r = root.optional("seed"))
    s.seed = static_cast<std::uint64_t>(r->integer(0, 9007199254740991L));
  s.tasks = parse_tasks(root.required("tasks", "a tasks map"), n, base_dir, s.tasks_per_run,
                        s.task_descriptions);
  if (auto d = root.optional("dimension_names")) s.dimension_names = parse_dimension_names(*d, n);
  if (auto d = root.optional("sources")) s.task_sources = parse_sources(*d);
  s.outcome = parse_outcome(root.required("outcome", "an outcome map"));

  const YamlNode reward = root.required("reward", "a reward map");
  reward.allow_only({"success", "failure"});
  s.reward.success = parse_form(reward.required("success", "a linear form {weights, bias}"), n);
  s.reward.failure = LinearForm::zero(n);
  if (auto f = reward.optional("failure")) s.reward.failure = parse_form(*f, n);

  if (auto a = root.optional("allocation")) {
    a->allow_only({"tolerance", "exploration"});
    if (auto t = a->optional("tolerance")) s.tolerance = t->number(0.0, 1e9);
    if (auto e = a->optional("exploration")) s.exploration = parse_exploration(*e);
  }

  const auto kinds = parse_kinds(root, n);
  s.agents = parse_agents(root.required("agents", "a list of agents"), n, kinds);

  if (auto t = root.optional("time")) s.time = parse_time(*t);
  s.methods = parse_methods(root, s.agents, n, s.time.has_value(), s.exploration);
  check_methods_against_time(root, s);

  if (auto t = root.optional("team")) {
    parse_team(*t, n, s.team);
    // Agents that answer judge capability alone: the coordinator's capacity is its own.
    if (s.time && s.time->team_uses_capacity && s.team.protocol == Protocol::Ask) {
      t->required("protocol", "")
          .fail(
              "protocol predict with time (or time.team_allocation: blind): the coordinator "
              "allocates with the capacity its people report",
              "ask");
    }
  }
  if (auto f = root.optional("faults")) deployment.faults = detail::parse_faults(*f, s.agents);
  if (auto a = root.optional("adversaries"))
    deployment.adversaries = detail::parse_adversaries(*a, s.agents);
  if (auto sec = root.optional("security"))
    deployment.security = detail::parse_security(*sec, base_dir);

  s.convergence = parse_convergence(root, s.agents);
  if (s.open_ended()) check_open_ended(root, s);
  return file;
}

Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::string& base_dir) {
  return parse_scenario_file(text, name, base_dir).scenario;
}

ScenarioFile load_scenario_file(const std::string& path) {
  const std::string base = fs::path(path).parent_path().string();
  return parse_scenario_file(read_file(path), path, base.empty() ? "." : base);
}

Scenario load_scenario(const std::string& path) {
  return load_scenario_file(path).scenario;
}

ScenarioFile load_finite_scenario_file(const std::string& path, const std::string& command) {
  ScenarioFile file = load_scenario_file(path);
  if (file.scenario.open_ended()) {
    YamlNode::parse(read_file(path), path)
        .required("tasks", "")
        .fail("a count: `" + command + "` runs a finite number of tasks",
              "no count (an open-ended scenario: `trustalloc team up` runs it)");
  }
  return file;
}

Scenario load_finite_scenario(const std::string& path, const std::string& command) {
  return load_finite_scenario_file(path, command).scenario;
}

}  // namespace trustalloc::config
