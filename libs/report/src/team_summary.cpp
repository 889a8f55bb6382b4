#include "trustalloc/report/team_summary.hpp"

#include "trustalloc/core/team_simulation.hpp"

#include <fmt/format.h>

#include <fstream>
#include <set>
#include <stdexcept>
#include <type_traits>

namespace trustalloc::report {

namespace {

using Json = nlohmann::ordered_json;

// ---- Building: what a finished coordination reports.

SummaryBounds summary_bounds(const Bounds& b) {
  SummaryBounds out;
  for (int i = 0; i < b.dimensions(); ++i) out.push_back({b.lower[i], b.upper[i]});
  return out;
}

// Every decided task, in arrival order; counts each agent's tasks and successes.
std::vector<AssignmentSummary> assignments_of(const Scenario& scenario,
                                              const Coordination& coordination,
                                              std::vector<std::uint64_t>& tasks,
                                              std::vector<std::uint64_t>& successes) {
  std::vector<AssignmentSummary> out;
  tasks = coordination.forgotten().tasks;  // an open-ended team's older tasks: counted only
  successes = coordination.forgotten().successes;
  for (std::uint64_t id : coordination.order()) {
    const LedgerEntry* e = coordination.entry(id);
    if (e->state == TaskState::Queued || e->state == TaskState::Deciding) continue;
    ++tasks[e->assignee];
    if (e->state == TaskState::Succeeded) ++successes[e->assignee];
    out.push_back({id, scenario.agents[e->assignee].id, e->state == TaskState::Succeeded, e->agreed,
                   e->negotiation_rounds});
  }
  return out;
}

// Dropped samples by reason, and their total.
RejectedSummary rejected_of(const CoordinationCounters& c) {
  RejectedSummary out;
  out.by_reason = c.rejected;
  for (std::uint64_t n : c.rejected) out.total += n;
  return out;
}

// Per agent: what it did, and what the team learned of it.
ById<AgentSummary> agents_of(const Scenario& scenario, const Coordination& coordination,
                             const std::vector<AgentReport>& agents,
                             const std::vector<std::uint64_t>& tasks,
                             const std::vector<std::uint64_t>& successes) {
  const std::size_t n = scenario.agents.size();
  const auto& mirror = coordination.beliefs();
  // The learned bounds of an agent as a robot teammate sees it (artificial trust, fitted).
  std::optional<AgentIndex> robot_view;
  for (AgentIndex a = 0; a < n && !robot_view; ++a) {
    if (scenario.agents[a].kind == AgentKind::Robot) robot_view = a;
  }
  ById<AgentSummary> out;
  for (AgentIndex a = 0; a < n; ++a) {
    const AgentSpec& spec = scenario.agents[a];
    const AgentIndex viewer = robot_view.value_or(a);
    AgentSummary e;
    e.kind = to_string(spec.kind);
    e.tasks = tasks[a];
    e.successes = successes[a];
    e.executed = agents[a].status ? agents[a].status->executed : 0;
    e.rejected_samples = agents[a].status ? agents[a].status->rejected : 0;
    if (agents[a].status && agents[a].status->capacity) {
      const AgentStatus& st = *agents[a].status;
      e.capacity = CapacitySummary{st.workload, st.fatigue, st.fatigue_sd};
    }
    e.lost = agents[a].lost;
    e.true_capabilities.assign(spec.capabilities.data(),
                               spec.capabilities.data() + spec.capabilities.size());
    e.learned_bounds = summary_bounds(mirror[viewer].beliefs[a]);
    e.learned_by = scenario.agents[viewer].id;
    for (AgentIndex trustor = 0; trustor < n; ++trustor) {
      e.beliefs.emplace_back(scenario.agents[trustor].id,
                             summary_bounds(mirror[trustor].beliefs[a]));
    }
    out.emplace_back(spec.id, std::move(e));
  }
  return out;
}

// The agents the coordinator lost, relative to `started_at`.
std::vector<FaultSummary> faults_of(const Scenario& scenario, const Coordination& coordination,
                                    double started_at) {
  std::vector<FaultSummary> out;
  for (const auto& f : coordination.faults()) {
    FaultSummary e;
    e.agent = scenario.agents[f.agent].id;
    e.lost_at_s = f.lost_at - started_at;
    if (f.back_at) e.back_at_s = *f.back_at - started_at;
    e.reallocated = f.reallocated;
    if (f.reallocated_at) e.reallocation_after_s = *f.reallocated_at - f.lost_at;
    out.push_back(std::move(e));
  }
  return out;
}

NegotiationSummary negotiation_of(const Scenario& scenario, const CoordinationCounters& c) {
  NegotiationSummary out;
  out.enabled = scenario.team.negotiation.enabled;
  out.strategy = negotiation::to_string(scenario.team.negotiation.strategy);
  out.negotiations = c.negotiations;
  out.rounds = c.negotiation_rounds;
  out.agreements = c.negotiated_agreements;
  out.fallbacks = c.fallbacks;
  out.mean_rounds = c.negotiations ? static_cast<double>(c.negotiation_rounds) /
                                         static_cast<double>(c.negotiations)
                                   : 0.0;
  return out;
}

// ---- The schema: every key of each struct, in the file's order. The writer and the reader
// both walk these lists, so they cannot disagree on a key. `S` is the struct, const or not.

template <class S, class T>
using If = std::enable_if_t<std::is_same_v<std::remove_const_t<S>, T>>;

template <class S, class F>
If<S, FaultSummary> fields(S& s, F&& f) {
  f("agent", s.agent);
  f("lost_at_s", s.lost_at_s);
  f("back_at_s", s.back_at_s);
  f("reallocated", s.reallocated);
  f("reallocation_after_s", s.reallocation_after_s);
}

template <class S, class F>
If<S, NegotiationSummary> fields(S& s, F&& f) {
  f("enabled", s.enabled);
  f("strategy", s.strategy);
  f("negotiations", s.negotiations);
  f("rounds", s.rounds);
  f("agreements", s.agreements);
  f("fallbacks", s.fallbacks);
  f("mean_rounds", s.mean_rounds);
}

template <class S, class F>
If<S, BaselineSummary> fields(S& s, F&& f) {
  f("description", s.description);
  f("team_total_reward", s.team_total_reward);
  f("successes", s.successes);
  f("reward_difference", s.reward_difference);
}

template <class S, class F>
If<S, BeliefUpdateSummary> fields(S& s, F&& f) {
  f("full", s.full);
  f("deltas", s.deltas);
  f("delta_entries", s.delta_entries);
  f("gaps", s.gaps);
  f("replicated", s.replicated);
  f("checked", s.checked);
  f("divergences", s.divergences);
}

template <class S, class F>
If<S, CapacitySummary> fields(S& s, F&& f) {
  f("workload", s.workload);
  f("fatigue", s.fatigue);
  f("fatigue_sd", s.fatigue_sd);
}

template <class S, class F>
If<S, AgentSummary> fields(S& s, F&& f) {
  f("kind", s.kind);
  f("tasks", s.tasks);
  f("successes", s.successes);
  f("executed", s.executed);
  f("rejected_samples", s.rejected_samples);
  f("lost", s.lost);
  f("capacity", s.capacity);
  f("true_capabilities", s.true_capabilities);
  f("learned_bounds", s.learned_bounds);
  f("learned_by", s.learned_by);
  f("beliefs", s.beliefs);
}

template <class S, class F>
If<S, AssignmentSummary> fields(S& s, F&& f) {
  f("task", s.task);
  f("agent", s.agent);
  f("success", s.success);
  f("agreed", s.agreed);
  f("negotiation_rounds", s.negotiation_rounds);
}

template <class S, class F>
If<S, FailoverSummary> fields(S& s, F&& f) {
  f("primary_lost_at_s", s.primary_lost_at_s);
  f("took_over_at_s", s.took_over_at_s);
  f("took_over_after_s", s.took_over_after_s);
}

// Every key but "failover" (absent, not null, when there was none) and the extra keys.
template <class S, class F>
If<S, TeamSummary> fields(S& s, F&& f) {
  f("scenario", s.scenario);
  f("seed", s.seed);
  f("protocol", s.protocol);
  f("max_in_flight", s.max_in_flight);
  f("duration_s", s.duration_s);
  f("started_at_monotonic_s", s.started_at_monotonic_s);
  f("tasks_expected", s.tasks_expected);
  f("tasks_published", s.tasks_published);
  f("tasks_completed", s.tasks_completed);
  f("tasks_lost", s.tasks_lost);
  f("tasks_in_flight", s.tasks_in_flight);
  f("tasks_duplicated", s.tasks_duplicated);
  f("successes", s.successes);
  f("agreements", s.agreements);
  f("disagreements", s.disagreements);
  f("negotiations", s.negotiations);
  f("rounds", s.rounds);
  f("negotiated_agreements", s.negotiated_agreements);
  f("fallbacks", s.fallbacks);
  f("team_total_reward", s.team_total_reward);
  f("agents_lost", s.agents_lost);
  f("reallocations", s.reallocations);
  f("refusals", s.refusals);
  f("missed", s.missed);
  f("faults", s.faults);
  f("negotiation", s.negotiation);
  f("baseline", s.baseline);
  f("timeouts", s.timeouts);
  f("preferences_asked", s.preferences_asked);
  f("preferences_predicted", s.preferences_predicted);
  f("belief_updates", s.belief_updates);
  f("rejected", s.rejected);
  f("agents", s.agents);
  f("assignments", s.assignments);
}

// ---- Writing.

Json value(const std::array<double, 2>& v) {
  return Json::array({v[0], v[1]});
}
Json value(const RejectedSummary& v);
template <class T>
Json value(const std::optional<T>& v);
template <class T>
Json value(const std::vector<T>& v);
template <class T>
Json value(const ById<T>& v);
template <class T>
Json value(const T& v);

Json value(const RejectedSummary& v) {
  Json out = Json::object();
  for (int r = 0; r < kRejectionKinds; ++r)
    out[rejection_key(static_cast<Rejection>(r))] = v.by_reason[r];
  out["total"] = v.total;
  return out;
}

template <class T>
Json value(const std::optional<T>& v) {
  return v ? value(*v) : Json(nullptr);
}

template <class T>
Json value(const std::vector<T>& v) {
  Json out = Json::array();
  for (const auto& e : v) out.push_back(value(e));
  return out;
}

template <class T>
Json value(const ById<T>& v) {
  Json out = Json::object();
  for (const auto& [id, e] : v) out[id] = value(e);
  return out;
}

// A scalar as it is; a struct as an object of its fields.
template <class T>
Json value(const T& v) {
  if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return v;
  } else {
    Json out = Json::object();
    fields(v, [&](const char* key, const auto& member) { out[key] = value(member); });
    return out;
  }
}

// ---- Reading: strict, each error names the key (its path from the top, a.b[2].c).

std::string path(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

[[noreturn]] void ill_typed(const Json& j, const std::string& where, const char* wanted) {
  throw std::runtime_error(
      fmt::format("team summary: key \"{}\" should be {}, found {}", where, wanted, j.type_name()));
}

const Json& member(const Json& j, const std::string& where, const std::string& key) {
  const auto it = j.find(key);
  if (it == j.end())
    throw std::runtime_error(fmt::format("team summary: missing key \"{}\"", path(where, key)));
  return *it;
}

void expect(bool ok, const Json& j, const std::string& where, const char* wanted) {
  if (!ok) ill_typed(j, where, wanted);
}

void read(const Json& j, const std::string& where, std::string& out) {
  expect(j.is_string(), j, where, "a string");
  out = j.get<std::string>();
}
void read(const Json& j, const std::string& where, std::uint64_t& out) {
  expect(j.is_number_unsigned() || (j.is_number_integer() && j.get<std::int64_t>() >= 0), j, where,
         "an unsigned integer");
  out = j.get<std::uint64_t>();
}
void read(const Json& j, const std::string& where, int& out) {
  expect(j.is_number_integer(), j, where, "an integer");
  out = j.get<int>();
}
void read(const Json& j, const std::string& where, double& out) {
  expect(j.is_number(), j, where, "a number");
  out = j.get<double>();
}
void read(const Json& j, const std::string& where, bool& out) {
  expect(j.is_boolean(), j, where, "true or false");
  out = j.get<bool>();
}
void read(const Json& j, const std::string& where, std::array<double, 2>& out) {
  expect(j.is_array() && j.size() == 2, j, where, "[lower, upper]");
  read(j[0], where + "[0]", out[0]);
  read(j[1], where + "[1]", out[1]);
}
void read(const Json& j, const std::string& where, RejectedSummary& out);
template <class T>
void read(const Json& j, const std::string& where, std::optional<T>& out);
template <class T>
void read(const Json& j, const std::string& where, std::vector<T>& out);
template <class T>
void read(const Json& j, const std::string& where, ById<T>& out);
template <class T>
void read(const Json& j, const std::string& where, T& out);

void read(const Json& j, const std::string& where, RejectedSummary& out) {
  expect(j.is_object(), j, where, "an object");
  for (int r = 0; r < kRejectionKinds; ++r) {
    const std::string key = rejection_key(static_cast<Rejection>(r));
    if (!j.contains(key)) continue;  // a summary from before the reason existed: none
    read(member(j, where, key), path(where, key), out.by_reason[r]);
  }
  read(member(j, where, "total"), path(where, "total"), out.total);
}

template <class T>
void read(const Json& j, const std::string& where, std::optional<T>& out) {
  if (j.is_null()) {
    out.reset();
    return;
  }
  read(j, where, out.emplace());
}

template <class T>
void read(const Json& j, const std::string& where, std::vector<T>& out) {
  expect(j.is_array(), j, where, "an array");
  out.assign(j.size(), T{});
  for (std::size_t i = 0; i < j.size(); ++i) read(j[i], fmt::format("{}[{}]", where, i), out[i]);
}

template <class T>
void read(const Json& j, const std::string& where, ById<T>& out) {
  expect(j.is_object(), j, where, "an object");
  out.clear();
  for (const auto& [id, e] : j.items()) {
    out.emplace_back(id, T{});
    read(e, path(where, id), out.back().second);
  }
}

template <class T>
void read(const Json& j, const std::string& where, T& out) {
  expect(j.is_object(), j, where, "an object");
  fields(out, [&](const char* key, auto& m) { read(member(j, where, key), path(where, key), m); });
}

}  // namespace

TeamSummary make_team_summary(const Scenario& scenario, const Coordination& coordination,
                              const std::vector<AgentReport>& agents, double duration_seconds,
                              const std::optional<Baseline>& baseline, double started_at) {
  const CoordinationCounters& c = coordination.counters();
  const std::size_t n = scenario.agents.size();
  std::vector<std::uint64_t> tasks(n, 0), successes(n, 0);
  TeamSummary s;
  s.assignments = assignments_of(scenario, coordination, tasks, successes);
  // Executions the agents report beyond what the ledger completed were done twice.
  std::uint64_t executed = 0;
  for (const auto& a : agents) executed += a.status ? a.status->executed : 0;
  s.scenario = scenario.name;
  s.seed = scenario.seed;
  s.protocol = scenario.team.protocol == Protocol::Predict ? "predict" : "ask";
  s.max_in_flight = scenario.team.max_in_flight;
  s.duration_s = duration_seconds;
  s.started_at_monotonic_s = started_at;
  s.tasks_expected = scenario.tasks_per_run;
  s.tasks_published = c.tasks_published;
  s.tasks_completed = c.tasks_completed;
  // Stopped, an open-ended team's unfinished tasks are in flight, in its ledger; a finite run's
  // are lost.
  (scenario.open_ended() ? s.tasks_in_flight : s.tasks_lost) = coordination.unfinished();
  s.tasks_duplicated = executed > c.tasks_completed ? executed - c.tasks_completed : 0;
  s.successes = c.successes;
  s.agreements = c.agreements;
  s.disagreements = c.disagreements;
  s.negotiations = c.negotiations;
  s.rounds = c.negotiation_rounds;
  s.negotiated_agreements = c.negotiated_agreements;
  s.fallbacks = c.fallbacks;
  s.team_total_reward = team_total_reward(scenario, coordination);
  s.agents_lost = c.agents_lost;
  s.reallocations = c.reallocations;
  s.refusals = c.refusals;
  s.missed = c.missed;
  s.faults = faults_of(scenario, coordination, started_at);
  s.negotiation = negotiation_of(scenario, c);
  if (baseline) {
    s.baseline =
        BaselineSummary{baseline->description, baseline->team_total_reward, baseline->successes,
                        s.team_total_reward - baseline->team_total_reward};
  }
  s.timeouts = c.timeouts;
  s.preferences_asked = c.asked;
  s.preferences_predicted = c.predicted;
  s.belief_updates = {c.belief_full,
                      c.belief_deltas,
                      c.belief_delta_entries,
                      c.belief_gaps,
                      replicates_beliefs(scenario),
                      c.beliefs_checked,
                      c.belief_divergences};
  s.rejected = rejected_of(c);
  s.agents = agents_of(scenario, coordination, agents, tasks, successes);
  return s;
}

nlohmann::ordered_json to_json(const TeamSummary& s) {
  Json out = value(s);
  if (s.failover) out["failover"] = value(*s.failover);
  for (const auto& [key, v] : s.extra.items()) out[key] = v;
  return out;
}

nlohmann::ordered_json team_summary_json(const Scenario& scenario, const Coordination& coordination,
                                         const std::vector<AgentReport>& agents,
                                         double duration_seconds,
                                         const std::optional<Baseline>& baseline,
                                         double started_at) {
  return to_json(
      make_team_summary(scenario, coordination, agents, duration_seconds, baseline, started_at));
}

TeamSummary team_summary_from_json(const nlohmann::ordered_json& j) {
  if (!j.is_object()) ill_typed(j, "(the summary)", "an object");
  TeamSummary s;
  std::set<std::string> known{"failover"};
  fields(s, [&](const char* key, auto& m) {
    known.insert(key);
    read(member(j, "", key), key, m);
  });
  const auto failover = j.find("failover");
  if (failover != j.end()) read(*failover, "failover", s.failover);
  for (const auto& [key, v] : j.items()) {
    if (!known.count(key)) s.extra[key] = v;
  }
  return s;
}

TeamSummary read_team_summary(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the team summary", file));
  try {
    return team_summary_from_json(Json::parse(in));
  } catch (const Json::exception& e) {
    throw std::runtime_error(fmt::format("{}: the team summary is not JSON: {}", file, e.what()));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{}: {}", file, e.what()));
  }
}

std::string team_summary_table(const TeamSummary& s) {
  std::string out =
      s.tasks_expected == 0
          ? fmt::format(
                "team {} (open-ended) — {} tasks completed, {} in flight, in {:.2f} s ({} "
                "protocol)\n",
                s.scenario, s.tasks_completed, s.tasks_in_flight, s.duration_s, s.protocol)
          : fmt::format("team {} — {} of {} tasks completed in {:.2f} s ({} protocol)\n",
                        s.scenario, s.tasks_completed, s.tasks_expected, s.duration_s, s.protocol);
  out += fmt::format(
      "lost {}  duplicated {}  agreements {}  disagreements {}  timeouts {}  rejected samples {}",
      s.tasks_lost, s.tasks_duplicated, s.agreements, s.disagreements, s.timeouts,
      s.rejected.total);
  if (s.missed > 0) out += fmt::format("  missed in queues {}", s.missed);
  out += "\n";
  out += fmt::format(
      "negotiations {} ({} rounds; {} agreed, {} fallbacks)  team total reward {:.3f}",
      s.negotiations, s.rounds, s.negotiated_agreements, s.fallbacks, s.team_total_reward);
  if (s.baseline) {
    out += fmt::format(" (negotiation off, same seed: {:.3f})", s.baseline->team_total_reward);
  }
  out += "\n\n";
  out += fmt::format("{:<10} {:<6} {:>6} {:>9} {:>8}  {:<22} {}\n", "agent", "kind", "tasks",
                     "successes", "success%", "true capabilities", "learned bounds (by a robot)");
  for (const auto& [id, a] : s.agents) {
    std::string truth, bounds;
    for (double v : a.true_capabilities) truth += fmt::format("{:.2f} ", v);
    for (const auto& b : a.learned_bounds) bounds += fmt::format("[{:.2f}, {:.2f}] ", b[0], b[1]);
    const double success_rate =
        a.tasks > 0 ? 100.0 * static_cast<double>(a.successes) / static_cast<double>(a.tasks) : 0.0;
    out += fmt::format("{:<10} {:<6} {:>6} {:>9} {:>8.1f}  {:<22} {}\n", id, a.kind, a.tasks,
                       a.successes, success_rate, truth, bounds);
  }
  for (const auto& [id, a] : s.agents) {
    if (!a.capacity) continue;
    out += fmt::format(
        "{:<10} at the end of the shift: workload U {:.2f}, fatigue F̂ {:.2f} ± {:.2f}\n", id,
        a.capacity->workload, a.capacity->fatigue, a.capacity->fatigue_sd);
  }
  return out;
}

}  // namespace trustalloc::report
