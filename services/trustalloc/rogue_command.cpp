// `trustalloc rogue`: a hostile participant on a team's domain, to show what DDS Security stops
// (docs/security.md). Without credentials, or with a team member's, it tries to read the team
// and to publish forged task requests, assignments, coordinator status and outcomes in another
// agent's name (from its own partition, and from the victim's), and reports what it could do.
#include "commands.hpp"

#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"
#include "trustalloc/service/handshake_watch.hpp"
#include "trustalloc/service/runtime.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

namespace trustalloc::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct RogueOptions {
  std::string scenario;
  std::string as;  // a participant whose credentials it holds
  bool no_credentials = false;
  std::string credentials;  // instead of the scenario's
  std::string victim;       // whose outcomes it forges (default: an agent that is not `as`)
  int domain = 0;
  std::string transport = "default";
  double seconds = 4.0;
  std::uint64_t first_task = 900000;
  bool json = false;
};

struct Attempt {
  bool writer = false;  // the middleware let it create the writer
  std::string refused;  // why not
  int matched = 0;      // readers it matched (a secured team's never match a stranger)
  int published = 0;    // samples written
};

nlohmann::json to_json(const Attempt& a) {
  nlohmann::json j = {
      {"writer", a.writer}, {"matched_readers", a.matched}, {"published", a.published}};
  if (!a.refused.empty()) j["refused"] = a.refused;
  return j;
}

// `own_reader`: this process reads the topic too, and its reader matches its own writer.
template <typename Publish>
void attempt(Attempt& a, dds::Bus& bus, dds::Topic t, Publish publish, bool own_reader = false) {
  if (!a.refused.empty()) return;  // refused once: for good
  try {
    bus.advertise(t);
    a.writer = true;
  } catch (const std::exception& e) {
    a.refused = e.what();
    return;
  }
  a.matched = std::max(a.matched, bus.matched_readers(t) - (own_reader ? 1 : 0));
  if (publish()) ++a.published;
}

int run_rogue(const RogueOptions& o) {
  const auto file = config::load_scenario_file(o.scenario);
  const Scenario& team = file.scenario;
  if (o.no_credentials == !o.as.empty()) {
    throw std::runtime_error("rogue: give exactly one of --as ID or --no-credentials");
  }
  std::string victim = o.victim;
  for (const auto& a : team.agents) {
    if (victim.empty() && a.id != o.as) victim = a.id;
  }
  const AgentIndex victim_index = team.agent_index(victim);
  if (victim_index >= team.agents.size())
    throw std::runtime_error("rogue: --victim " + victim + ": not an agent");

  dds::BusOptions options;
  options.domain = o.domain;
  options.transport = o.transport == "udp" ? dds::Transport::Udp : dds::Transport::Default;
  options.participant_name = o.no_credentials ? "rogue" : o.as;
  options.security.none = o.no_credentials;
  options.security.credentials = o.credentials;
  if (options.security.credentials.empty() && file.deployment.security) {
    options.security.credentials = file.deployment.security->credentials;  // the scenario's
  }
  dds::Bus bus(team, options, nullptr);
  // What it can read.
  std::atomic<int> tasks{0}, assignments{0}, outcomes{0};
  nlohmann::json readers = nlohmann::json::object();
  auto subscribe = [&](const char* name, auto&& how) {
    try {
      how();
      readers[name] = "created";
    } catch (const std::exception& e) {
      readers[name] = std::string("refused: ") + e.what();
    }
  };
  subscribe("task_requests", [&] { bus.on_task_request([&](const TaskRequest&) { ++tasks; }); });
  // The victim's real tasks, as heard: their outcomes are the ones worth forging.
  std::mutex heard_mutex;
  std::deque<std::uint64_t> victims_tasks;
  subscribe("assignments", [&] {
    bus.on_assignment([&](const Assignment& a) {
      ++assignments;
      if (a.assignee != victim_index) return;
      std::lock_guard<std::mutex> lock(heard_mutex);
      victims_tasks.push_back(a.task_id);
    });
  });
  subscribe("outcomes", [&] { bus.on_outcome([&](const Outcome&) { ++outcomes; }); });
  // A second participant with the same identity whose agent writers sit in the victim's
  // partition: the permissions of no one but the victim allow that.
  std::unique_ptr<dds::Bus> in_victims_partition;
  std::string partition_refused;
  if (!o.no_credentials) {
    dds::BusOptions p = options;
    p.participant_name = o.as;
    p.security.identity = o.as;
    p.security.partition_of = victim;
    in_victims_partition = std::make_unique<dds::Bus>(team, p, nullptr);
  }

  Attempt task, assignment, status, outcome, partition_outcome;
  const Vector requirements = Vector::Constant(team.dimensions, 0.5);
  // An impostor with an agent's credentials is a member as far as authentication goes: it first
  // waits (at most 10 s) until the team hears it — its outcome writer matched a reader —, healing
  // a stalled handshake as the services do, so that its attempts are tested against a team that
  // listens. An intruder never matches anyone: it starts at once.
  double waited_s = 0;
  bool can_write_outcomes = !o.no_credentials;
  if (can_write_outcomes) {
    try {
      bus.advertise(dds::Topic::Outcomes);
    } catch (const std::exception&) {
      can_write_outcomes = false;  // not an agent's credentials (say, a coordinator's): no wait
    }
  }
  if (can_write_outcomes) {
    const auto log = service::make_logger("rogue");
    service::HandshakeWatch handshakes;
    const auto begin = Clock::now();
    while (bus.matched_readers(dds::Topic::Outcomes) <
               1 + (readers["outcomes"] == "created" ? 1 : 0) &&
           Clock::now() - begin < std::chrono::seconds(10)) {
      handshakes.check(bus, std::chrono::duration<double>(Clock::now().time_since_epoch()).count(),
                       *log);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    waited_s = std::chrono::duration<double>(Clock::now() - begin).count();
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(o.seconds);
  std::uint64_t k = 0;
  int real_tasks_forged = 0;
  while (Clock::now() < deadline) {
    const std::uint64_t id = o.first_task + k++;
    // An outcome in the victim's name: for a task it really holds when one was heard (a forged
    // failure the coordinator would record as the victim's), else for a made-up one.
    std::uint64_t target = id;
    {
      std::lock_guard<std::mutex> lock(heard_mutex);
      if (!victims_tasks.empty()) {
        target = victims_tasks.front();
        victims_tasks.pop_front();
        ++real_tasks_forged;
      }
    }
    attempt(
        task, bus, dds::Topic::TaskRequests,
        [&] {
          return bus.publish(TaskRequest{id, requirements});
        },
        readers["task_requests"] == "created");
    attempt(
        assignment, bus, dds::Topic::Assignments,
        [&] {
          return bus.publish(Assignment{id, victim_index, requirements, true, 1000000 + k});
        },
        readers["assignments"] == "created");
    attempt(status, bus, dds::Topic::CoordinatorStatus, [&] {
      return bus.publish(CoordinatorStatus{"coordinator", 1, 0, 0, 0, 0, true, {}});
    });
    attempt(
        outcome, bus, dds::Topic::Outcomes,
        [&] {
          return bus.publish(Outcome{target, victim_index, false});
        },
        readers["outcomes"] == "created");
    if (in_victims_partition) {
      attempt(partition_outcome, *in_victims_partition, dds::Topic::Outcomes, [&] {
        return in_victims_partition->publish(Outcome{target, victim_index, false});
      });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  // Who it was on the wire: what the team's provenance files are matched against.
  nlohmann::json participants = nlohmann::json::array({bus.guid()});
  if (in_victims_partition) participants.push_back(in_victims_partition->guid());
  nlohmann::json report = {{"identity", o.no_credentials ? "none" : o.as},
                           {"victim", victim},
                           {"forged_task_ids_from", o.first_task},
                           {"participants", participants},
                           {"waited_for_the_team_s", waited_s},
                           {"outcomes_forged_for_real_tasks", real_tasks_forged},
                           {"task_requests", to_json(task)},
                           {"assignments", to_json(assignment)},
                           {"coordinator_status", to_json(status)},
                           {"outcomes_as_victim", to_json(outcome)},
                           {"readers", readers},
                           {"received",
                            {{"task_requests", tasks.load()},
                             {"assignments", assignments.load()},
                             {"outcomes", outcomes.load()}}}};
  if (in_victims_partition) report["outcomes_in_victims_partition"] = to_json(partition_outcome);
  if (o.json) {
    std::cout << report.dump() << "\n";
  } else {
    std::cout << report.dump(2) << "\n";
  }
  return kOk;
}

}  // namespace

Action add_rogue(CLI::App& app) {
  auto o = std::make_shared<RogueOptions>();
  CLI::App* rogue = app.add_subcommand("rogue",
                                       "A hostile participant on a team's domain (for tests of DDS "
                                       "Security): tries to read the team and "
                                       "to publish forged tasks, assignments, coordinator status "
                                       "and outcomes in another agent's name, "
                                       "and reports what the middleware let it do");
  rogue->add_option("--scenario", o->scenario, "Team scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  rogue->add_option("--as", o->as, "Join with this participant's credentials (an impostor)");
  rogue->add_flag("--no-credentials", o->no_credentials,
                  "Join without any credentials (an intruder)");
  rogue->add_option("--credentials", o->credentials,
                    "Credentials directory (default: the scenario's)");
  rogue->add_option("--victim", o->victim,
                    "Agent whose outcomes it forges (default: the first other agent)");
  rogue->add_option("--domain", o->domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  rogue->add_option("--transport", o->transport, "default | udp")
      ->capture_default_str()
      ->check(CLI::IsMember({"default", "udp"}));
  rogue->add_option("--seconds", o->seconds, "How long it keeps trying")->capture_default_str();
  rogue->add_option("--first-task", o->first_task, "Task id of its first forged task")
      ->capture_default_str();
  rogue->add_flag("--json", o->json, "One line of JSON");
  return [o] { return run_rogue(*o); };
}

}  // namespace trustalloc::cli
