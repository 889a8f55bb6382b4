#include "trustalloc/bench/team.hpp"

#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/launch/runtime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace trustalloc::bench {
using namespace trustalloc::launch;  // the benches start their teams with the launch library

namespace fs = std::filesystem;

dds::BusOptions bus_options(int domain, const std::string& transport, const std::string& name) {
  dds::BusOptions o;
  o.domain = domain;
  o.participant_name = name;
  o.transport = transport == "udp" ? dds::Transport::Udp : dds::Transport::Default;
  return o;
}

std::string write_bench_scenario(const fs::path& dir, const std::string& name, int tasks,
                                 const std::string& team, const std::string& agents) {
  const std::string yaml = fmt::format(
      "name: {}\ndimensions: 2\nseed: 3\n"
      "tasks: {{count: {}, distribution: half_normal, sigma: [0.40, 0.495]}}\n"
      "outcome: {{model: logistic, eta: 0.02}}\n"
      "reward: {{success: {{weights: 0.5}}}}\n"
      "kinds:\n  human: {{cost: {{weights: 0.25}}, trust: {{update: fit, bins: 25}}}}\n"
      "  robot: {{cost: {{weights: 0.125}}, trust: {{update: fit, bins: 25}}}}\n"
      "team: {}\nagents:\n{}",
      name, tasks, team, agents);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << yaml;
  return file.string();
}

std::string write_bench_scenario(const fs::path& dir, const std::string& name, int agents,
                                 int tasks, int in_flight) {
  std::string list;
  for (int a = 0; a < agents; ++a) {
    list += fmt::format("  - {{id: a{}, kind: {}, capabilities: [{:.2f}, {:.2f}]}}\n", a,
                        a % 2 ? "human" : "robot", 0.3 + 0.6 * ((a * 37) % 10) / 10.0,
                        0.3 + 0.6 * ((a * 53) % 10) / 10.0);
  }
  const std::string team =
      fmt::format("{{max_in_flight: {}, staleness: {}}}", in_flight, in_flight > 1 ? in_flight : 0);
  return write_bench_scenario(dir, name, tasks, team, list);
}

void stop_if_asked() {
  if (stop_requested())
    throw std::runtime_error("interrupted: the benchmark's processes were stopped");
}

Team start_team(const std::string& scenario_file, const Scenario& scenario, int domain,
                const std::string& transport, const fs::path& logs, const std::string& credentials,
                bool receipts, const std::vector<std::string>& coordinator_args,
                const std::string& discovery_server) {
  Team team;
  const fs::path bin = own_directory();
  std::vector<std::string> common = {"--scenario",           scenario_file, "--domain",
                                     std::to_string(domain), "--transport", transport};
  if (!discovery_server.empty()) {  // IPv4:PORT: a fast-discovery-server of the team's own, first
    const auto colon = discovery_server.rfind(':');
    team.children.push_back(spawn("discovery-server", "fast-discovery-server",
                                  {"-i", "0", "-l", discovery_server.substr(0, colon), "-p",
                                   discovery_server.substr(colon + 1)},
                                  logs / "discovery-server.log"));
    team.children.back().stop_signal = SIGINT;  // which makes it clean up /dev/shm
    common.insert(common.end(), {"--discovery-server", discovery_server});
  }
  if (!credentials.empty()) common.insert(common.end(), {"--security", credentials});
  for (const auto& agent : scenario.agents) {
    auto args = common;
    args.insert(args.end(), {"--agent", agent.id});
    if (receipts)
      args.insert(args.end(), {"--receipts", (logs / (agent.id + ".receipts")).string()});
    team.children.push_back(spawn(agent.id, bin / "trust-agent", args, logs / (agent.id + ".log")));
  }
  auto args = common;
  args.insert(args.end(), coordinator_args.begin(), coordinator_args.end());
  team.children.push_back(
      spawn("coordinator", bin / "coordinator", args, logs / "coordinator.log"));
  return team;
}

std::unique_ptr<dds::Bus> join(const Scenario& scenario, const std::string& transport, int domain,
                               Observer& seen, const std::string& credentials,
                               std::chrono::seconds timeout, const std::function<bool()>& ready,
                               const std::string& discovery_server) {
  dds::BusOptions options = bus_options(domain, transport, "bench-source");
  options.discovery_server = discovery_server;
  if (!credentials.empty()) {
    // Publishes tasks and reads assignments, outcomes and beliefs: a coordinator's grant.
    options.security.credentials = credentials;
    options.security.identity = "coordinator-standby";
  }
  auto bus = std::make_unique<dds::Bus>(scenario, options, nullptr);
  bus->advertise(dds::Topic::TaskRequests);
  bus->on_assignment([&seen](const Assignment& a) {
    const auto now = BenchClock::now();
    std::lock_guard<std::mutex> l(seen.mutex);
    seen.assigned.emplace(a.task_id, now);
    seen.cv.notify_all();
  });
  // Done when the ledger says so: the coordinator's results, a burst's in one sample (the
  // agents' outcomes, one sample per task, made the bench one more reader woken per task).
  bus->on_result([&seen](const TaskResult& r) {
    const auto now = BenchClock::now();
    std::lock_guard<std::mutex> l(seen.mutex);
    if (seen.done.insert(r.decision.task_id).second) seen.last_done = now;
    seen.cv.notify_all();
  });
  seen.introduced.assign(scenario.agents.size(), false);
  bus->on_beliefs([&seen](const BeliefUpdate& b) {
    std::lock_guard<std::mutex> l(seen.mutex);
    seen.introduced[b.agent] = true;
  });
  const auto deadline = BenchClock::now() + timeout;
  dds::HandshakeWatch handshakes;  // DDS Security: a stalled handshake (docs/security.md)
  const auto log = make_logger("bench");
  for (;;) {
    handshakes.check(*bus, monotonic(BenchClock::now()), *log);
    bool all = bus->matched_readers(dds::Topic::TaskRequests) >= 1;
    {
      std::lock_guard<std::mutex> l(seen.mutex);
      all = all &&
            std::all_of(seen.introduced.begin(), seen.introduced.end(), [](bool b) { return b; });
    }
    if (all && (!ready || ready())) break;
    stop_if_asked();
    if (BenchClock::now() > deadline) {
      throw std::runtime_error(
          fmt::format("the benchmark team did not assemble in {} s", timeout.count()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  seen.assembled = BenchClock::now();
  // The coordinator starts deciding once it has heard everyone; give discovery a moment.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return bus;
}

std::map<std::uint64_t, double> read_receipts(const Scenario& scenario, const fs::path& logs) {
  std::map<std::uint64_t, double> arrived;
  for (const auto& agent : scenario.agents) {
    std::ifstream in(logs / (agent.id + ".receipts"));
    std::uint64_t task = 0;
    double at = 0;
    while (in >> task >> at) {  // the first arrival counts (direct or broadcast)
      auto [it, fresh] = arrived.emplace(task, at);
      if (!fresh) it->second = std::min(it->second, at);
    }
  }
  return arrived;
}

}  // namespace trustalloc::bench
