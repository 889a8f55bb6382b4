// `trustalloc bench soak` (soak.hpp): an open-ended team, two sources, memory sampled.
#include "trustalloc/bench/soak.hpp"

#include "trustalloc/bench/team.hpp"
#include "trustalloc/launch/process.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace trustalloc::bench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

double seconds_since(BenchClock::time_point t) {
  return std::chrono::duration<double>(BenchClock::now() - t).count();
}

// A team process's name: its agent id (`--agent ID`), else its command.
std::string name_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::vector<std::string> args;
  for (std::string arg; std::getline(in, arg, '\0');) args.push_back(arg);
  for (std::size_t k = 0; k + 1 < args.size(); ++k) {
    if (args[k] == "--agent") return args[k + 1];
    if (args[k] == "--standby") return "coordinator-standby";
  }
  return launch::command_of(pid);
}

// The Cyclone DDS client, built from the source tree as docs/interop.md says.
fs::path build_client(const SoakOptions& o, const fs::path& dir) {
  if (!o.client.empty()) return o.client;
  const fs::path build = dir / "build-client";
  const std::string command = fmt::format(
      "cmake -S {}/examples/cyclone_client -B {} > {} 2>&1 && cmake --build {} -j2 >> {} 2>&1",
      o.source_dir, build.string(), (dir / "build-client.log").string(), build.string(),
      (dir / "build-client.log").string());
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("cannot build the Cyclone DDS client; see " +
                             (dir / "build-client.log").string());
  return build / "trustalloc-client";
}

void wait_assembled(const fs::path& log, launch::Child& team, double timeout) {
  const auto start = BenchClock::now();
  for (;;) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("team assembled") != std::string::npos) return;
    if (launch::reap(team, false))
      throw std::runtime_error("team up ended before the team assembled");
    if (seconds_since(start) > timeout)
      throw std::runtime_error(fmt::format("no team after {} s; see {}", timeout, log.string()));
    stop_if_asked();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// Every process's resident memory (KiB) per sample.
struct Samples {
  std::vector<double> minutes;
  std::map<std::string, std::vector<std::pair<double, long>>> rss;  // name → (minute, KiB)
  void take(double minute, const std::vector<std::pair<std::string, pid_t>>& processes) {
    minutes.push_back(minute);
    for (const auto& [name, pid] : processes) {
      const long kb = launch::resident_kb(pid);
      if (kb >= 0) rss[name].emplace_back(minute, kb);
    }
  }
};

Json memory_of(const Samples& samples, double from_minute) {
  Json processes = Json::object();
  double most = 0;
  for (const auto& [name, series] : samples.rss) {
    Json kb = Json::array();
    for (const auto& [minute, value] : series) kb.push_back(value);
    const auto start = std::find_if(series.begin(), series.end(),
                                    [&](const auto& s) { return s.first >= from_minute; });
    Json p = {{"rss_kb", kb}};
    if (start != series.end() && start->second > 0) {
      const double growth = static_cast<double>(series.back().second - start->second) /
                            static_cast<double>(start->second);
      p["from_minute"] = start->first;
      p["from_kb"] = start->second;
      p["to_minute"] = series.back().first;
      p["to_kb"] = series.back().second;
      p["growth"] = growth;
      most = std::max(most, growth);
    }
    processes[name] = p;
  }
  return {{"processes", processes}, {"max_growth", most}, {"flat", most <= kSoakFlat}};
}

}  // namespace

Json run_soak(const SoakOptions& o) {
  const fs::path dir = o.dir.empty()
                           ? fs::temp_directory_path() / fmt::format("trustalloc-soak-{}", getpid())
                           : fs::path(o.dir);
  fs::create_directories(dir);
  const fs::path client = build_client(o, dir);
  const fs::path bin = launch::own_directory();
  const auto total = static_cast<long>(std::llround(o.rate * o.minutes * 60.0));
  const long from_source = total / 2, from_client = total - total / 2;
  const std::string half_rate = fmt::format("{}", o.rate / 2);
  const std::string domain = std::to_string(o.domain);

  launch::Team processes;
  auto& children = processes.children;
  children.push_back(launch::spawn("team", bin / "trustalloc",
                                   {"team", "up", "--scenario", o.scenario, "--domain", domain,
                                    "--dir", (dir / "team").string()},
                                   dir / "team-up.log"));
  wait_assembled(dir / "team" / "coordinator.log", children[0], 120.0);
  const auto start = BenchClock::now();
  children.push_back(
      launch::spawn("task-source", bin / "task-source",
                    {"--scenario", o.scenario, "--domain", domain, "--rate", half_rate, "--count",
                     std::to_string(from_source), "--first-id", "0"},
                    dir / "task-source.log"));
  // The client rejoins with a new participant every 15 s or so (-R): Cyclone DDS 0.10 keeps
  // memory for every instance a writer unregisters until the participant's domain goes, and
  // the shorter the sawtooth, the less a sample's phase on it weighs (once a minute, the
  // client's samples spanned 9,244–10,956 KiB).
  const long rejoin = std::max(100L, std::lround(o.rate / 2 * 15.0));
  children.push_back(
      launch::spawn("cyclone-client", client,
                    {"-d", domain, "-s", "cyclone-client", "-n", std::to_string(from_client), "-r",
                     half_rate, "-R", std::to_string(rejoin), "-q", "-f", "1000000000", "-t",
                     std::to_string(static_cast<long>(o.minutes * 60 + 300))},
                    dir / "cyclone-client.log"));

  // Until both sources are done (each waits for its tasks' results), sampling every process.
  Samples samples;
  const double limit = o.minutes * 60.0 + 360.0;
  double next_sample = 0;
  bool timed_out = false;
  while (!(launch::reap(children[1], false) && launch::reap(children[2], false))) {
    stop_if_asked();
    const double t = seconds_since(start);
    if (t > limit) {
      timed_out = true;
      break;
    }
    if (t >= next_sample) {
      std::vector<std::pair<std::string, pid_t>> now;
      for (pid_t pid : launch::children_of(children[0].pid)) now.emplace_back(name_of(pid), pid);
      for (std::size_t k = 1; k < 3; ++k) {
        if (!children[k].exited) now.emplace_back(children[k].name, children[k].pid);
      }
      samples.take(t / 60.0, now);
      next_sample += o.sample_seconds;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const double submitted_for = seconds_since(start);
  // The team stops: the coordinator first, which writes its summary.
  kill(children[0].pid, SIGTERM);
  const auto stopping = BenchClock::now();
  while (!launch::reap(children[0], false) && seconds_since(stopping) < 60.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const report::TeamSummary s = report::read_team_summary((dir / "team" / "summary.json").string());

  auto exit_of = [](const launch::Child& c) {
    return c.exited && WIFEXITED(c.status) ? WEXITSTATUS(c.status) : -1;
  };
  const double window = std::min(5.0, o.minutes / 2.0);
  Json out = {{"minutes", o.minutes},
              {"rate", o.rate},
              {"sample_seconds", o.sample_seconds},
              {"window_from_minute", window},
              {"run_s", submitted_for},
              {"timed_out", timed_out},
              {"tasks_submitted", total},
              {"tasks_completed", s.tasks_completed},
              {"tasks_lost", static_cast<std::uint64_t>(total) > s.tasks_completed
                                 ? static_cast<std::uint64_t>(total) - s.tasks_completed
                                 : 0},
              {"tasks_duplicated", s.tasks_duplicated},
              {"tasks_in_flight", s.tasks_in_flight},
              {"rejected", s.rejected.total},
              {"sources",
               {{"task-source", {{"tasks", from_source}, {"exit", exit_of(children[1])}}},
                {"cyclone-client", {{"tasks", from_client}, {"exit", exit_of(children[2])}}}}},
              {"dir", dir.string()}};
  const Json memory = memory_of(samples, window);
  for (const auto& [key, value] : memory.items()) out[key] = value;
  return out;
}

std::string soak_table(const Json& r) {
  std::string out = fmt::format(
      "soak: {} min at {} tasks/s from two sources: {} submitted, {} completed, {} lost, {} "
      "duplicated, {} rejected{}\n",
      r["minutes"].get<double>(), r["rate"].get<double>(), r["tasks_submitted"].get<long>(),
      r["tasks_completed"].get<std::uint64_t>(), r["tasks_lost"].get<std::uint64_t>(),
      r["tasks_duplicated"].get<std::uint64_t>(), r["rejected"].get<std::uint64_t>(),
      r["timed_out"].get<bool>() ? " (timed out)" : "");
  out += fmt::format("resident memory from minute {:.1f} to the end (flat: within {:.0f} %)\n",
                     r["window_from_minute"].get<double>(), kSoakFlat * 100);
  out += fmt::format("{:<16} {:>10} {:>10} {:>8}\n", "process", "from KiB", "to KiB", "growth");
  for (const auto& [name, p] : r["processes"].items()) {
    if (!p.contains("growth")) continue;
    out += fmt::format("{:<16} {:>10} {:>10} {:>7.1f} %\n", name, p["from_kb"].get<long>(),
                       p["to_kb"].get<long>(), p["growth"].get<double>() * 100);
  }
  out += fmt::format("max growth {:.1f} %: {}\n", r["max_growth"].get<double>() * 100,
                     r["flat"].get<bool>() ? "flat" : "NOT flat");
  return out;
}

}  // namespace trustalloc::bench
