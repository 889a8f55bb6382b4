#include "trustalloc/launch/team_run.hpp"

#include "trustalloc/launch/adversaries.hpp"
#include "trustalloc/launch/fault_injection.hpp"
#include "trustalloc/launch/netns.hpp"
#include "trustalloc/launch/process.hpp"
#include "trustalloc/launch/shared_memory.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/report/write_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

namespace trustalloc::launch {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) {
  g_interrupted = 1;
}

// Where a link cut or a wrong option can be pointed at in the scenario.
[[noreturn]] void bad_fault(const std::string& file, const FaultSpec& f, std::size_t index,
                            const std::string& expected, const std::string& got) {
  throw config::ConfigError(file, f.line, 0, "faults[" + std::to_string(index) + "].cut", expected,
                            got);
}

// A link cut needs the team spread over network namespaces.
void check_faults(const TeamRunOptions& o, const Deployment& deployment) {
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
}

// A secured team's credentials, before anything starts: the directory `trustalloc security init`
// writes, with one subdirectory per agent.
void check_credentials(const TeamRunOptions& o, const Deployment& deployment,
                       const Scenario& scenario) {
  const std::string dir = deployment.credentials();
  if (dir.empty()) return;
  std::string missing;
  if (!fs::is_directory(dir)) {
    missing = dir;
  } else {
    for (const auto& a : scenario.agents) {
      if (!fs::is_directory(fs::path(dir) / a.id)) {
        missing = (fs::path(dir) / a.id).string();
        break;
      }
    }
  }
  if (missing.empty()) return;
  throw config::ConfigError(o.scenario, 0, 0, "security.credentials",
                            "the team's credentials (make them with `trustalloc security init "
                            "--team " +
                                o.scenario + " --out " + dir + "`)",
                            "no directory " + missing);
}

// `team run` runs a finite scenario, `team up` an open-ended one.
config::ScenarioFile load_for(const TeamRunOptions& o) {
  if (!o.until_stopped) return config::load_finite_scenario_file(o.scenario, "team run");
  config::ScenarioFile file = config::load_scenario_file(o.scenario);
  if (!file.scenario.open_ended()) {
    throw config::ConfigError(o.scenario, 0, 0, "tasks.count",
                              "no count: `team up` runs a team until it is stopped (remove "
                              "tasks.count, or run the scenario with `team run`)",
                              std::to_string(file.scenario.tasks_per_run));
  }
  return file;
}

// One run of `team run` (or `team up`), in the order run_team calls its phases.
class TeamRunner {
 public:
  explicit TeamRunner(const TeamRunOptions& o)
      : o_(o),
        file_(load_for(o)),  // fail early on a bad file
        scenario_(file_.scenario),
        deployment_(file_.deployment) {
    check_faults(o_, deployment_);
    check_credentials(o_, deployment_, scenario_);
    standby_ =
        scenario_.team.standby_coordinator ||
        std::any_of(deployment_.faults.begin(), deployment_.faults.end(),
                    [](const FaultSpec& f) { return f.kind == FaultSpec::Kind::KillCoordinator; });
  }

  void prepare();
  void start();
  void run_faults_and_wait();
  void stop();
  TeamRunResult result();

 private:
  int host_of_agent(std::size_t i) const {
    return o_.hosts >= 2 ? 1 + static_cast<int>(i) % (o_.hosts - 1) : 0;
  }
  std::vector<std::string> with(std::vector<std::string> extra,
                                const std::string& provenance_of = "");
  Child launch(const std::string& name, int host, const fs::path& binary,
               std::vector<std::string> args, bool append = false);
  void announce() const;
  bool own_source() const;  // the scenario declares the team's own task-source
  bool declares(const std::string& source) const;  // among the scenario's sources
  FaultActions fault_actions();
  void start_due_rogues(double now);
  bool supervise(double now, std::vector<bool>& reported);
  report::TeamSummary completed_summary();

  const TeamRunOptions& o_;
  const config::ScenarioFile file_;
  const Scenario& scenario_;
  const Deployment& deployment_;
  bool standby_ = false;
  fs::path bin_, logs_;
  std::optional<NetworkLab> lab_;
  std::vector<std::pair<std::string, int>> placement_;
  std::string transport_, discovery_address_;
  std::vector<std::string> common_, team_names_;
  // Leaving the scope, also by an exception, stops whoever still runs: declared after the
  // network lab, so before the namespaces are removed.
  Team team_;
  std::vector<std::vector<std::string>> agent_args_;
  std::vector<std::size_t> agent_child_;
  std::size_t primary_ = 0;
  std::optional<std::size_t> backup_;
  double zero_ = 0;
  std::optional<FaultPlan> plan_;
  std::vector<Child> rogues_;
  std::vector<double> rogue_started_;
  bool timed_out_ = false;
  std::optional<double> finished_at_;
};

// Logs, signals, the network (N namespaces: the coordinator(s), the task source and the
// discovery server on host 0, the agents round-robin over hosts 1..N-1) and the common flags.
void TeamRunner::prepare() {
  bin_ = own_directory();
  logs_ = o_.logs.empty() ? fs::path(fs::path(o_.summary).replace_extension("").string() + "-logs")
                          : fs::path(o_.logs);
  fs::create_directories(logs_);
  fs::remove(o_.summary);
  if (!std::getenv("SPDLOG_LEVEL")) setenv("SPDLOG_LEVEL", "info", 1);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  if (o_.hosts > 0) lab_.emplace(fmt::format("ta{}-", o_.domain), o_.hosts);
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i)
    placement_.emplace_back(scenario_.agents[i].id, host_of_agent(i));
  // Across namespaces every process must use UDP: Fast DDS's shared-memory transport (and data
  // sharing) would go through /dev/shm, which all namespaces share, and bypass the veth links —
  // a cut link would then cut nothing.
  transport_ = lab_ ? "udp" : o_.transport;
  common_ = {"--scenario",  o_.scenario, "--domain", std::to_string(o_.domain),
             "--transport", transport_};
  if (o_.time_scale > 0)
    common_.insert(common_.end(), {"--time-scale", fmt::format("{}", o_.time_scale)});
  if (o_.discovery_server) {
    discovery_address_ =
        fmt::format("{}:{}", lab_ ? lab_->address(0) : "127.0.0.1", 11811 + o_.domain);
    common_.insert(common_.end(), {"--discovery-server", discovery_address_});
  }
}

// The common flags and `extra`; with `provenance_of`, the file where that process says at exit
// whom it accepted samples from (adversaries.hpp).
std::vector<std::string> TeamRunner::with(std::vector<std::string> extra,
                                          const std::string& provenance_of) {
  std::vector<std::string> args = common_;
  args.insert(args.end(), extra.begin(), extra.end());
  if (!provenance_of.empty()) {
    team_names_.push_back(provenance_of);
    const fs::path file = logs_ / (provenance_of + ".provenance.json");
    fs::remove(file);
    args.insert(args.end(), {"--provenance", file.string()});
  }
  return args;
}

// Starts `binary args` on `host` (here when there is no lab).
Child TeamRunner::launch(const std::string& name, int host, const fs::path& binary,
                         std::vector<std::string> args, bool append) {
  const fs::path log = logs_ / (name + ".log");
  if (!lab_) return spawn(name, binary, std::move(args), log, append);
  std::vector<std::string> prefix = lab_->exec_prefix(host);
  args.insert(args.begin(), binary.string());
  args.insert(args.begin(), prefix.begin() + 1, prefix.end());
  return spawn(name, prefix.front(), std::move(args), log, append);
}

void TeamRunner::start() {
  auto& children = team_.children;
  if (o_.discovery_server) {
    const auto colon = discovery_address_.rfind(':');
    children.push_back(launch("discovery-server", 0, "fast-discovery-server",
                              {"-i", "0", "-l", discovery_address_.substr(0, colon), "-p",
                               discovery_address_.substr(colon + 1)}));
    children.back().stop_signal = SIGINT;  // which makes it clean up /dev/shm
  }
  // Every agent keeps its evidence in SQLite, so that one restarted after a kill resumes. A file
  // left by an earlier run would make this run start from what that one learned: removed.
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i) {
    const std::string& id = scenario_.agents[i].id;
    const fs::path state = logs_ / (id + ".sqlite");
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(state.string() + suffix);
    agent_args_.push_back(with({"--agent", id, "--state", state.string()}, id));
    agent_child_.push_back(children.size());
    children.push_back(launch(id, host_of_agent(i), bin_ / "trust-agent", agent_args_.back()));
  }
  primary_ = children.size();
  std::vector<std::string> coordinator = {"--summary", o_.summary};
  if (o_.until_stopped) {  // finished tasks leave its memory, not its ledger
    const fs::path state = logs_ / "coordinator.sqlite";
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(state.string() + suffix);
    coordinator.insert(coordinator.end(), {"--state", state.string()});
  }
  children.push_back(
      launch("coordinator", 0, bin_ / "coordinator", with(coordinator, "coordinator")));
  if (standby_) {
    backup_ = children.size();
    children.push_back(launch("coordinator-standby", 0, bin_ / "coordinator",
                              with({"--summary", o_.summary, "--standby"}, "coordinator-standby")));
  }
  // The team's own task source, unless the scenario takes its tasks from other sources only
  // (a client of docs/interop.md): then the coordinator waits for theirs.
  if (own_source() && !o_.until_stopped) {
    children.push_back(launch("task-source", 0, bin_ / "task-source",
                              with({"--rate", std::to_string(o_.rate)}, "task-source")));
  }
  // The ROS 2 bridge, when the scenario declares its source: ROS 2 nodes submit through it
  // (services/ros_bridge, docs/interop.md "ROS 2").
  if (declares("ros-bridge"))
    children.push_back(launch("ros-bridge", 0, bin_ / "ros-bridge", with({}, "ros-bridge")));
  zero_ = monotonic_now();  // time 0 of the faults' schedule
  announce();
  plan_.emplace(deployment_.faults, zero_, fault_actions());
  rogues_.resize(deployment_.adversaries.size());
  rogue_started_.assign(deployment_.adversaries.size(), -1.0);
}

bool TeamRunner::declares(const std::string& source) const {
  const auto& s = scenario_.task_sources;
  return std::find(s.begin(), s.end(), source) != s.end();
}

bool TeamRunner::own_source() const {
  return declares("task-source");
}

void TeamRunner::announce() const {
  std::string where = "on this host";
  if (lab_) {
    where =
        fmt::format("on {} hosts ({} … {}; coordinator{} and task source on {}", o_.hosts,
                    lab_->name(0), lab_->name(o_.hosts - 1), standby_ ? "s" : "", lab_->name(0));
    for (const auto& [agent, host] : placement_)
      where += fmt::format(", {} on {}", agent, lab_->name(host));
    where += ")";
  }
  const std::string sources =
      own_source() && !o_.until_stopped
          ? "a task source"
          : fmt::format("tasks from {}", fmt::join(scenario_.task_sources, ", "));
  std::cerr << fmt::format(
      "team: {} agents, {}{} on domain {} {}{}; logs in {}\n", scenario_.agents.size(),
      standby_ ? "a coordinator and a standby, " : "a coordinator, ", sources, o_.domain, where,
      o_.discovery_server ? ", discovery server " + discovery_address_ : "", logs_.string());
  if (o_.until_stopped) {
    const std::string feed =
        own_source() ? fmt::format(" (`task-source --scenario {} --domain {} --rate R`)",
                                   o_.scenario, o_.domain)
                     : "";
    std::cerr << fmt::format(
        "team: up until SIGINT/SIGTERM (Ctrl-C); tasks from {}{}; watch it with `trustalloc team "
        "status --domain {}`\n",
        fmt::join(scenario_.task_sources, ", "), feed, o_.domain);
  }
}

// What the scenario's faults do to this run's processes and network.
FaultActions TeamRunner::fault_actions() {
  auto& children = team_.children;
  auto kill_child = [this, &children](std::size_t i, const std::string& what) -> pid_t {
    Child& c = children[i];
    if (reap(c, false)) return -1;
    kill(c.pid, SIGKILL);
    reap(c, true);
    std::cerr << fmt::format("team: killed {} (pid {}) at {:.2f} s\n", what, c.pid,
                             monotonic_now() - zero_);
    return c.pid;
  };
  FaultActions actions;
  actions.kill_agent = [this, kill_child](const std::string& id) {
    return kill_child(agent_child_[scenario_.agent_index(id)], id);
  };
  actions.restart_agent = [this, &children](const std::string& id) {
    const std::size_t a = scenario_.agent_index(id);
    children[agent_child_[a]] =
        launch(id, host_of_agent(a), bin_ / "trust-agent", agent_args_[a], true);
    std::cerr << fmt::format("team: restarted {} (pid {}) at {:.2f} s\n", id,
                             children[agent_child_[a]].pid, monotonic_now() - zero_);
  };
  actions.kill_coordinator = [this, kill_child] { return kill_child(primary_, "the coordinator"); };
  actions.host_of = [this](const std::string& id) {
    return host_of_agent(scenario_.agent_index(id));
  };
  actions.cut = [this](int host) {
    lab_->cut(host);
    std::cerr << fmt::format("team: cut {} off at {:.2f} s\n", lab_->name(host),
                             monotonic_now() - zero_);
  };
  actions.restore = [this](int host) {
    lab_->restore(host);
    std::cerr << fmt::format("team: restored {} at {:.2f} s\n", lab_->name(host),
                             monotonic_now() - zero_);
  };
  return actions;
}

// The adversaries: `trustalloc rogue` on host 0, each on its own schedule.
void TeamRunner::start_due_rogues(double now) {
  const std::vector<std::string> common = {
      "--scenario", o_.scenario, "--domain", std::to_string(o_.domain), "--transport", transport_};
  for (std::size_t i = 0; i < rogues_.size(); ++i) {
    const AdversarySpec& a = deployment_.adversaries[i];
    if (rogue_started_[i] >= 0 || now - zero_ < a.at) continue;
    rogue_started_[i] = now - zero_;
    const std::string name = adversary_name(a, i);
    rogues_[i] = launch(name, 0, bin_ / "trustalloc", adversary_args(a, i, common));
    std::cerr << fmt::format("team: started {} at {:.2f} s\n", name, now - zero_);
  }
}

// One look at the processes; false when the run is over: no coordinator is left, or a few
// seconds after one finished (wrote the summary and exited by itself; a standby whose primary
// finished exits by itself too).
bool TeamRunner::supervise(double now, std::vector<bool>& reported) {
  auto& children = team_.children;
  if (!finished_at_) {  // nothing is injected once the run's work is done
    plan_->tick(now);
    start_due_rogues(now);
  }
  for (auto& r : rogues_) {
    if (r.pid > 0 && !r.exited) reap(r, false);
  }
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (children[i].exited || !reap(children[i], false) || reported[i]) continue;
    reported[i] = true;
    const int st = children[i].status;
    if (!(WIFEXITED(st) && WEXITSTATUS(st) == 0)) {
      std::cerr << fmt::format("team: {} ended by itself ({} {})\n", children[i].name,
                               WIFEXITED(st) ? "exit" : "signal",
                               WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st));
    }
  }
  auto finished_by_itself = [&](std::size_t i) {
    const Child& c = children[i];
    return c.exited && WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
  };
  if (children[primary_].exited && (!backup_ || children[*backup_].exited)) return false;
  if (o_.until_stopped) return true;  // the coordinator ends when it is stopped, not by itself
  if (!finished_at_ &&
      (finished_by_itself(primary_) || (backup_ && finished_by_itself(*backup_))) &&
      fs::exists(o_.summary)) {
    finished_at_ = now;
  }
  return !(finished_at_ && now - *finished_at_ > 5.0);
}

void TeamRunner::run_faults_and_wait() {
  std::vector<bool> reported(team_.children.size(), false);
  while (!g_interrupted) {
    const double now = monotonic_now();
    if (!o_.until_stopped && now - zero_ > o_.timeout) {
      timed_out_ = true;
      break;
    }
    if (!supervise(now, reported)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  plan_->finish();
}

void TeamRunner::stop() {
  // A rogue ends by itself when its time is up and then reports; give it that long (and the
  // time to be heard).
  for (std::size_t i = 0; i < rogues_.size(); ++i) {
    if (rogues_[i].pid <= 0) continue;
    const double until = zero_ + rogue_started_[i] + deployment_.adversaries[i].duration + 20.0;
    while (!rogues_[i].exited && !reap(rogues_[i], false) && monotonic_now() < until &&
           !g_interrupted) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::vector<Child> started_rogues;
  for (auto& r : rogues_) {
    if (r.pid > 0) started_rogues.push_back(r);
  }
  stop_all(started_rogues);
  if (o_.until_stopped) {
    // The coordinators first, while the agents still hear them: each publishes its last results
    // and status and writes its summary (an open-ended coordinator does so when it is stopped).
    std::vector<Child> coordinators{team_.children[primary_]};
    if (backup_) coordinators.push_back(team_.children[*backup_]);
    stop_all(coordinators);
    team_.children[primary_] = coordinators[0];
    if (backup_) team_.children[*backup_] = coordinators[1];
  }
  stop_all(team_.children);
  // SIGKILL left the dead processes' shared-memory files; the rest of the team has closed.
  for (pid_t pid : plan_->killed()) remove_shared_memory_of(pid, o_.domain);
  lab_.reset();  // the namespaces go now, before anyone looks at the result
}

// The coordinator's summary with what only `team run` knows: the network, the faults as
// injected, the adversaries. Throws std::runtime_error for a summary that is not one.
report::TeamSummary TeamRunner::completed_summary() {
  report::TeamSummary summary = report::read_team_summary(o_.summary);
  Json& extra = summary.extra;
  if (o_.hosts > 0) {
    Json hosts = Json::object();
    for (const auto& [agent, host] : placement_) hosts[agent] = host;
    extra["network"] = {
        {"hosts", o_.hosts},
        {"agent_hosts", hosts},
        {"discovery_server", o_.discovery_server ? Json(discovery_address_) : Json(nullptr)}};
  }
  if (!deployment_.faults.empty())
    extra["faults_injected"] = faults_injected(*plan_, summary, placement_);
  if (!deployment_.adversaries.empty()) {
    const Json a = adversaries_summary(deployment_.adversaries, rogue_started_, logs_, team_names_);
    for (const auto& [key, value] : a.items()) extra[key] = value;
  }
  if (!extra.empty()) report::write_file(o_.summary, report::to_json(summary).dump(2) + "\n");
  return summary;
}

TeamRunResult TeamRunner::result() {
  TeamRunResult r;
  if (g_interrupted && !o_.until_stopped) {
    r.failure = "interrupted";
  } else if (timed_out_) {
    r.failure = fmt::format("no result after {} s; see {}", o_.timeout, logs_.string());
  } else if (!fs::exists(o_.summary)) {
    r.failure = "no coordinator wrote a summary; see " + (logs_ / "coordinator.log").string() +
                (standby_ ? " and " + (logs_ / "coordinator-standby.log").string() : "");
  } else {
    try {
      r.summary = completed_summary();
    } catch (const std::runtime_error& e) {
      r.failure = e.what();
    }
  }
  return r;
}

}  // namespace

bool TeamRunResult::passed() const {
  return failure.empty() && summary.tasks_lost == 0 && summary.tasks_duplicated == 0;
}

TeamRunResult run_team(const TeamRunOptions& o) {
  TeamRunner run(o);
  run.prepare();
  run.start();
  run.run_faults_and_wait();
  run.stop();
  return run.result();
}

}  // namespace trustalloc::launch
