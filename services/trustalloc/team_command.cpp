#include "cli_support.hpp"
#include "commands.hpp"

#include "trustalloc/bench/team_status.hpp"
#include "trustalloc/launch/adversaries.hpp"
#include "trustalloc/launch/fault_injection.hpp"
#include "trustalloc/launch/team_run.hpp"
#include "trustalloc/report/json_report.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace trustalloc::cli {
namespace {

nlohmann::ordered_json status_json(const bench::TeamStatus& h, int domain) {
  const Scenario& scenario = h.scenario;
  nlohmann::ordered_json agents = nlohmann::ordered_json::object();
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a) {
    nlohmann::ordered_json e = {{"kind", to_string(scenario.agents[a].kind)},
                                {"alive", h.status[a].has_value()}};
    if (h.status[a]) {
      e["load"] = h.status[a]->load;
      e["executed"] = h.status[a]->executed;
      e["successes"] = h.status[a]->successes;
      e["rejected_samples"] = h.status[a]->rejected;
      if (h.status[a]->capacity) {
        e["capacity"] = {{"workload", h.status[a]->workload},
                         {"fatigue", h.status[a]->fatigue},
                         {"fatigue_sd", h.status[a]->fatigue_sd}};
      }
    }
    if (h.viewer) e["learned_bounds"] = report::bounds_json(h.beliefs[*h.viewer]->beliefs[a]);
    if (h.beliefs[a]) e["outcomes_learned"] = h.beliefs[a]->version;
    agents[scenario.agents[a].id] = e;
  }
  nlohmann::ordered_json out = {
      {"domain", domain}, {"agents", agents}, {"liveliness_lost", h.lost}};
  if (h.coordinator) {
    out["coordinator"] = {{"tasks_published", h.coordinator->tasks_published},
                          {"tasks_completed", h.coordinator->tasks_completed},
                          {"tasks_pending", h.coordinator->tasks_pending},
                          {"finished", h.coordinator->finished}};
  }
  return out;
}

void print_status(const bench::TeamStatus& h, int domain) {
  const Scenario& scenario = h.scenario;
  std::cout << fmt::format("team {} on domain {}\n", scenario.name, domain);
  if (h.coordinator) {
    std::cout << fmt::format("coordinator: {} tasks published, {} completed, {} pending{}\n",
                             h.coordinator->tasks_published, h.coordinator->tasks_completed,
                             h.coordinator->tasks_pending,
                             h.coordinator->finished ? " (finished)" : "");
  } else {
    std::cout << "coordinator: not heard from\n";
  }
  std::cout << fmt::format("{:<10} {:<6} {:<6} {:>5} {:>9} {:>9} {:>8}  {}\n", "agent", "kind",
                           "alive", "load", "executed", "successes", "learned", "learned bounds");
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a) {
    std::string bounds;
    if (h.viewer) {
      const Bounds& b = h.beliefs[*h.viewer]->beliefs[a];
      for (int i = 0; i < b.dimensions(); ++i)
        bounds += fmt::format("[{:.2f}, {:.2f}] ", b.lower[i], b.upper[i]);
    }
    const auto& st = h.status[a];
    std::cout << fmt::format("{:<10} {:<6} {:<6} {:>5} {:>9} {:>9} {:>8}  {}\n",
                             scenario.agents[a].id, to_string(scenario.agents[a].kind),
                             st ? "yes" : "no", st ? st->load : 0, st ? st->executed : 0,
                             st ? st->successes : 0, h.beliefs[a] ? h.beliefs[a]->version : 0,
                             bounds);
  }
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a) {  // people over a shift
    const auto& st = h.status[a];
    if (!st || !st->capacity) continue;
    std::cout << fmt::format("{:<10} workload U {:.2f}, fatigue F̂ {:.2f} ± {:.2f}\n",
                             scenario.agents[a].id, st->workload, st->fatigue, st->fatigue_sd);
  }
}

int run_status(const BenchCommand<bench::TeamStatusOptions>& c) {
  const bench::TeamStatus heard = bench::team_status(c.bench);
  if (c.json) {
    std::cout << status_json(heard, c.bench.domain).dump(2) << "\n";
  } else {
    print_status(heard, c.bench.domain);
  }
  return kOk;
}

// `team run`: the run (launch::run_team), then the summary's tables, or why there is none.
int run_and_report(const launch::TeamRunOptions& o) {
  const launch::TeamRunResult r = launch::run_team(o);
  if (!r.failure.empty()) {
    std::cerr << "team: " << r.failure << "\n";
    return kFailure;
  }
  std::cout << report::team_summary_table(r.summary);
  const auto& extra = r.summary.extra;  // what team run added
  if (extra.contains("faults_injected")) {
    std::cout << "\nfaults (seconds from the start of the team's processes)\n"
              << launch::faults_table(extra["faults_injected"]);
  }
  if (extra.contains("adversaries"))
    std::cout << "\nadversaries\n" << launch::adversaries_table(extra);
  std::cout << "\nsummary written to " << o.summary << "\n";
  return r.passed() ? kOk : kFailure;
}

// `team report`: a summary written by a coordinator (a container's, say) as `team run` prints it.
struct ReportOptions {
  std::string summary;
  bool check = false;
};

int run_report(const ReportOptions& o) {
  const report::TeamSummary s = report::read_team_summary(o.summary);
  std::cout << report::team_summary_table(s);
  if (!o.check) return kOk;
  const bool complete =
      s.tasks_completed == s.tasks_published &&
      (s.tasks_expected == 0 || s.tasks_completed == static_cast<std::uint64_t>(s.tasks_expected));
  if (complete && s.tasks_lost == 0 && s.tasks_duplicated == 0) return kOk;
  std::cerr << fmt::format("team: {} of {} tasks completed, {} lost, {} duplicated\n",
                           s.tasks_completed, s.tasks_published, s.tasks_lost, s.tasks_duplicated);
  return kFailure;
}

}  // namespace

Action add_team(CLI::App& app) {
  CLI::App* team = app.add_subcommand("team", "Run or inspect a distributed team over DDS");
  team->require_subcommand(1);
  auto run = std::make_shared<launch::TeamRunOptions>();
  CLI::App* run_cmd = team->add_subcommand(
      "run",
      "Start the coordinator, every agent and the task source as processes on this machine (or "
      "over network namespaces with --hosts), inject the scenario's faults, wait for the "
      "scenario's "
      "tasks, stop everything, write the summary");
  run_cmd->add_option("--scenario", run->scenario, "Team scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--summary", run->summary, "Where the summary JSON goes")->required();
  run_cmd->add_option("--domain", run->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  run_cmd->add_option("--transport", run->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  run_cmd->add_option("--logs", run->logs,
                      "Directory for the processes' logs (default: next to the summary)");
  run_cmd->add_option("--timeout", run->timeout, "Seconds before giving up")->capture_default_str();
  run_cmd
      ->add_option("--rate", run->rate,
                   "Tasks per second from the task source (0: as fast as taken)")
      ->capture_default_str();
  run_cmd
      ->add_option(
          "--hosts", run->hosts,
          "Spread the team over N network namespaces made for the run (root; removed afterwards): "
          "coordinator and task source on host 0, agents round-robin on hosts 1..N-1, UDP only. "
          "0: every process on this host")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  run_cmd->add_flag(
      "--discovery-server", run->discovery_server,
      "Run fast-discovery-server (on host 0 with --hosts) and make every service its client "
      "instead of discovering by multicast");
  run_cmd
      ->add_option("--time-scale", run->time_scale,
                   "A scenario with time: shift seconds per real second (480: an 8-hour shift in "
                   "a minute); required with a time block")
      ->check(CLI::PositiveNumber);
  auto up = std::make_shared<launch::TeamRunOptions>();
  up->until_stopped = true;
  auto up_dir = std::make_shared<std::string>("team-up");
  CLI::App* up_cmd = team->add_subcommand(
      "up",
      "Start an open-ended team (a scenario without tasks.count): the coordinator and every agent "
      "as processes, no task source of its own; tasks come from the scenario's sources at any "
      "time. Runs until SIGINT/SIGTERM, then stops everything and writes the summary");
  up_cmd->add_option("--scenario", up->scenario, "Team scenario file (no tasks.count)")
      ->required()
      ->check(CLI::ExistingFile);
  up_cmd->add_option("--domain", up->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  up_cmd
      ->add_option("--dir", *up_dir,
                   "Directory of the logs, the ledger (coordinator.sqlite) and summary.json")
      ->capture_default_str();
  up_cmd->add_option("--transport", up->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  up_cmd->add_flag("--discovery-server", up->discovery_server,
                   "Run fast-discovery-server and make every service its client");
  auto status_command = std::make_shared<BenchCommand<bench::TeamStatusOptions>>();
  bench::TeamStatusOptions* status = &status_command->bench;
  CLI::App* status_cmd = team->add_subcommand(
      "status", "Show a running team: agents, liveliness, load, learned bounds");
  status_cmd
      ->add_option("--scenario", status->scenario,
                   "Team scenario file (default: the team as its coordinator describes it on the "
                   "domain, trustalloc/team)")
      ->check(CLI::ExistingFile);
  status_cmd->add_option("--domain", status->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  status_cmd->add_option("--transport", status->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  status_cmd->add_option("--seconds", status->seconds, "Longest time to listen for the team")
      ->capture_default_str();
  status_cmd->add_flag("--json", status_command->json, "Print one JSON object");
  status_cmd->add_option(
      "--discovery-server", status->discovery_server,
      "IPv4:PORT of the team's Fast DDS discovery server (default: multicast discovery)");
  auto report_options = std::make_shared<ReportOptions>();
  CLI::App* report_cmd = team->add_subcommand(
      "report", "Print a team's summary JSON (written by a coordinator) as `team run` prints it");
  report_cmd->add_option("--summary", report_options->summary, "The summary JSON")
      ->required()
      ->check(CLI::ExistingFile);
  report_cmd->add_flag("--check", report_options->check,
                       "Exit 1 unless every task was completed, none lost, none duplicated");
  return [run, status_command, run_cmd, report_options, report_cmd, up, up_dir, up_cmd] {
    if (report_cmd->parsed()) return run_report(*report_options);
    if (up_cmd->parsed()) {
      up->logs = *up_dir;
      up->summary = (std::filesystem::path(*up_dir) / "summary.json").string();
      return run_and_report(*up);
    }
    return run_cmd->parsed() ? run_and_report(*run) : run_status(*status_command);
  };
}

}  // namespace trustalloc::cli
