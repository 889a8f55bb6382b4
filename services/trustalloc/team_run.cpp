#include "team_run.hpp"

#include "trustalloc/launch/adversaries.hpp"

#include "cli_support.hpp"
#include "commands.hpp"
#include "trustalloc/launch/fault_injection.hpp"
#include "trustalloc/launch/netns.hpp"
#include "trustalloc/launch/process.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/report/team_summary.hpp"
#include "trustalloc/service/shared_memory.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

namespace trustalloc::cli {
using namespace trustalloc::launch;  // the CLI drives the launch library
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) {
  g_interrupted = 1;
}

// The team's processes. Leaving the scope, also by an exception, stops whoever still runs —
// declared after the network lab, so before the namespaces are removed.
struct Team {
  std::vector<Child> children;
  ~Team() { stop_all(children); }
};

// Where a link cut or a wrong option can be pointed at in the scenario.
[[noreturn]] void bad_fault(const std::string& file, const FaultSpec& f, std::size_t index,
                            const std::string& expected, const std::string& got) {
  throw config::ConfigError(file, f.line, 0, "faults[" + std::to_string(index) + "].cut", expected,
                            got);
}

}  // namespace

int run_team(const TeamRunOptions& o) {
  const auto scenario_file = config::load_scenario_file(o.scenario);  // fail early on a bad file
  const Scenario& scenario = scenario_file.scenario;
  const Deployment& deployment = scenario_file.deployment;
  for (std::size_t i = 0; i < deployment.faults.size(); ++i) {
    const FaultSpec& f = deployment.faults[i];
    if (f.kind != FaultSpec::Kind::CutLink) continue;
    if (o.hosts == 0) {
      bad_fault(o.scenario, f, i,
                "--hosts N (N ≥ 2): a link cut needs the team spread over network namespaces",
                "a run on one host (no --hosts)");
    }
    if (o.hosts < 2)
      bad_fault(o.scenario, f, i, "--hosts N with N ≥ 2 (agents on their own hosts)", "--hosts 1");
  }
  const bool has_coordinator_kill =
      std::any_of(deployment.faults.begin(), deployment.faults.end(),
                  [](const FaultSpec& f) { return f.kind == FaultSpec::Kind::KillCoordinator; });
  const bool standby = scenario.team.standby_coordinator || has_coordinator_kill;

  const fs::path bin = own_directory();
  const fs::path logs = o.logs.empty()
                            ? fs::path(fs::path(o.summary).replace_extension("").string() + "-logs")
                            : fs::path(o.logs);
  fs::create_directories(logs);
  fs::remove(o.summary);
  if (!std::getenv("SPDLOG_LEVEL")) setenv("SPDLOG_LEVEL", "info", 1);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  // The network: N namespaces; the coordinator(s), the task source and the discovery server on
  // host 0, the agents round-robin over hosts 1..N-1.
  std::optional<NetworkLab> lab;
  if (o.hosts > 0) lab.emplace(fmt::format("ta{}-", o.domain), o.hosts);
  auto host_of_agent = [&](std::size_t i) {
    return o.hosts >= 2 ? 1 + static_cast<int>(i) % (o.hosts - 1) : 0;
  };
  std::vector<std::pair<std::string, int>> placement;
  for (std::size_t i = 0; i < scenario.agents.size(); ++i)
    placement.emplace_back(scenario.agents[i].id, host_of_agent(i));

  // Across namespaces every process must use UDP: Fast DDS's shared-memory transport (and data
  // sharing) would go through /dev/shm, which all namespaces share, and bypass the veth links —
  // a cut link would then cut nothing.
  const std::string transport = lab ? "udp" : o.transport;
  std::vector<std::string> common = {
      "--scenario", o.scenario, "--domain", std::to_string(o.domain), "--transport", transport};
  std::string discovery_address;
  if (o.discovery_server) {
    discovery_address = fmt::format("{}:{}", lab ? lab->address(0) : "127.0.0.1", 11811 + o.domain);
    common.insert(common.end(), {"--discovery-server", discovery_address});
  }
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  // Every team process says at exit whom it accepted samples from (adversaries.hpp).
  std::vector<std::string> team_names;
  auto provenance = [&](const std::string& name) {
    team_names.push_back(name);
    const fs::path file = logs / (name + ".provenance.json");
    fs::remove(file);
    return std::vector<std::string>{"--provenance", file.string()};
  };
  auto with_provenance = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = with(std::move(extra));
    const auto p = provenance(name);
    args.insert(args.end(), p.begin(), p.end());
    return args;
  };
  // Starts `binary args` on `host` (here when there is no lab).
  auto launch = [&](const std::string& name, int host, const fs::path& binary,
                    std::vector<std::string> args, bool append = false) {
    const fs::path log = logs / (name + ".log");
    if (!lab) return spawn(name, binary, std::move(args), log, append);
    std::vector<std::string> prefix = lab->exec_prefix(host);
    args.insert(args.begin(), binary.string());
    args.insert(args.begin(), prefix.begin() + 1, prefix.end());
    return spawn(name, prefix.front(), std::move(args), log, append);
  };

  Team team;
  auto& children = team.children;
  if (o.discovery_server) {
    const auto colon = discovery_address.rfind(':');
    children.push_back(launch("discovery-server", 0, "fast-discovery-server",
                              {"-i", "0", "-l", discovery_address.substr(0, colon), "-p",
                               discovery_address.substr(colon + 1)}));
  }
  // Every agent keeps its evidence in SQLite, so that one restarted after a kill resumes. A file
  // left by an earlier run would make this run start from what that one learned: removed.
  std::vector<std::vector<std::string>> agent_args;
  std::vector<std::size_t> agent_child;
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const std::string& id = scenario.agents[i].id;
    const fs::path state = logs / (id + ".sqlite");
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(state.string() + suffix);
    agent_args.push_back(with_provenance(id, {"--agent", id, "--state", state.string()}));
    agent_child.push_back(children.size());
    children.push_back(launch(id, host_of_agent(i), bin / "trust-agent", agent_args.back()));
  }
  const std::size_t primary = children.size();
  const double primary_started = monotonic_now();
  children.push_back(launch("coordinator", 0, bin / "coordinator",
                            with_provenance("coordinator", {"--summary", o.summary})));
  std::optional<std::size_t> backup;
  double backup_started = 0;
  if (standby) {
    backup = children.size();
    backup_started = monotonic_now();
    children.push_back(
        launch("coordinator-standby", 0, bin / "coordinator",
               with_provenance("coordinator-standby", {"--summary", o.summary, "--standby"})));
  }
  children.push_back(launch("task-source", 0, bin / "task-source",
                            with_provenance("task-source", {"--rate", std::to_string(o.rate)})));
  const double zero = monotonic_now();  // time 0 of the faults' schedule
  std::string where = "on this host";
  if (lab) {
    where = fmt::format("on {} hosts ({} … {}; coordinator{} and task source on {}", o.hosts,
                        lab->name(0), lab->name(o.hosts - 1), standby ? "s" : "", lab->name(0));
    for (const auto& [agent, host] : placement)
      where += fmt::format(", {} on {}", agent, lab->name(host));
    where += ")";
  }
  std::cerr << fmt::format(
      "team: {} agents, {}a task source on domain {} {}{}; logs in {}\n", scenario.agents.size(),
      standby ? "a coordinator and a standby, " : "a coordinator, ", o.domain, where,
      o.discovery_server ? ", discovery server " + discovery_address : "", logs.string());

  auto agent_index = [&](const std::string& id) { return scenario.agent_index(id); };
  FaultActions actions;
  actions.kill_agent = [&](const std::string& id) -> pid_t {
    Child& c = children[agent_child[agent_index(id)]];
    if (reap(c, false)) return -1;
    kill(c.pid, SIGKILL);
    reap(c, true);
    std::cerr << fmt::format("team: killed {} (pid {}) at {:.2f} s\n", id, c.pid,
                             monotonic_now() - zero);
    return c.pid;
  };
  actions.restart_agent = [&](const std::string& id) {
    const std::size_t a = agent_index(id);
    children[agent_child[a]] =
        launch(id, host_of_agent(a), bin / "trust-agent", agent_args[a], true);
    std::cerr << fmt::format("team: restarted {} (pid {}) at {:.2f} s\n", id,
                             children[agent_child[a]].pid, monotonic_now() - zero);
  };
  actions.kill_coordinator = [&]() -> pid_t {
    Child& c = children[primary];
    if (reap(c, false)) return -1;
    kill(c.pid, SIGKILL);
    reap(c, true);
    std::cerr << fmt::format("team: killed the coordinator (pid {}) at {:.2f} s\n", c.pid,
                             monotonic_now() - zero);
    return c.pid;
  };
  actions.host_of = [&](const std::string& id) { return host_of_agent(agent_index(id)); };
  actions.cut = [&](int host) {
    lab->cut(host);
    std::cerr << fmt::format("team: cut {} off at {:.2f} s\n", lab->name(host),
                             monotonic_now() - zero);
  };
  actions.restore = [&](int host) {
    lab->restore(host);
    std::cerr << fmt::format("team: restored {} at {:.2f} s\n", lab->name(host),
                             monotonic_now() - zero);
  };
  FaultPlan plan(deployment.faults, zero, actions);

  // The adversaries: `trustalloc rogue` on host 0, each on its own schedule.
  std::vector<Child> rogues(deployment.adversaries.size());
  std::vector<double> rogue_started(deployment.adversaries.size(), -1.0);
  const std::vector<std::string> rogue_common = {
      "--scenario", o.scenario, "--domain", std::to_string(o.domain), "--transport", transport};
  auto start_due_rogues = [&](double now) {
    for (std::size_t i = 0; i < rogues.size(); ++i) {
      const AdversarySpec& a = deployment.adversaries[i];
      if (rogue_started[i] >= 0 || now - zero < a.at) continue;
      rogue_started[i] = now - zero;
      const std::string name = adversary_name(a, i);
      rogues[i] = launch(name, 0, bin / "trustalloc", adversary_args(a, i, rogue_common));
      std::cerr << fmt::format("team: started {} at {:.2f} s\n", name, now - zero);
    }
  };

  // The run is over when no coordinator is left, or a few seconds after one finished (wrote the
  // summary and exited by itself): a standby whose primary finished exits by itself too.
  auto finished_by_itself = [&](std::size_t i) {
    const Child& c = children[i];
    return c.exited && WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
  };
  bool timed_out = false;
  std::optional<double> finished_at;
  std::vector<bool> reported(children.size(), false);
  while (!g_interrupted) {
    const double now = monotonic_now();
    if (now - zero > o.timeout) {
      timed_out = true;
      break;
    }
    if (!finished_at) {  // nothing is injected once the run's work is done
      plan.tick(now);
      start_due_rogues(now);
    }
    for (auto& r : rogues) {
      if (r.pid > 0 && !r.exited) reap(r, false);
    }
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!children[i].exited && reap(children[i], false) && !reported[i]) {
        reported[i] = true;
        const int st = children[i].status;
        if (!(WIFEXITED(st) && WEXITSTATUS(st) == 0)) {
          std::cerr << fmt::format("team: {} ended by itself ({} {})\n", children[i].name,
                                   WIFEXITED(st) ? "exit" : "signal",
                                   WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st));
        }
      }
    }
    const bool coordinator_alive =
        !children[primary].exited || (backup && !children[*backup].exited);
    if (!coordinator_alive) break;
    if (!finished_at && (finished_by_itself(primary) || (backup && finished_by_itself(*backup))) &&
        fs::exists(o.summary)) {
      finished_at = now;
    }
    if (finished_at && now - *finished_at > 5.0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  plan.finish();
  // A rogue ends by itself when its time is up and then reports; give it that long.
  for (std::size_t i = 0; i < rogues.size(); ++i) {
    if (rogues[i].pid <= 0) continue;
    const double until = zero + rogue_started[i] + deployment.adversaries[i].duration +
                         20.0;  // + waiting to be heard
    while (!rogues[i].exited && !reap(rogues[i], false) && monotonic_now() < until &&
           !g_interrupted) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::vector<Child> started_rogues;
  for (auto& r : rogues) {
    if (r.pid > 0) started_rogues.push_back(r);
  }
  stop_all(started_rogues);
  stop_all(children);
  // SIGKILL left the dead processes' shared-memory files; the rest of the team has closed.
  for (pid_t pid : plan.killed()) service::remove_shared_memory_of(pid, o.domain);
  lab.reset();  // the namespaces go now, before anyone looks at the result

  if (g_interrupted) {
    std::cerr << "team: interrupted\n";
    return kFailure;
  }
  if (timed_out) {
    std::cerr << fmt::format("team: no result after {} s; see {}\n", o.timeout, logs.string());
    return kFailure;
  }
  if (!fs::exists(o.summary)) {
    std::cerr << "team: no coordinator wrote a summary; see " << (logs / "coordinator.log").string()
              << (standby ? " and " + (logs / "coordinator-standby.log").string() : "") << "\n";
    return kFailure;
  }
  Json summary;
  {
    std::ifstream in(o.summary);
    summary = Json::parse(in);
  }
  if (o.hosts > 0) {
    Json hosts = Json::object();
    for (const auto& [agent, host] : placement) hosts[agent] = host;
    summary["network"] = {
        {"hosts", o.hosts},
        {"agent_hosts", hosts},
        {"discovery_server", o.discovery_server ? Json(discovery_address) : Json(nullptr)}};
  }
  if (!deployment.faults.empty()) {
    const double writer_started =
        summary.contains("failover") && backup ? backup_started : primary_started;
    summary["faults_injected"] = faults_injected(plan, summary, placement, writer_started);
  }
  if (!deployment.adversaries.empty()) {
    const Json a = adversaries_summary(deployment.adversaries, rogue_started, logs, team_names);
    for (const auto& [key, value] : a.items()) summary[key] = value;
  }
  if (summary.contains("network") || summary.contains("faults_injected") ||
      summary.contains("adversaries")) {
    write_file(o.summary, summary.dump(2) + "\n");
  }
  std::cout << report::team_summary_table(summary);
  if (summary.contains("faults_injected")) {
    std::cout << "\nfaults (seconds from the start of the team's processes)\n"
              << faults_table(summary["faults_injected"]);
  }
  if (summary.contains("adversaries")) std::cout << "\nadversaries\n" << adversaries_table(summary);
  std::cout << "\nsummary written to " << o.summary << "\n";
  return summary.value("tasks_lost", 1) == 0 && summary.value("tasks_duplicated", 1) == 0
             ? kOk
             : kFailure;
}

}  // namespace trustalloc::cli
