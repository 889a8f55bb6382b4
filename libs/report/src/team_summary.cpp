#include "trustalloc/report/team_summary.hpp"

#include "trustalloc/report/json_report.hpp"

#include "trustalloc/core/team_simulation.hpp"

#include <fmt/format.h>

namespace trustalloc::report {

namespace {

using Json = nlohmann::ordered_json;

// Every decided task, in arrival order; counts each agent's tasks and successes.
Json assignments_json(const Scenario& scenario, const Coordination& coordination,
                      std::vector<std::uint64_t>& tasks, std::vector<std::uint64_t>& successes) {
  nlohmann::ordered_json assignments = nlohmann::ordered_json::array();
  for (std::uint64_t id : coordination.order()) {
    const LedgerEntry* e = coordination.entry(id);
    if (e->state == TaskState::Queued || e->state == TaskState::Deciding) continue;
    ++tasks[e->assignee];
    if (e->state == TaskState::Succeeded) ++successes[e->assignee];
    assignments.push_back({{"task", id},
                           {"agent", scenario.agents[e->assignee].id},
                           {"success", e->state == TaskState::Succeeded},
                           {"agreed", e->agreed},
                           {"negotiation_rounds", e->negotiation_rounds}});
  }
  return assignments;
}

// Dropped samples by reason, and their total.
Json rejected_json(const CoordinationCounters& c) {
  nlohmann::ordered_json rejected = nlohmann::ordered_json::object();
  std::uint64_t rejected_total = 0;
  for (int r = 0; r < kRejectionKinds; ++r) {
    rejected[rejection_key(static_cast<Rejection>(r))] = c.rejected[r];
    rejected_total += c.rejected[r];
  }
  rejected["total"] = rejected_total;

  return rejected;
}

// Per agent: what it did, and what the team learned of it.
Json agents_json(const Scenario& scenario, const Coordination& coordination,
                 const std::vector<AgentReport>& agents, const std::vector<std::uint64_t>& tasks,
                 const std::vector<std::uint64_t>& successes) {
  const std::size_t n = scenario.agents.size();
  nlohmann::ordered_json per_agent = nlohmann::ordered_json::object();
  const auto& mirror = coordination.beliefs();
  // The learned bounds of an agent as a robot teammate sees it (artificial trust, fitted).
  std::optional<AgentIndex> robot_view;
  for (AgentIndex a = 0; a < n && !robot_view; ++a) {
    if (scenario.agents[a].kind == AgentKind::Robot) robot_view = a;
  }
  for (AgentIndex a = 0; a < n; ++a) {
    const AgentSpec& spec = scenario.agents[a];
    nlohmann::ordered_json beliefs = nlohmann::ordered_json::object();
    for (AgentIndex trustor = 0; trustor < n; ++trustor) {
      beliefs[scenario.agents[trustor].id] = bounds_json(mirror[trustor].beliefs[a]);
    }
    const AgentIndex viewer = robot_view.value_or(a);
    nlohmann::ordered_json entry = {
        {"kind", to_string(spec.kind)},
        {"tasks", tasks[a]},
        {"successes", successes[a]},
        {"executed", agents[a].status ? agents[a].status->executed : 0},
        {"rejected_samples", agents[a].status ? agents[a].status->rejected : 0},
        {"lost", agents[a].lost},
        {"true_capabilities",
         std::vector<double>(spec.capabilities.data(),
                             spec.capabilities.data() + spec.capabilities.size())},
        {"learned_bounds", bounds_json(mirror[viewer].beliefs[a])},
        {"learned_by", scenario.agents[viewer].id},
        {"beliefs", beliefs}};
    per_agent[spec.id] = entry;
  }
  return per_agent;
}

// The agents the coordinator lost, relative to `started_at`.
Json faults_json(const Scenario& scenario, const Coordination& coordination, double started_at) {
  nlohmann::ordered_json faults = nlohmann::ordered_json::array();
  for (const auto& f : coordination.faults()) {
    nlohmann::ordered_json reallocated = nlohmann::ordered_json::array();
    for (auto id : f.reallocated) reallocated.push_back(id);
    faults.push_back(
        {{"agent", scenario.agents[f.agent].id},
         {"lost_at_s", f.lost_at - started_at},
         {"back_at_s", f.back_at ? nlohmann::ordered_json(*f.back_at - started_at) : nullptr},
         {"reallocated", reallocated},
         {"reallocation_after_s",
          f.reallocated_at ? nlohmann::ordered_json(*f.reallocated_at - f.lost_at) : nullptr}});
  }
  return faults;
}

}  // namespace

nlohmann::ordered_json team_summary_json(const Scenario& scenario, const Coordination& coordination,
                                         const std::vector<AgentReport>& agents,
                                         double duration_seconds,
                                         const std::optional<Baseline>& baseline,
                                         double started_at) {
  const CoordinationCounters& c = coordination.counters();
  const std::size_t n = scenario.agents.size();
  std::vector<std::uint64_t> tasks(n, 0), successes(n, 0);
  const Json assignments = assignments_json(scenario, coordination, tasks, successes);
  // Executions the agents report beyond what the ledger completed were done twice.
  std::uint64_t executed = 0;
  for (const auto& a : agents) executed += a.status ? a.status->executed : 0;
  const std::uint64_t duplicated = executed > c.tasks_completed ? executed - c.tasks_completed : 0;

  const Json rejected = rejected_json(c);
  const Json per_agent = agents_json(scenario, coordination, agents, tasks, successes);
  const double reward = team_total_reward(scenario, coordination);
  nlohmann::ordered_json negotiation = {
      {"enabled", scenario.team.negotiation.enabled},
      {"strategy", negotiation::to_string(scenario.team.negotiation.strategy)},
      {"negotiations", c.negotiations},
      {"rounds", c.negotiation_rounds},
      {"agreements", c.negotiated_agreements},
      {"fallbacks", c.fallbacks},
      {"mean_rounds", c.negotiations ? static_cast<double>(c.negotiation_rounds) /
                                           static_cast<double>(c.negotiations)
                                     : 0.0}};
  nlohmann::ordered_json base = nullptr;
  if (baseline) {
    base = {{"description", baseline->description},
            {"team_total_reward", baseline->team_total_reward},
            {"successes", baseline->successes},
            {"reward_difference", reward - baseline->team_total_reward}};
  }
  const Json faults = faults_json(scenario, coordination, started_at);
  return {{"scenario", scenario.name},
          {"seed", scenario.seed},
          {"protocol", scenario.team.protocol == Protocol::Predict ? "predict" : "ask"},
          {"max_in_flight", scenario.team.max_in_flight},
          {"duration_s", duration_seconds},
          {"started_at_monotonic_s", started_at},  // every *_at_s below is relative to it
          {"tasks_expected", scenario.tasks_per_run},
          {"tasks_published", c.tasks_published},
          {"tasks_completed", c.tasks_completed},
          {"tasks_lost", coordination.unfinished()},
          {"tasks_duplicated", duplicated},
          {"successes", c.successes},
          {"agreements", c.agreements},
          {"disagreements", c.disagreements},
          {"negotiations", c.negotiations},
          {"rounds", c.negotiation_rounds},
          {"negotiated_agreements", c.negotiated_agreements},
          {"fallbacks", c.fallbacks},
          {"team_total_reward", reward},
          {"agents_lost", c.agents_lost},
          {"reallocations", c.reallocations},
          {"refusals", c.refusals},
          {"faults", faults},
          {"negotiation", negotiation},
          {"baseline", base},
          {"timeouts", c.timeouts},
          {"preferences_asked", c.asked},
          {"preferences_predicted", c.predicted},
          {"belief_updates",
           {{"full", c.belief_full},
            {"deltas", c.belief_deltas},
            {"delta_entries", c.belief_delta_entries},
            {"gaps", c.belief_gaps}}},
          {"rejected", rejected},
          {"agents", per_agent},
          {"assignments", assignments}};
}

std::string team_summary_table(const nlohmann::ordered_json& s) {
  std::string out = fmt::format("team {} — {} of {} tasks completed in {:.2f} s ({} protocol)\n",
                                s.value("scenario", "?"), s.value("tasks_completed", 0),
                                s.value("tasks_expected", 0), s.value("duration_s", 0.0),
                                s.value("protocol", "?"));
  out += fmt::format(
      "lost {}  duplicated {}  agreements {}  disagreements {}  timeouts {}  rejected samples {}\n",
      s.value("tasks_lost", 0), s.value("tasks_duplicated", 0), s.value("agreements", 0),
      s.value("disagreements", 0), s.value("timeouts", 0), s["rejected"].value("total", 0));
  out += fmt::format(
      "negotiations {} ({} rounds; {} agreed, {} fallbacks)  team total reward {:.3f}",
      s.value("negotiations", 0), s.value("rounds", 0), s.value("negotiated_agreements", 0),
      s.value("fallbacks", 0), s.value("team_total_reward", 0.0));
  if (s.contains("baseline") && s["baseline"].is_object()) {
    out += fmt::format(" (negotiation off, same seed: {:.3f})",
                       s["baseline"].value("team_total_reward", 0.0));
  }
  out += "\n\n";
  out += fmt::format("{:<10} {:<6} {:>6} {:>9} {:>8}  {:<22} {}\n", "agent", "kind", "tasks",
                     "successes", "success%", "true capabilities", "learned bounds (by a robot)");
  for (const auto& [id, a] : s["agents"].items()) {
    std::string truth, bounds;
    for (const auto& v : a["true_capabilities"]) truth += fmt::format("{:.2f} ", v.get<double>());
    for (const auto& b : a["learned_bounds"]) {
      bounds += fmt::format("[{:.2f}, {:.2f}] ", b[0].get<double>(), b[1].get<double>());
    }
    const double tasks = a["tasks"].get<double>();
    out += fmt::format(
        "{:<10} {:<6} {:>6} {:>9} {:>8.1f}  {:<22} {}\n", id, a["kind"].get<std::string>(),
        a["tasks"].get<std::uint64_t>(), a["successes"].get<std::uint64_t>(),
        tasks > 0 ? 100.0 * a["successes"].get<double>() / tasks : 0.0, truth, bounds);
  }
  return out;
}

}  // namespace trustalloc::report
