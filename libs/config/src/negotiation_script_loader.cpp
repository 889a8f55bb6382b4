#include "trustalloc/config/negotiation_script_loader.hpp"

#include "trustalloc/core/limits.hpp"

#include "parsers.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace trustalloc::config {
namespace {

using namespace negotiation;

negotiation::Behaviour parse_behaviour(const YamlNode& node) {
  Behaviour b;
  const auto kind_of = [](const YamlNode& at) {
    const std::string k = at.choice({"honest", "stubborn", "concede_after", "silent", "late",
                                     "duplicate", "garbage", "crash", "refuse", "retract"});
    for (auto kind : {BehaviourKind::Honest, BehaviourKind::Stubborn, BehaviourKind::ConcedeAfter,
                      BehaviourKind::Silent, BehaviourKind::Late, BehaviourKind::Duplicate,
                      BehaviourKind::Garbage, BehaviourKind::Crash, BehaviourKind::Refuse,
                      BehaviourKind::Retract}) {
      if (k == to_string(kind)) return kind;
    }
    return BehaviourKind::Honest;
  };
  if (node.raw().IsScalar()) {
    b.kind = kind_of(node);
  } else {
    node.allow_only({"kind", "rounds", "delay"});
    b.kind = kind_of(node.required("kind", "a behaviour"));
    if (auto r = node.optional("rounds")) b.rounds = static_cast<int>(r->integer(1, 1000));
    if (auto d = node.optional("delay")) b.delay = d->number(0.0, 3600.0);
  }
  if ((b.kind == BehaviourKind::ConcedeAfter || b.kind == BehaviourKind::Crash) && b.rounds == 0) {
    node.fail("'rounds' for a " + std::string(to_string(b.kind)) + " behaviour");
  }
  if (b.kind == BehaviourKind::Late && b.delay <= 0)
    node.fail("'delay' (seconds) for a late behaviour");
  return b;
}

}  // namespace

namespace {

// One entry of agents: (its candidates' utilities or beliefs come after, by id).
ScriptAgent parse_script_agent(const YamlNode& a, int dims, const Script& s) {
  a.allow_only({"id", "kind", "cost", "utilities", "beliefs", "trust", "behaviour", "candidate",
                "predicted"});
  ScriptAgent agent;
  const YamlNode id = a.required("id", "an agent id");
  agent.id = id.text();
  if (agent.id.size() > 63) id.fail("an id of at most 63 characters");
  if (s.index_of(agent.id) != s.agents.size())
    id.fail("an id not used by another agent", "'" + agent.id + "' again");
  agent.kind = a.required("kind", "human | robot").choice({"human", "robot"}) == "human"
                   ? AgentKind::Human
                   : AgentKind::Robot;
  if (auto c = a.optional("cost")) agent.cost = c->number();
  agent.judgement = detail::default_trust(dims);
  if (agent.kind == AgentKind::Human) agent.judgement.form = TrustForm::Natural;
  if (auto t = a.optional("trust"))
    agent.judgement = detail::parse_trust(*t, dims, agent.judgement);
  if (auto b = a.optional("behaviour")) agent.behaviour = parse_behaviour(*b);
  if (auto c = a.optional("candidate")) agent.candidate = c->boolean();
  return agent;
}

// A map {id: E, ..., '*': E} naming every agent of the script (or '*' for the rest).
std::vector<double> parse_utilities(const YamlNode& u, const Script& s) {
  const std::size_t n = s.agents.size();
  std::vector<double> out(n, 0.0);
  std::vector<bool> seen(n, false);
  std::optional<double> others;
  for (const auto& [key, value] : u.entries()) {
    if (key == "*") {
      others = value.number();
      continue;
    }
    const std::size_t c = s.index_of(key);
    if (c == n) value.fail("an agent id of this script", "'" + key + "'");
    seen[c] = true;
    out[c] = value.number();
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (seen[c]) continue;
    if (!others) u.fail("a value for every agent", "none for '" + s.agents[c].id + "'");
    out[c] = *others;
  }
  return out;
}

// A map {id: {lower, upper, observations}, ...} naming every agent of the script.
Evidence parse_evidence(const YamlNode& b, int dims, const Script& s) {
  const std::size_t n = s.agents.size();
  Evidence e;
  e.beliefs.assign(n, Bounds::uninformed(dims));
  e.observations.assign(n, 0);
  std::vector<bool> seen(n, false);
  for (const auto& [key, value] : b.entries()) {
    const std::size_t c = s.index_of(key);
    if (c == n) value.fail("an agent id of this script", "'" + key + "'");
    seen[c] = true;
    value.allow_only({"lower", "upper", "observations"});
    Bounds bounds;
    bounds.lower = value.required("lower", "lower bounds").vector(dims, 0.0, 1.0, true);
    bounds.upper = value.required("upper", "upper bounds").vector(dims, 0.0, 1.0, true);
    if (auto err = check_bounds(bounds, dims)) value.fail("lower ≤ upper in every dimension", *err);
    e.beliefs[c] = bounds;
    if (auto o = value.optional("observations"))
      e.observations[c] = static_cast<std::uint64_t>(o->integer(0, 1000000000));
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!seen[c]) b.fail("a value for every agent", "none for '" + s.agents[c].id + "'");
  }
  return e;
}

// Each agent's utilities or beliefs, which name candidates by id: read once every id is known.
void parse_candidates(const std::vector<YamlNode>& items, int dims, Script& s) {
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const YamlNode& a = items[i];
    const auto u = a.optional("utilities");
    const auto b = a.optional("beliefs");
    if (u && b) a.fail("either 'utilities' or 'beliefs', not both");
    if (!u && !b) a.fail("'utilities' (E per candidate) or 'beliefs' (bounds per candidate)");
    if (auto p = a.optional("predicted")) s.agents[i].predicted = parse_utilities(*p, s);
    if (u) {
      s.agents[i].utilities = parse_utilities(*u, s);
    } else {
      s.agents[i].evidence = parse_evidence(*b, dims, s);
    }
  }
}

// expect: what the run must come to.
void parse_expect(const YamlNode& root, Script& s) {
  const std::size_t n = s.agents.size();
  const YamlNode expect = root.required("expect", "the expected result");
  expect.allow_only({"assignee", "agreed", "reason", "rounds", "max_rounds", "events", "absent"});
  if (auto v = expect.optional("assignee")) {
    const std::string id = v->text();
    if (s.index_of(id) == n) v->fail("an agent id of this script", "'" + id + "'");
    s.expect.assignee = id;
  }
  if (auto v = expect.optional("agreed")) s.expect.agreed = v->boolean();
  if (auto v = expect.optional("reason"))
    s.expect.reason =
        v->choice({"agreement", "only_candidate", "max_rounds", "deadline", "no_parties"});
  if (auto v = expect.optional("rounds")) s.expect.rounds = static_cast<int>(v->integer(0, 1000));
  if (auto v = expect.optional("max_rounds"))
    s.expect.max_rounds = static_cast<int>(v->integer(1, 1000));
  const auto events = [&](const YamlNode& list) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const YamlNode& e : list.items()) {
      e.allow_only({"event", "agent"});
      const std::string event =
          e.required("event", "an event name")
              .choice({"started", "proposal", "concession", "reevaluation", "refusal", "missing",
                       "dropped", "late", "duplicate", "malformed", "retraction", "agreement",
                       "fallback", "override", "predicted"});
      std::string who;
      if (auto w = e.optional("agent")) {
        who = w->text();
        if (s.index_of(who) == n) w->fail("an agent id of this script", "'" + who + "'");
      }
      out.emplace_back(event, who);
    }
    return out;
  };
  if (auto ev = expect.optional("events")) s.expect.events = events(*ev);
  if (auto ev = expect.optional("absent")) s.expect.absent = events(*ev);
}

}  // namespace

Script parse_negotiation_script(const std::string& text, const std::string& name) {
  const YamlNode root = YamlNode::parse(text, name);
  root.expect_map();
  root.allow_only({"name", "description", "negotiation", "task", "tolerance", "agents", "expect"});
  Script s;
  s.name = root.required("name", "a script name").text();
  if (auto d = root.optional("description")) s.description = d->text();
  if (auto g = root.optional("negotiation")) s.settings = detail::parse_negotiation(*g);
  s.settings.enabled = true;
  if (auto t = root.optional("tolerance")) s.tolerance = t->number(0.0, 1e9);

  const YamlNode task = root.required("task", "a task map");
  task.allow_only({"requirements", "reward"});
  const YamlNode req = task.required("requirements", "the task's requirements, a list in [0, 1]");
  const auto dims = static_cast<int>(req.items().size());
  if (dims < 1 || dims > static_cast<int>(kMaxDimensions))
    req.fail("1 to " + std::to_string(kMaxDimensions) + " requirements");
  s.requirements = req.vector(dims, 0.0, 1.0);
  if (auto r = task.optional("reward")) {
    r->allow_only({"success", "failure"});
    if (auto v = r->optional("success")) s.reward_success = v->number();
    if (auto v = r->optional("failure")) s.reward_failure = v->number();
  }

  const YamlNode agents = root.required("agents", "a list of agents");
  const auto items = agents.items();
  if (items.empty() || items.size() > kMaxAgents)
    agents.fail("1 to " + std::to_string(kMaxAgents) + " agents");
  for (const YamlNode& a : items) s.agents.push_back(parse_script_agent(a, dims, s));
  parse_candidates(items, dims, s);
  if (std::none_of(s.agents.begin(), s.agents.end(),
                   [](const ScriptAgent& a) { return a.candidate; }))
    agents.fail("at least one agent that is a candidate", "every agent has 'candidate: false'");
  parse_expect(root, s);
  return s;
}

Script load_negotiation_script(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "", "a readable file", "it cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_negotiation_script(text.str(), path);
}

}  // namespace trustalloc::config
