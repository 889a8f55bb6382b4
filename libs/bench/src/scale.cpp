#include "trustalloc/bench/scale.hpp"

#include "trustalloc/bench/percentile.hpp"
#include "trustalloc/bench/team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/launch/process.hpp"
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/report/svg_plot.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

namespace trustalloc::bench {
using namespace trustalloc::launch;  // the benches start their teams with the launch library
namespace {

namespace fs = std::filesystem;
using Clock = BenchClock;
using Json = nlohmann::ordered_json;

// A task not assigned (or not finished) this long after it was due counts as lost, and so does
// every task after it in that run. A large team on a small machine takes longer to assemble.
constexpr auto kTaskTimeout = std::chrono::seconds(20);
constexpr auto kAssembleTimeout = std::chrono::seconds(240);
constexpr auto kSummaryTimeout = std::chrono::seconds(60);
constexpr int kPipelinedInFlight = 16;

// Robot models: every unit of a model has the same capabilities and comes with the same
// datasheet, a narrow prior ±kDatasheet around them.
struct RobotModel {
  const char* prefix;
  double capabilities[2];
};
constexpr RobotModel kModels[] = {
    {"amr", {0.35, 0.70}}, {"arm", {0.75, 0.35}}, {"drone", {0.55, 0.55}}, {"cart", {0.30, 0.40}}};
constexpr double kDatasheet = 0.05;

int humans_in(int agents) {
  return std::max(1, (agents + 2) / 5);
}  // 20 %, rounded

// The fleet of `agents` as scenario lines (config/scenarios/fleet-100.yaml is the fleet of 100):
// the humans op01, op02, ... with no prior, then the robots, model after model in equal shares.
std::string fleet_agents(int agents) {
  const int humans = humans_in(agents), robots = agents - humans;
  std::string list;
  for (int h = 0; h < humans; ++h) {
    list += fmt::format("  - {{id: op{:02}, kind: human, capabilities: [{:.2f}, {:.2f}]}}\n", h + 1,
                        0.40 + 0.05 * ((h * 7) % 10), 0.40 + 0.05 * ((h * 3 + 5) % 10));
  }
  const int models = static_cast<int>(std::size(kModels));
  for (int m = 0; m < models; ++m) {
    const RobotModel& model = kModels[m];
    const double x = model.capabilities[0], y = model.capabilities[1];
    const int units = (m + 1) * robots / models - m * robots / models;
    for (int u = 0; u < units; ++u) {
      list += fmt::format(
          "  - {{id: {}{:02}, kind: robot, capabilities: [{:.2f}, {:.2f}], "
          "belief: {{lower: [{:.2f}, {:.2f}], upper: [{:.2f}, {:.2f}]}}}}\n",
          model.prefix, u + 1, x, y, x - kDatasheet, y - kDatasheet, x + kDatasheet,
          y + kDatasheet);
    }
  }
  return list;
}

std::string team_block(int in_flight, int staleness, bool negotiation,
                       const std::string& beliefs = "replicated") {
  return fmt::format(
      "{{max_in_flight: {}, staleness: {}, beliefs: {}{}}}", in_flight, staleness, beliefs,
      negotiation
          ? ", negotiation: {strategy: evidence, max_rounds: 6, round_timeout: 0.5, deadline: 3.0}"
          : "");
}

// Waits on `seen` for `pred`, checking for SIGINT/SIGTERM; false after `timeout`.
template <typename Pred>
bool wait_for(std::unique_lock<std::mutex>& lock, Observer& seen, Clock::duration timeout,
              Pred pred) {
  const auto deadline = Clock::now() + timeout;
  while (!seen.cv.wait_for(lock, std::chrono::milliseconds(200), pred)) {
    stop_if_asked();
    if (Clock::now() >= deadline) return false;
  }
  return true;
}

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// A number, or null where there is none (nothing measured, or a failed run).
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

// One team of the fleet on its own domain, started and joined by the bench.
class ScaleTeam {
  // Members in the order they are made (and unmade backwards: the bus, then the processes).
  std::string file_;
  std::string discovery_;  // IPv4:PORT of the team's discovery server; empty: multicast

 public:
  Scenario scenario;
  fs::path logs;

 private:
  fs::path summary_;
  Clock::time_point started_;
  launch::Team team_;

 public:
  Observer seen;                  // outlives the bus, whose callbacks fill it
  std::unique_ptr<dds::Bus> bus;  // the bench's participant: the team's task source
  double assembly_s = 0;  // from the first process started until the coordinator takes tasks

  ScaleTeam(const fs::path& dir, const std::string& name, int agents, int tasks,
            const std::string& team, int domain, bool receipts, bool discovery_server)
      : file_(write_bench_scenario(dir, name, tasks, team, fleet_agents(agents))),
        discovery_(discovery_server ? fmt::format("127.0.0.1:{}", 11811 + domain) : std::string()),
        scenario(config::load_scenario(file_)),
        logs(dir / name),
        summary_(logs / "summary.json"),
        started_(Clock::now()),
        team_(start(domain, receipts)) {
    // The coordinator's own word that it takes tasks: it logs "team assembled" once it heard
    // every agent's beliefs and matched every agent's reader of decisions.
    const fs::path coordinator_log = logs / "coordinator.log";
    auto coordinator_started = [coordinator_log] {
      std::ifstream in(coordinator_log);
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      return text.find("team assembled in") != std::string::npos;
    };
    bus = join(scenario, "default", domain, seen, "", kAssembleTimeout, coordinator_started,
               discovery_);
    assembly_s = seconds(seen.assembled - started_);
    // The beliefs were read to know the team assembled; N snapshots per outcome would make the
    // bench one more busy process on the machine it measures.
    bus->unsubscribe(dds::Topic::Beliefs);
  }

  // CPU seconds of every process of the team so far.
  double cpu() const {
    double sum = 0;
    for (const auto& child : team_.children) {
      const double s = cpu_seconds(child);
      if (std::isfinite(s)) sum += s;  // a process that died has left the team
    }
    return sum;
  }
  double coordinator_cpu() const { return cpu_seconds(team_.children.back()); }

  // The start of a measured phase.
  struct Mark {
    Clock::time_point at;
    double cpu = 0, coordinator_cpu = 0;
  };
  Mark mark() const { return {Clock::now(), cpu(), coordinator_cpu()}; }

  // Ends a phase of `tasks` tasks begun at `begin`: rates and CPU per task up to the last
  // outcome the bench heard (the coordinator's summary and the teardown after it not counted),
  // then the coordinator's counters from its summary, once it wrote it and exited; the team is
  // stopped (the agents write their receipts as they stop). `error`: why the phase ended early.
  Json close(const Mark& begin, int tasks, const std::string& error) {
    const Mark end = mark();
    std::size_t done = 0;
    Clock::time_point last_done;
    {
      std::lock_guard<std::mutex> l(seen.mutex);
      done = seen.done.size();
      last_done = seen.last_done;
    }
    const double wall = done ? seconds(last_done - begin.at) : std::nan("");
    const double per_task = done ? 1.0 / static_cast<double>(done) : std::nan("");
    Json out;
    out["tasks"] = tasks;
    out["wall_s"] = number(wall);
    out["tasks_per_s"] = number(static_cast<double>(done) / wall);
    out["cpu_s"] = end.cpu - begin.cpu;
    out["cpu_s_per_task"] = number((end.cpu - begin.cpu) * per_task);
    out["coordinator_cpu_s_per_task"] =
        number((end.coordinator_cpu - begin.coordinator_cpu) * per_task);
    std::string refused;  // why a summary written is not one
    const std::optional<report::TeamSummary> summary = finish(error.empty(), refused);
    out["summary"] = summary.has_value();
    if (summary) {
      out["tasks_completed"] = summary->tasks_completed;
      out["tasks_lost"] = summary->tasks_lost;
      out["agents_lost"] = summary->agents_lost;
      out["negotiations"] = summary->negotiations;
      out["fallbacks"] = summary->fallbacks;
    } else {  // no summary (the run ended early): the bench's own count
      out["tasks_completed"] = done;
      out["tasks_lost"] = tasks - static_cast<int>(done);
      out["agents_lost"] = nullptr;
    }
    const std::string& why = error.empty() ? refused : error;
    out["error"] = why.empty() ? Json(nullptr) : Json(why);
    return out;
  }

 private:
  launch::Team start(int domain, bool receipts) {
    fs::create_directories(logs);
    const std::vector<std::string> coordinator_args = {"--summary", summary_.string(),
                                                       "--assemble-timeout",
                                                       std::to_string(kAssembleTimeout.count())};
    return start_team(file_, scenario, domain, "default", logs, "", receipts, coordinator_args,
                      discovery_);
  }

  // Waits for the coordinator to write its summary and exit (when the run completed), then
  // stops the team. The summary, if there is one (`refused`: why the file written is not one).
  std::optional<report::TeamSummary> finish(bool completed, std::string& refused) {
    Child& coordinator = team_.children.back();
    const auto deadline = Clock::now() + kSummaryTimeout;
    while (completed && !reap(coordinator, false) && Clock::now() < deadline) {
      stop_if_asked();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    bus.reset();
    stop_all(team_.children);
    if (!fs::exists(summary_)) return std::nullopt;
    try {
      return report::read_team_summary(summary_.string());
    } catch (const std::runtime_error& e) {
      refused = e.what();
      return std::nullopt;
    }
  }
};

// Idle: CPU of the team's processes, as a fraction of one core, over `seconds` without a task.
double idle_cpu(const ScaleTeam& team, double idle_seconds) {
  const auto begin = team.mark();
  const auto until = begin.at + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(idle_seconds));
  while (Clock::now() < until) {
    stop_if_asked();
    std::this_thread::sleep_for(
        std::min<Clock::duration>(std::chrono::milliseconds(100), until - Clock::now()));
  }
  const auto end = team.mark();
  return (end.cpu - begin.cpu) / seconds(end.at - begin.at);
}

// Lockstep, closed loop: the next task is published when the previous one's outcome is heard.
// With max_in_flight 1 the coordinator would serialise tasks published at once just as well,
// but their time from publication to assignment would then be mostly queueing; this way it is
// the allocation latency, and tasks/s is the team's lockstep rate plus one hop per task (the
// outcome to the bench, the next request back), which a real task source pays too.
Json lockstep(ScaleTeam& team, int tasks) {
  TaskGenerator generator = team.scenario.tasks;
  Rng rng(7);
  std::map<std::uint64_t, double> sent_at;  // monotonic seconds
  std::vector<double> observer_us;          // to the bench's own reader of decisions
  std::string error;
  const auto begin = team.mark();
  for (int t = 0; t < tasks && error.empty(); ++t) {
    stop_if_asked();
    const auto id = static_cast<std::uint64_t>(t);
    const auto sent = Clock::now();
    team.bus->publish(TaskRequest{id, generator.next(rng)});
    sent_at[id] = monotonic(sent);
    std::unique_lock<std::mutex> lock(team.seen.mutex);
    if (!wait_for(lock, team.seen, kTaskTimeout,
                  [&] { return team.seen.assigned.count(id) > 0; })) {
      error = fmt::format("task {} was not assigned within {} s", id, kTaskTimeout.count());
    } else if (!wait_for(lock, team.seen, kTaskTimeout,
                         [&] { return team.seen.done.count(id) > 0; })) {
      error = fmt::format("task {} had no outcome within {} s of its assignment", id,
                          kTaskTimeout.count());
    } else {
      observer_us.push_back(
          std::chrono::duration<double, std::micro>(team.seen.assigned[id] - sent).count());
    }
  }
  Json out = team.close(begin, tasks, error);
  // Until the assignment reached its assignee: the agents' receipts (the same monotonic clock in
  // every process), written as they stopped.
  const auto arrived = read_receipts(team.scenario, team.logs);
  std::vector<double> at_assignee;
  for (const auto& [task, sent] : sent_at) {
    if (auto it = arrived.find(task); it != arrived.end())
      at_assignee.push_back((it->second - sent) * 1e6);
  }
  const bool any = !at_assignee.empty();
  out["alloc_p50_us"] = any ? Json(percentile(at_assignee, 0.5)) : Json(nullptr);
  out["alloc_p99_us"] = any ? Json(percentile(at_assignee, 0.99)) : Json(nullptr);
  out["alloc_samples"] = at_assignee.size();
  out["alloc_observer_p50_us"] =
      observer_us.empty() ? Json(nullptr) : Json(percentile(observer_us, 0.5));
  out["alloc_observer_p99_us"] =
      observer_us.empty() ? Json(nullptr) : Json(percentile(observer_us, 0.99));
  return out;
}

// Pipelined: every task published at once, the coordinator deciding up to 16 at a time.
Json pipelined(ScaleTeam& team, int tasks) {
  // Only outcomes are counted: decisions too would wake the bench on every broadcast.
  team.bus->unsubscribe(dds::Topic::Assignments);
  TaskGenerator generator = team.scenario.tasks;
  Rng rng(11);
  const auto begin = team.mark();
  for (int t = 0; t < tasks; ++t)
    team.bus->publish(TaskRequest{static_cast<std::uint64_t>(t), generator.next(rng)});
  std::string error;
  std::unique_lock<std::mutex> lock(team.seen.mutex);
  const auto all = static_cast<std::size_t>(tasks);
  while (team.seen.done.size() < all) {
    const std::size_t before = team.seen.done.size();
    if (!wait_for(lock, team.seen, kTaskTimeout, [&] { return team.seen.done.size() > before; })) {
      error = fmt::format("no outcome for {} s with {} of {} tasks done", kTaskTimeout.count(),
                          before, tasks);
      break;
    }
  }
  lock.unlock();
  Json out = team.close(begin, tasks, error);
  out["max_in_flight"] = kPipelinedInFlight;
  return out;
}

// Runs `phase`; an exception other than an interruption becomes {"error": ...}.
template <typename Phase>
Json guarded(Phase&& phase) {
  try {
    return phase();
  } catch (const std::exception& e) {
    if (stop_requested()) throw;
    return Json{{"error", e.what()}};
  }
}

Json measure(const ScaleOptions& o, const fs::path& dir, int agents, int domain) {
  Json row;
  row["agents"] = agents;
  row["humans"] = humans_in(agents);
  row["robots"] = agents - humans_in(agents);
  row["domains"] = {domain, domain + 1};
  row["assembly_s"] = nullptr;
  row["idle_cpu_cores"] = nullptr;
  const bool negotiation = o.negotiation == "on";
  Json lock = guarded([&] {
    ScaleTeam team(dir, fmt::format("lockstep-{}", agents), agents, o.tasks,
                   team_block(1, 0, negotiation, o.beliefs), domain, true, o.discovery_server);
    row["assembly_s"] = team.assembly_s;
    if (o.idle_seconds > 0) row["idle_cpu_cores"] = idle_cpu(team, o.idle_seconds);
    return lockstep(team, o.tasks);
  });
  row["lockstep"] = lock;
  if (o.pipelined_tasks > 0) {
    row["pipelined"] = guarded([&] {
      ScaleTeam team(dir, fmt::format("pipelined-{}", agents), agents, o.pipelined_tasks,
                     team_block(kPipelinedInFlight, kPipelinedInFlight, negotiation), domain + 1,
                     false, o.discovery_server);
      Json out = pipelined(team, o.pipelined_tasks);
      out["assembly_s"] = team.assembly_s;
      return out;
    });
  }
  return row;
}

double value(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// The lockstep CPU per task of every process against the smallest size measured.
Json cpu_ratios(const Json& sizes) {
  Json ratios = Json::object();
  const Json* base = nullptr;
  for (const auto& row : sizes) {
    if (!std::isfinite(value(row["lockstep"], "cpu_s_per_task"))) continue;
    if (!base || row["agents"].get<int>() < (*base)["agents"].get<int>()) base = &row;
  }
  if (!base) return ratios;
  const double reference = value((*base)["lockstep"], "cpu_s_per_task");
  for (const auto& row : sizes) {
    if (&row == base) continue;
    const double cpu = value(row["lockstep"], "cpu_s_per_task");
    ratios[fmt::format("{}/{}", row["agents"].get<int>(), (*base)["agents"].get<int>())] =
        number(cpu / reference);
  }
  return ratios;
}

// CPU per task against team size on log–log axes, with the line CPU ∝ N through the smallest.
std::string plot_svg(const Json& sizes) {
  report::PlotSeries all{"lockstep, every process", {}, false};
  report::PlotSeries coordinator{"lockstep, coordinator", {}, false};
  report::PlotSeries piped{
      fmt::format("pipelined ({} in flight), every process", kPipelinedInFlight), {}, false};
  for (const auto& row : sizes) {
    const double n = row["agents"].get<double>();
    all.points.emplace_back(n, value(row["lockstep"], "cpu_s_per_task"));
    coordinator.points.emplace_back(n, value(row["lockstep"], "coordinator_cpu_s_per_task"));
    if (row.contains("pipelined"))
      piped.points.emplace_back(n, value(row["pipelined"], "cpu_s_per_task"));
  }
  auto by_n = [](const auto& a, const auto& b) { return a.first < b.first; };
  for (auto* s : {&all, &coordinator, &piped}) std::sort(s->points.begin(), s->points.end(), by_n);
  report::LogLogPlot plot{
      "CPU per task against team size", "agents", "CPU seconds per task", {all, coordinator}};
  if (!piped.points.empty()) plot.series.push_back(piped);
  const auto first = std::find_if(all.points.begin(), all.points.end(), [](const auto& p) {
    return std::isfinite(p.second) && p.second > 0;
  });
  if (first != all.points.end()) {
    const double n0 = first->first, c0 = first->second, n1 = all.points.back().first;
    plot.series.push_back(
        {fmt::format("linear in N (through N = {:g})", n0), {{n0, c0}, {n1, c0 * n1 / n0}}, true});
  }
  return report::log_log_svg(plot);
}

std::string cell(const Json& j, const char* key, double scale, int width, int precision) {
  const double v = value(j, key);
  return std::isfinite(v) ? fmt::format("{:>{}.{}f}", v * scale, width, precision)
                          : fmt::format("{:>{}}", "—", width);
}

// The header and one line per size (and its errors), then the ratios.
std::string table(const Json& out) {
  std::string text;
  text += fmt::format("{:>6} {:>9} {:>8} {:>9} {:>10} {:>10} {:>9} {:>9} {:>9} {:>10}  {}\n",
                      "agents", "assemble", "idle", "lockstep", "CPU/task", "coord", "alloc",
                      "alloc", "pipelined", "CPU/task", "lost");
  text += fmt::format("{:>6} {:>9} {:>8} {:>9} {:>10} {:>10} {:>9} {:>9} {:>9} {:>10}  {}\n", "",
                      "s", "cores", "tasks/s", "ms", "ms", "p50 ms", "p99 ms", "tasks/s", "ms",
                      "tasks/agents (lockstep; pipelined)");
  for (const auto& row : out["sizes"]) {
    const Json& l = row["lockstep"];
    const Json p = row.contains("pipelined") ? row["pipelined"] : Json::object();
    auto lost = [](const Json& j) {
      if (!j.contains("tasks_lost")) return std::string("—");
      return fmt::format("{}/{}", j["tasks_lost"].dump(),
                         j["agents_lost"].is_null() ? "?" : j["agents_lost"].dump());
    };
    text += fmt::format("{:>6} {} {} {} {} {} {} {} {} {}  {}; {}\n", row["agents"].get<int>(),
                        cell(row, "assembly_s", 1, 9, 2), cell(row, "idle_cpu_cores", 1, 8, 3),
                        cell(l, "tasks_per_s", 1, 9, 1), cell(l, "cpu_s_per_task", 1e3, 10, 2),
                        cell(l, "coordinator_cpu_s_per_task", 1e3, 10, 2),
                        cell(l, "alloc_p50_us", 1e-3, 9, 2), cell(l, "alloc_p99_us", 1e-3, 9, 2),
                        cell(p, "tasks_per_s", 1, 9, 1), cell(p, "cpu_s_per_task", 1e3, 10, 2),
                        lost(l), lost(p));
    for (const Json* phase : {&l, &p}) {
      if (phase->contains("error") && (*phase)["error"].is_string()) {
        text += fmt::format("       {}: {}\n", phase == &l ? "lockstep" : "pipelined",
                            (*phase)["error"].get<std::string>());
      }
    }
  }
  for (const auto& [key, ratio] : out["cpu_per_task_ratio"].items()) {
    text += fmt::format(
        "CPU per task (lockstep) {} agents: {}× (linear would be {:g}×)\n", key,
        ratio.is_number() ? fmt::format("{:.2f}", ratio.get<double>()) : "—",
        std::stod(key.substr(0, key.find('/'))) / std::stod(key.substr(key.find('/') + 1)));
  }
  return text;
}

// The run's scratch directory (scenarios, logs, receipts, summaries), removed at the end unless
// TRUSTALLOC_BENCH_KEEP is set.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / fmt::format("trustalloc-scale-{}", getpid());
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    if (!std::getenv("TRUSTALLOC_BENCH_KEEP")) fs::remove_all(dir, ignored);
  }
};

}  // namespace

int last_domain(const ScaleOptions& o) {
  return o.domain + 2 * static_cast<int>(o.agents.size()) - 1;
}

Json run_scale(const ScaleOptions& o) {
  install_stop_handlers();
  Scratch scratch;
  Json out;
  out["negotiation"] = o.negotiation;
  out["beliefs"] = o.beliefs;
  out["tasks"] = o.tasks;
  out["pipelined_tasks"] = o.pipelined_tasks;
  out["idle_seconds"] = o.idle_seconds;
  out["sizes"] = Json::array();
  const int sizes = static_cast<int>(o.agents.size());
  for (int i = 0; i < sizes; ++i) {
    if (o.progress) o.progress(i, sizes);
    out["sizes"].push_back(measure(o, scratch.dir, o.agents[i], o.domain + 2 * i));
  }
  if (o.progress) o.progress(sizes, sizes);
  out["cpu_per_task_ratio"] = cpu_ratios(out["sizes"]);
  return out;
}

std::string scale_plot_svg(const Json& result) {
  return plot_svg(result["sizes"]);
}

std::string scale_table(const Json& result) {
  return table(result);
}

}  // namespace trustalloc::bench
