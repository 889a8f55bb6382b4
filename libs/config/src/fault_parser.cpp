// The `faults:` and `adversaries:` lists of a scenario: what `trustalloc team run` injects
// (docs/scenarios.md).
#include "parsers.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace trustalloc::config::detail {
namespace {

constexpr double kLongest = 86400.0;  // a day: longer is a typo, not a test

// The agent id `node` names, checked against the team.
std::string agent_id(const YamlNode& node, const std::vector<AgentSpec>& agents) {
  const std::string id = node.text();
  const bool known =
      std::any_of(agents.begin(), agents.end(), [&](const AgentSpec& a) { return a.id == id; });
  if (!known) node.fail("an agent id of this scenario (or coordinator for kill)", "'" + id + "'");
  return id;
}

}  // namespace

std::vector<FaultSpec> parse_faults(const YamlNode& node, const std::vector<AgentSpec>& agents) {
  if (!node.raw().IsSequence())
    node.fail("a list of faults ({kill: ..., at: ...} or {cut: ..., at: ..., for: ...})");
  std::vector<FaultSpec> faults;
  // Per agent: when its last kill ends (its restart), or nullopt when it never restarts.
  std::map<std::string, std::optional<double>> dead_until;
  int coordinator_kills = 0;
  for (const YamlNode& item : node.items()) {
    item.expect_map();
    FaultSpec f;
    f.line = item.raw().Mark().line + 1;
    const auto kill = item.optional("kill");
    const auto cut = item.optional("cut");
    if (kill && cut) item.fail("one of kill or cut in a fault", "both");
    if (!kill && !cut)
      item.fail("a fault: {kill: ID, at: S[, restart_after: S]} or {cut: ID, at: S, for: S}");
    f.at = item.required("at", "the time of the fault, seconds after the team started")
               .number(0.0, kLongest);
    if (kill) {
      item.allow_only({"kill", "at", "restart_after"});
      const std::string target = kill->text();
      if (target == "coordinator") {
        if (std::any_of(agents.begin(), agents.end(),
                        [](const AgentSpec& a) { return a.id == "coordinator"; })) {
          kill->fail("an unambiguous target (an agent of this scenario is called coordinator)");
        }
        f.kind = FaultSpec::Kind::KillCoordinator;
        f.target = target;
        if (auto r = item.optional("restart_after")) {
          r->fail(
              "no restart_after for the coordinator (the standby takes over; a restarted one has "
              "no ledger)");
        }
        if (++coordinator_kills > 1)
          kill->fail("one coordinator kill (there is one standby)", "a second one");
      } else {
        f.kind = FaultSpec::Kind::KillAgent;
        f.target = agent_id(*kill, agents);
        if (auto r = item.optional("restart_after")) f.restart_after = r->number(0.0, kLongest);
        // A kill while the agent is still dead from an earlier one kills nothing (this also keeps
        // the kills of one agent in time order).
        if (auto it = dead_until.find(f.target); it != dead_until.end()) {
          if (!it->second) {
            kill->fail("a kill of an agent that is alive",
                       "'" + f.target + "' killed earlier and never restarted");
          }
          if (f.at <= *it->second) {
            std::ostringstream when;
            when << *it->second;
            item.required("at", "").fail("a time after " + f.target +
                                         " restarts from its earlier kill (at " + when.str() +
                                         " s)");
          }
        }
        dead_until[f.target] =
            f.restart_after ? std::optional<double>(f.at + *f.restart_after) : std::nullopt;
      }
    } else {
      item.allow_only({"cut", "at", "for"});
      f.kind = FaultSpec::Kind::CutLink;
      f.target = agent_id(*cut, agents);
      f.duration =
          item.required("for", "how long the link stays cut, in seconds").number(0.0, kLongest);
    }
    faults.push_back(std::move(f));
  }
  return faults;
}

std::vector<AdversarySpec> parse_adversaries(const YamlNode& node,
                                             const std::vector<AgentSpec>& agents) {
  if (!node.raw().IsSequence()) {
    node.fail("a list of adversaries ({kind: intruder, ...} or {kind: impostor, as: ID, ...})");
  }
  std::vector<AdversarySpec> adversaries;
  for (const YamlNode& item : node.items()) {
    item.expect_map();
    item.allow_only({"kind", "as", "victim", "at", "for"});
    AdversarySpec a;
    a.line = item.raw().Mark().line + 1;
    const YamlNode kind =
        item.required("kind", "intruder (no credentials) or impostor (a member's credentials)");
    const std::string k = kind.text();
    if (k == "intruder") {
      a.kind = AdversarySpec::Kind::Intruder;
      if (auto as = item.optional("as"))
        as->fail("no as: for an intruder (it has no credentials; an impostor has)");
    } else if (k == "impostor") {
      a.kind = AdversarySpec::Kind::Impostor;
      a.as =
          agent_id(item.required("as", "the agent whose credentials the impostor holds"), agents);
    } else {
      kind.fail("intruder or impostor", "'" + k + "'");
    }
    if (auto v = item.optional("victim")) {
      a.victim = agent_id(*v, agents);
      if (a.victim == a.as)
        v->fail("a victim other than the impostor's own identity", "'" + a.victim + "'");
    }
    if (auto at = item.optional("at")) a.at = at->number(0.0, kLongest);
    if (auto d = item.optional("for")) a.duration = d->number(0.1, kLongest);
    adversaries.push_back(std::move(a));
  }
  return adversaries;
}

}  // namespace trustalloc::config::detail
