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

// Tasks from a CSV-like file: one task a line, numbers separated by commas or spaces; '#'
// starts a comment.
std::vector<Vector> read_task_list(const YamlNode& at, const std::string& path, int n) {
  std::ifstream in(path);
  if (!in) at.fail("a readable task list file", "'" + path + "' cannot be opened");
  std::vector<Vector> tasks;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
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
  }
  if (tasks.empty()) at.fail("a task list file with at least one task", "an empty file");
  return tasks;
}

TaskGenerator parse_tasks(const YamlNode& node, int n, const std::string& base_dir, int& count) {
  node.allow_only({"count", "distribution", "sigma", "file"});
  count =
      static_cast<int>(node.required("count", "the number of tasks per run").integer(1, 10000000));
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
    return TaskGenerator::list(read_task_list(file, p.string(), n));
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
  node.allow_only({"human_trust", "natural", "max_in_flight", "staleness", "protocol",
                   "decision_timeout", "negotiation", "reallocation_grace", "standby_coordinator"});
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
  at.fail("trust | random | threshold | oracle", "'" + name + "'");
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
  node.allow_only({"enabled", "strategy", "max_rounds", "round_timeout", "deadline", "drop_after"});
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
  return n;
}

}  // namespace detail

namespace {

// The per-kind defaults (kinds:): a cost form and a trust model for humans and robots.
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
                "judgement", "observes"});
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
  agent.threshold_capabilities = agent.capabilities;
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
                                      int n) {
  std::vector<MethodSpec> methods_out;
  if (auto methods = root.optional("methods")) {
    for (const auto& [method_name, options] : methods->entries()) {
      MethodSpec m;
      m.name = method_name;
      if (!options.raw().IsNull() && options.raw().IsDefined()) {
        options.allow_only({"kind", "offsets", "learning"});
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
      } else {
        m.kind = method_kind(options, method_name);
      }
      methods_out.push_back(std::move(m));
    }
  } else {
    for (const char* m : {"trust", "random", "threshold", "oracle"}) {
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
  root.allow_only({"name", "description", "dimensions", "runs", "seed", "tasks", "outcome",
                   "reward", "allocation", "kinds", "agents", "methods", "convergence", "team",
                   "faults", "adversaries", "security"});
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
  s.tasks = parse_tasks(root.required("tasks", "a tasks map"), n, base_dir, s.tasks_per_run);
  s.outcome = parse_outcome(root.required("outcome", "an outcome map"));

  const YamlNode reward = root.required("reward", "a reward map");
  reward.allow_only({"success", "failure"});
  s.reward.success = parse_form(reward.required("success", "a linear form {weights, bias}"), n);
  s.reward.failure = LinearForm::zero(n);
  if (auto f = reward.optional("failure")) s.reward.failure = parse_form(*f, n);

  if (auto a = root.optional("allocation")) {
    a->allow_only({"tolerance"});
    if (auto t = a->optional("tolerance")) s.tolerance = t->number(0.0, 1e9);
  }

  const auto kinds = parse_kinds(root, n);
  s.agents = parse_agents(root.required("agents", "a list of agents"), n, kinds);

  s.methods = parse_methods(root, s.agents, n);

  if (auto t = root.optional("team")) parse_team(*t, n, s.team);
  if (auto f = root.optional("faults")) deployment.faults = detail::parse_faults(*f, s.agents);
  if (auto a = root.optional("adversaries"))
    deployment.adversaries = detail::parse_adversaries(*a, s.agents);
  if (auto sec = root.optional("security"))
    deployment.security = detail::parse_security(*sec, base_dir);

  s.convergence = parse_convergence(root, s.agents);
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

}  // namespace trustalloc::config
