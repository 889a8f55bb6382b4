#pragma once
/// What the team benchmarks (`bench e2e`, `bench scale`) share: a scenario written for the run,
/// the team started as child processes on a private domain, and the bench's own participant,
/// which joins the team as its task source and watches assignments and results.

#include "trustalloc/launch/process.hpp"

#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace trustalloc::bench {

using BenchClock = std::chrono::steady_clock;

/// The bench participant's options: `transport` is "default" or "udp".
dds::BusOptions bus_options(int domain, const std::string& transport, const std::string& name);

/// A benchmark scenario file `dir/name.yaml`: two dimensions, half-normal tasks, logistic
/// outcomes, fitted trust for both kinds; `team` is the YAML flow map of the team section,
/// `agents` the list's lines ("  - {id: ...}\n" each). Returns its path.
std::string write_bench_scenario(const std::filesystem::path& dir, const std::string& name,
                                 int tasks, const std::string& team, const std::string& agents);

/// A team of `agents` (alternately robots and humans, no priors) deciding `in_flight` tasks at
/// once, with as much staleness allowed (none in lockstep).
std::string write_bench_scenario(const std::filesystem::path& dir, const std::string& name,
                                 int agents, int tasks, int in_flight);

/// Assignments and results (tasks done, as the ledger recorded them) as the bench's own
/// participant heard them.
struct Observer {
  std::mutex mutex;
  std::condition_variable cv;
  std::unordered_map<std::uint64_t, BenchClock::time_point> assigned;
  std::unordered_set<std::uint64_t> done;
  BenchClock::time_point last_done;
  std::vector<bool> introduced;      // an agent's beliefs were heard
  BenchClock::time_point assembled;  // set by join: when the team was seen complete
};

/// SIGINT/SIGTERM (launch::install_stop_handlers): throws, so that every launch::Team unwinds
/// and stops its processes.
void stop_if_asked();

/// Starts one trust-agent per agent of `scenario`, then the coordinator, on `domain`.
/// `credentials` (DDS Security) empty: a plain team.
/// `receipts`: each agent writes when its assignments arrived into logs/<agent>.receipts.
/// `coordinator_args` go to the coordinator only (e.g. --summary FILE).
launch::Team start_team(const std::string& scenario_file, const Scenario& scenario, int domain,
                        const std::string& transport, const std::filesystem::path& logs,
                        const std::string& credentials, bool receipts = false,
                        const std::vector<std::string>& coordinator_args = {},
                        const std::string& discovery_server = {});

/// Joins the team as its task source and waits until the coordinator's task reader matched,
/// every agent introduced itself (its beliefs are on the bus) and `ready` (when given) holds;
/// throws when that takes longer than `timeout`. `seen.assembled` is the moment it all held.
std::unique_ptr<dds::Bus> join(const Scenario& scenario, const std::string& transport, int domain,
                               Observer& seen, const std::string& credentials,
                               std::chrono::seconds timeout = std::chrono::seconds(60),
                               const std::function<bool()>& ready = {},
                               const std::string& discovery_server = {});

/// When each task's assignment first reached its assignee (monotonic seconds), from the agents'
/// receipts in `logs` (written as they stop).
std::map<std::uint64_t, double> read_receipts(const Scenario& scenario,
                                              const std::filesystem::path& logs);

/// Seconds since the monotonic clock's epoch, as the services' receipts read it.
inline double monotonic(BenchClock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

}  // namespace trustalloc::bench
