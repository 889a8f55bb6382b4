// `trustalloc team status` (team_status.hpp): listening to a running team.
#include "trustalloc/bench/team_status.hpp"

#include "trustalloc/bench/team.hpp"
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/core/team_beliefs.hpp"
#include "trustalloc/dds/bus.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace trustalloc::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Listens until the coordinator and every agent have been heard, or `seconds` are up.
TeamStatus listen(const Scenario& scenario, dds::Bus& bus, double seconds) {
  const std::size_t n = scenario.agents.size();
  // Shared with the handlers, which may still run while the bus is being deleted.
  struct Shared {
    std::mutex mutex;
    TeamStatus heard;
  };
  auto shared = std::make_shared<Shared>();
  shared->heard.status.resize(n);
  shared->heard.beliefs.resize(n);
  bus.on_agent_status([shared](const AgentStatus& s) {
    std::lock_guard<std::mutex> l(shared->mutex);
    shared->heard.status[s.agent] = s;
  });
  // Every agent sends its full beliefs to a reader that joins (this one); deltas apply on top.
  bus.on_beliefs([shared](const BeliefUpdate& u) {
    std::lock_guard<std::mutex> l(shared->mutex);
    auto& held = shared->heard.beliefs[u.agent];
    if (!held && !u.full) return;
    if (!held) held.emplace();
    apply_update(u, *held);
  });
  bus.on_coordinator_status([shared](const CoordinatorStatus& s) {
    std::lock_guard<std::mutex> l(shared->mutex);
    shared->heard.coordinator = s;
  });
  bus.on_agent_lost([shared](const std::string&, std::optional<AgentIndex>) {
    std::lock_guard<std::mutex> l(shared->mutex);
    ++shared->heard.lost;
  });
  const TeamStatus& h = shared->heard;
  auto all = [&] {
    return h.coordinator &&
           std::all_of(h.status.begin(), h.status.end(),
                       [](const auto& s) { return s.has_value(); }) &&
           std::all_of(h.beliefs.begin(), h.beliefs.end(),
                       [](const auto& b) { return b.has_value(); });
  };
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(shared->mutex);
      if (all()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::lock_guard<std::mutex> l(shared->mutex);
  TeamStatus copy = h;
  for (AgentIndex a = 0; a < n && !copy.viewer; ++a) {
    if (scenario.agents[a].kind == AgentKind::Robot && copy.beliefs[a]) copy.viewer = a;
  }
  return copy;
}

// A team from the domain alone: its description, heard by a bus of a stand-in team (a bus reads
// any team's description). Throws std::runtime_error when none came within `seconds`.
Scenario hear_team(const dds::BusOptions& options, double seconds) {
  Scenario stand_in;
  stand_in.dimensions = 1;
  stand_in.agents.resize(1);
  stand_in.agents[0].id = "stand-in";
  struct Shared {
    std::mutex mutex;
    std::optional<dds::HeardTeam> heard;
  };
  auto shared = std::make_shared<Shared>();
  dds::Bus bus(stand_in, options, nullptr);
  bus.on_team([shared](const dds::HeardTeam& h) {
    std::lock_guard<std::mutex> l(shared->mutex);
    shared->heard = h;
  });
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(shared->mutex);
      if (shared->heard) return shared->heard->team;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error(fmt::format(
      "no team description (trustalloc/team) on domain {} within {} s: is a coordinator deciding "
      "there? (--scenario FILE names the team without it)",
      options.domain, seconds));
}

}  // namespace

TeamStatus team_status(const TeamStatusOptions& o) {
  dds::BusOptions options = bus_options(o.domain, o.transport, "trustalloc-status");
  options.discovery_server = o.discovery_server;
  Scenario team;
  if (o.scenario.empty()) {
    team = hear_team(options, o.seconds);
  } else {
    const auto file = config::load_scenario_file(o.scenario);
    team = file.scenario;
    // A secured team is read with the `status` credentials of its scenario's directory.
    options.security.credentials = file.deployment.credentials();
  }
  dds::Bus bus(team, options, nullptr);
  TeamStatus status = listen(team, bus, o.seconds);
  status.scenario = team;
  return status;
}

}  // namespace trustalloc::bench
