#include "trustalloc/bench/e2e.hpp"

#include "trustalloc/bench/percentile.hpp"
#include "trustalloc/bench/team.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"
#include "trustalloc/dds/issue_credentials.hpp"
#include "trustalloc/dds/ping.hpp"
#include "trustalloc/launch/process.hpp"
#include "trustalloc/launch/runtime.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace trustalloc::bench {
using namespace trustalloc::launch;  // the benches start their teams with the launch library
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The credentials of a bench scenario's team (what `trustalloc security init` makes); returns
// their directory.
// With the secured ping-pong pair's.
std::string make_credentials(const std::string& scenario_file, const fs::path& out) {
  dds::CredentialsOptions options;
  options.team = scenario_file;
  options.out = out.string();
  options.ping_pair = true;
  dds::issue_credentials(config::load_scenario(scenario_file), options);
  return out.string();
}

// One measurement; secured with credentials made for it when `secure`.
// Tasks sent before the measured ones: more than the assignment pool (256 slots), so that the
// steady state is measured, with hot pages.
constexpr int kWarmup = 300;

// What the interleaved phase measured: round trips (plain, and secured when the team is),
// the bench's own arrivals, and when each measured task was published.
struct LatencySamples {
  std::vector<double> rtt, rtt_secured, latency;
  std::map<std::uint64_t, double> sent_at;  // measured tasks: when published (steady clock, s)
};

// `secured_ping`: the secured pair's end (a secured team), timed between the plain round trip
// and the allocation.
LatencySamples sample_latency(const E2eOptions& o, const Scenario& scenario,
                              dds::PingEndpoint& ping, dds::PingEndpoint* secured_ping,
                              dds::Bus& bus, Observer& seen) {
  LatencySamples samples;
  auto& rtt = samples.rtt;
  auto& latency = samples.latency;
  auto& sent_at = samples.sent_at;
  TaskGenerator tasks = scenario.tasks;
  Rng rng(7);
  // Both measurements start from the same state: 2 ms of quiet after the previous task, so
  // that each pays the same wake-ups from idle.
  auto quiet = [] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); };
  for (int t = 0; t < o.samples + kWarmup; ++t) {
    stop_if_asked();
    quiet();
    const auto round_trip = ping.measure(1, 2.0);
    quiet();
    if (t >= kWarmup && !round_trip.empty()) rtt.push_back(round_trip.front());
    if (secured_ping) {
      const auto secured = secured_ping->measure(1, 2.0);
      quiet();
      if (t >= kWarmup && !secured.empty()) samples.rtt_secured.push_back(secured.front());
    }
    const auto id = static_cast<std::uint64_t>(t);
    const auto sent = Clock::now();
    bus.publish(TaskRequest{id, tasks.next(rng)});

    std::unique_lock<std::mutex> lock(seen.mutex);
    if (!seen.cv.wait_for(lock, std::chrono::seconds(5),
                          [&] { return seen.assigned.count(id) > 0; })) {
      throw std::runtime_error(fmt::format("task {} was never assigned", id));
    }
    if (t >= kWarmup) {
      latency.push_back(
          std::chrono::duration<double, std::micro>(seen.assigned[id] - sent).count());
      sent_at[id] = std::chrono::duration<double>(sent.time_since_epoch()).count();
    }
    if (std::getenv("TRUSTALLOC_BENCH_KEEP")) {
      std::fprintf(stderr, "task %llu sent at %.6f, assignment heard at %.6f\n",
                   static_cast<unsigned long long>(id),
                   std::chrono::duration<double>(sent.time_since_epoch()).count(),
                   std::chrono::duration<double>(seen.assigned[id].time_since_epoch()).count());
    }
    // Lockstep: the next task once this one's result is heard. A result that never comes (the
    // bench's participant cut off from the team, e.g. a handshake left open) ends the run with
    // that reason, rather than 5 s per remaining task and no output.
    if (!seen.cv.wait_for(lock, std::chrono::seconds(5), [&] { return seen.done.count(id) > 0; })) {
      throw std::runtime_error(fmt::format("the result of task {} was never heard", id));
    }
  }
  return samples;
}

// 1 and 2. Raw round trips and allocation latency, interleaved one for one so that both see the
// same machine: the pong process and the N-agent team run side by side throughout.
void measure_latency(const E2eOptions& o, const fs::path& dir, const std::string& credentials,
                     nlohmann::ordered_json& out) {
  const fs::path bin = own_directory();
  const std::string file = write_bench_scenario(dir, "latency", o.agents, o.samples + kWarmup, 1);
  const Scenario scenario = config::load_scenario(file);
  fs::create_directories(dir / "latency");
  Team team =
      start_team(file, scenario, o.domain + 1, o.transport, dir / "latency", credentials, true);
  team.children.push_back(
      spawn("pong", bin / "trustalloc",
            {"bench", "pong", "--domain", std::to_string(o.domain), "--transport", o.transport},
            dir / "pong.log"));
  // A secured team: the same ping-pong secured as the team is (its own domain, the pair's own
  // credentials), so that what security adds to a one-sample hop by itself is measured beside
  // what it adds to the team's.
  std::unique_ptr<dds::PingEndpoint> secured_ping;
  if (!credentials.empty()) {
    team.children.push_back(spawn("secured-pong", bin / "trustalloc",
                                  {"bench", "pong", "--domain", std::to_string(o.domain + 3),
                                   "--transport", o.transport, "--credentials", credentials},
                                  dir / "secured-pong.log"));
    dds::BusOptions options = bus_options(o.domain + 3, o.transport, "ping");
    options.security.credentials = credentials;
    secured_ping = std::make_unique<dds::PingEndpoint>(dds::PingEndpoint::Role::Ping, options);
  }
  dds::PingEndpoint ping(dds::PingEndpoint::Role::Ping, bus_options(o.domain, o.transport, "ping"));
  if (!ping.wait_matched(30)) throw std::runtime_error("no pong process");
  if (secured_ping && !secured_ping->wait_matched(30)) {
    throw std::runtime_error("the secured pong process was not matched within 30 s (see " +
                             (dir / "secured-pong.log").string() + ")");
  }
  Observer seen;
  auto bus = join(scenario, o.transport, o.domain + 1, seen, credentials);
  LatencySamples samples = sample_latency(o, scenario, ping, secured_ping.get(), *bus, seen);
  const auto& rtt = samples.rtt;
  const auto& latency = samples.latency;
  const auto& sent_at = samples.sent_at;
  out["rtt_p50_us"] = percentile(rtt, 0.5);
  out["rtt_p99_us"] = percentile(rtt, 0.99);
  out["rtt_samples"] = rtt.size();
  if (secured_ping) {
    out["rtt_secured_p50_us"] = percentile(samples.rtt_secured, 0.5);
    out["rtt_secured_p99_us"] = percentile(samples.rtt_secured, 0.99);
    out["rtt_secured_samples"] = samples.rtt_secured.size();
  }
  out["agents"] = o.agents;
  // Until the assignment reached the assignee: the agents' receipts, written as they stop (the
  // same monotonic clock in every process). The bench's own reader, the last one a writer
  // sends to (it joined last), is kept as `alloc_observer_*` for comparison.
  bus.reset();
  stop_all(team.children);
  const std::map<std::uint64_t, double> arrived = read_receipts(scenario, dir / "latency");
  std::vector<double> at_assignee;
  for (const auto& [task, sent] : sent_at) {
    if (auto it = arrived.find(task); it != arrived.end())
      at_assignee.push_back((it->second - sent) * 1e6);
  }
  if (at_assignee.size() != sent_at.size()) {
    throw std::runtime_error(fmt::format("receipts of {} of {} measured tasks missing",
                                         sent_at.size() - at_assignee.size(), sent_at.size()));
  }
  out["alloc_p50_us"] = percentile(at_assignee, 0.5);
  out["alloc_p99_us"] = percentile(at_assignee, 0.99);
  out["alloc_samples"] = at_assignee.size();
  out["alloc_over_rtt_p50"] = out["alloc_p50_us"].get<double>() / out["rtt_p50_us"].get<double>();
  out["alloc_observer_p50_us"] = percentile(latency, 0.5);
  out["alloc_observer_p99_us"] = percentile(latency, 0.99);
}

// 3. Sustained throughput with 10 agents: every task published at once, pipelined decisions.
void measure_throughput(const E2eOptions& o, const fs::path& dir, const std::string& credentials,
                        nlohmann::ordered_json& out) {
  const int in_flight = 64;
  const std::string file =
      write_bench_scenario(dir, "throughput", o.throughput_agents, o.throughput_tasks, in_flight);
  const Scenario scenario = config::load_scenario(file);
  fs::create_directories(dir / "throughput");
  Team team =
      start_team(file, scenario, o.domain + 2, o.transport, dir / "throughput", credentials);
  Observer seen;
  auto bus = join(scenario, o.transport, o.domain + 2, seen, credentials);
  // The bench is the task source here and counts outcomes; the beliefs (read to know the team
  // assembled) and the assignments it no longer needs would make it one more process woken on
  // every broadcast, measured at −15 to −20 % of the team's throughput on this 2-CPU machine.
  bus->unsubscribe(dds::Topic::Beliefs);
  bus->unsubscribe(dds::Topic::Assignments);
  TaskGenerator tasks = scenario.tasks;
  Rng rng(11);
  const auto begin = Clock::now();
  for (int t = 0; t < o.throughput_tasks; ++t)
    bus->publish(TaskRequest{static_cast<std::uint64_t>(t), tasks.next(rng)});
  std::unique_lock<std::mutex> lock(seen.mutex);
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < deadline && !seen.cv.wait_for(lock, std::chrono::milliseconds(200), [&] {
    return seen.done.size() >= static_cast<std::size_t>(o.throughput_tasks);
  })) {
    lock.unlock();
    stop_if_asked();
    lock.lock();
  }
  const double seconds = std::chrono::duration<double>(seen.last_done - begin).count();
  out["throughput_agents"] = o.throughput_agents;
  out["throughput_tasks"] = o.throughput_tasks;
  out["throughput_max_in_flight"] = in_flight;
  out["throughput_tasks_per_s"] =
      seen.done.empty() ? 0.0 : static_cast<double>(seen.done.size()) / seconds;
  out["tasks_lost"] = o.throughput_tasks - static_cast<int>(seen.done.size());
}

nlohmann::ordered_json measure(const E2eOptions& o, const fs::path& dir, bool secure) {
  fs::create_directories(dir);
  nlohmann::ordered_json out;
  out["transport"] = o.transport;
  out["security"] = secure;
  // One set of credentials for both teams (agent ids a0, a1, ...: the larger team's cover the
  // smaller's): a process whose second secured participant used other CAs than its first was not
  // heard by its team (seen with Fast DDS 2.9.1).
  std::string credentials;
  if (secure) {
    const std::string file =
        write_bench_scenario(dir, "credentials", std::max(o.agents, o.throughput_agents), 10, 1);
    credentials = make_credentials(file, dir / "credentials");
  }

  measure_latency(o, dir, credentials, out);
  measure_throughput(o, dir, credentials, out);
  return out;
}

// One measurement's lines.
std::string measurement_text(const E2eOptions& o, const nlohmann::ordered_json& out) {
  std::string text = fmt::format("transport {}{}\n", o.transport,
                                 out["security"].get<bool>() ? ", DDS Security" : "");
  text += fmt::format("raw round trip          p50 {:8.1f} µs   p99 {:8.1f} µs\n",
                      out["rtt_p50_us"].get<double>(), out["rtt_p99_us"].get<double>());
  if (out.contains("rtt_secured_p50_us")) {
    text += fmt::format("secured round trip      p50 {:8.1f} µs   p99 {:8.1f} µs\n",
                        out["rtt_secured_p50_us"].get<double>(),
                        out["rtt_secured_p99_us"].get<double>());
  }
  text += fmt::format(
      "allocation, {:>2} agents   p50 {:8.1f} µs   p99 {:8.1f} µs   ({:.2f}× the round trip)\n",
      o.agents, out["alloc_p50_us"].get<double>(), out["alloc_p99_us"].get<double>(),
      out["alloc_over_rtt_p50"].get<double>());
  text += fmt::format("throughput, {:>2} agents   {:8.0f} tasks/s, {} lost\n", o.throughput_agents,
                      out["throughput_tasks_per_s"].get<double>(), out["tasks_lost"].get<int>());
  return text;
}

volatile std::sig_atomic_t g_pong_stop = 0;
extern "C" void on_pong_stop(int) {
  g_pong_stop = 1;
}

}  // namespace

nlohmann::ordered_json run_e2e(const E2eOptions& o) {
  install_stop_handlers();
  const fs::path dir = fs::temp_directory_path() / fmt::format("trustalloc-bench-{}", getpid());
  nlohmann::ordered_json out;
  if (!o.security) {
    out = measure(o, dir, false);
  } else {
    // The same run: a plain team, then a secured one on the same domains (the first is gone).
    out["plain"] = measure(o, dir / "plain", false);
    out["secure"] = measure(o, dir / "secure", true);
    const auto& p = out["plain"];
    const auto& s = out["secure"];
    // What security adds to the ping-pong's two hops (measured in the secured half, beside the
    // plain round trip) added to the plain allocation's two hops: the allocation ratio the team
    // would have if security cost it nothing beyond what it costs DDS itself.
    const double plain_alloc = p["alloc_p50_us"].get<double>();
    const double hops_added = s["rtt_secured_p50_us"].get<double>() - s["rtt_p50_us"].get<double>();
    out["secure_over_plain"] = {
        {"alloc_p50", s["alloc_p50_us"].get<double>() / plain_alloc},
        {"rtt_p50", s["rtt_secured_p50_us"].get<double>() / s["rtt_p50_us"].get<double>()},
        {"alloc_p50_transport_floor", (plain_alloc + hops_added) / plain_alloc},
        {"alloc_p99", s["alloc_p99_us"].get<double>() / p["alloc_p99_us"].get<double>()},
        {"throughput",
         s["throughput_tasks_per_s"].get<double>() / p["throughput_tasks_per_s"].get<double>()}};
  }
  if (!std::getenv("TRUSTALLOC_BENCH_KEEP")) fs::remove_all(dir);  // keep the logs when asked
  return out;
}

std::string e2e_text(const E2eOptions& o, const nlohmann::ordered_json& out) {
  if (!o.security) return measurement_text(o, out);
  const auto& r = out["secure_over_plain"];
  return measurement_text(o, out["plain"]) + measurement_text(o, out["secure"]) +
         fmt::format("secured / plain: allocation p50 {:.2f}×, p99 {:.2f}×, throughput {:.2f}×\n",
                     r["alloc_p50"].get<double>(), r["alloc_p99"].get<double>(),
                     r["throughput"].get<double>()) +
         fmt::format(
             "                 round trip p50 {:.2f}×; allocation p50 with only what "
             "security adds to the round trip's two hops {:.2f}×\n",
             r["rtt_p50"].get<double>(), r["alloc_p50_transport_floor"].get<double>());
}

void run_pong(const PongOptions& o) {
  std::signal(SIGTERM, on_pong_stop);
  std::signal(SIGINT, on_pong_stop);
  dds::BusOptions options = bus_options(o.domain, o.transport, "pong");
  options.security.credentials = o.credentials;
  dds::PingEndpoint pong(dds::PingEndpoint::Role::Pong, options);
  while (!g_pong_stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

}  // namespace trustalloc::bench
