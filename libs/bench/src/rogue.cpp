// `trustalloc rogue` (rogue.hpp): a hostile participant, what it forges and what it reports.
#include "trustalloc/bench/rogue.hpp"

#include "trustalloc/bench/team.hpp"
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/bus.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/launch/runtime.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace trustalloc::bench {
namespace {

using Clock = std::chrono::steady_clock;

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

// The victim: --victim, or the first agent whose credentials it does not hold.
AgentIndex victim_of(const RogueOptions& o, const Scenario& team, std::string& victim) {
  victim = o.victim;
  for (const auto& a : team.agents) {
    if (victim.empty() && a.id != o.as) victim = a.id;
  }
  const AgentIndex index = team.agent_index(victim);
  if (index >= team.agents.size())
    throw std::runtime_error("rogue: --victim " + victim + ": not an agent");
  return index;
}

dds::BusOptions rogue_options(const RogueOptions& o, const Deployment& deployment) {
  dds::BusOptions options = bus_options(o.domain, o.transport, o.no_credentials ? "rogue" : o.as);
  options.security.none = o.no_credentials;
  // Without --credentials, the scenario's.
  options.security.credentials = o.credentials.empty() ? deployment.credentials() : o.credentials;
  return options;
}

// One rogue: joins, listens, waits to be heard (an impostor), forges, reports.
class Rogue {
 public:
  explicit Rogue(const RogueOptions& o)
      : o_(o), file_(config::load_scenario_file(o.scenario)), team_(file_.scenario) {
    if (o.no_credentials == !o.as.empty()) {
      throw std::runtime_error("rogue: give exactly one of --as ID or --no-credentials");
    }
    victim_index_ = victim_of(o, team_, victim_);
    const dds::BusOptions options = rogue_options(o, file_.deployment);
    bus_ = std::make_unique<dds::Bus>(team_, options, nullptr);
    // A second participant with the same identity whose agent writers sit in the victim's
    // partition: the permissions of no one but the victim allow that.
    if (!o.no_credentials) {
      dds::BusOptions p = options;
      p.participant_name = o.as;
      p.security.identity = o.as;
      p.security.partition_of = victim_;
      in_victims_partition_ = std::make_unique<dds::Bus>(team_, p, nullptr);
    }
  }
  void listen();
  void wait_for_the_team();
  void forge();
  nlohmann::json report() const;

 private:
  template <typename How>
  void subscribe(const char* name, How how) {
    try {
      how();
      readers_[name] = "created";
    } catch (const std::exception& e) {
      readers_[name] = std::string("refused: ") + e.what();
    }
  }
  bool reads(const char* name) const { return readers_.value(name, "") == "created"; }
  void forge_once(std::uint64_t id, std::uint64_t k);

  const RogueOptions& o_;
  const config::ScenarioFile file_;
  const Scenario& team_;
  std::string victim_;
  AgentIndex victim_index_ = 0;
  std::unique_ptr<dds::Bus> bus_, in_victims_partition_;
  std::atomic<int> tasks_{0}, assignments_{0}, outcomes_{0};
  nlohmann::json readers_ = nlohmann::json::object();
  std::mutex heard_mutex_;
  std::deque<std::uint64_t> victims_tasks_;  // the victim's real tasks, as heard
  Attempt task_, assignment_, status_, outcome_, partition_outcome_;
  double waited_s_ = 0;
  int real_tasks_forged_ = 0;
};

// What it can read.
void Rogue::listen() {
  subscribe("task_requests", [&] { bus_->on_task_request([&](const TaskRequest&) { ++tasks_; }); });
  // The victim's real tasks, as heard: their outcomes are the ones worth forging.
  subscribe("assignments", [&] {
    bus_->on_assignment([&](const Assignment& a) {
      ++assignments_;
      if (a.assignee != victim_index_) return;
      std::lock_guard<std::mutex> lock(heard_mutex_);
      victims_tasks_.push_back(a.task_id);
    });
  });
  subscribe("outcomes", [&] { bus_->on_outcome([&](const Outcome&) { ++outcomes_; }); });
}

// An impostor with an agent's credentials is a member as far as authentication goes: it first
// waits (at most 10 s) until the team hears it — its outcome writer matched a reader —, healing
// a stalled handshake as the services do, so that its attempts are tested against a team that
// listens. An intruder never matches anyone: it starts at once.
void Rogue::wait_for_the_team() {
  if (o_.no_credentials) return;
  try {
    bus_->advertise(dds::Topic::Outcomes);
  } catch (const std::exception&) {
    return;  // not an agent's credentials (say, a coordinator's): no wait
  }
  const auto log = launch::make_logger("rogue");
  dds::HandshakeWatch handshakes;
  const auto begin = Clock::now();
  while (bus_->matched_readers(dds::Topic::Outcomes) < 1 + (reads("outcomes") ? 1 : 0) &&
         Clock::now() - begin < std::chrono::seconds(10)) {
    handshakes.check(*bus_, std::chrono::duration<double>(Clock::now().time_since_epoch()).count(),
                     *log);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  waited_s_ = std::chrono::duration<double>(Clock::now() - begin).count();
}

// One round of forgeries: a task, an assignment, the coordinator's status, and an outcome in
// the victim's name (for a task it really holds when one was heard, else a made-up one).
void Rogue::forge_once(std::uint64_t id, std::uint64_t k) {
  const Vector requirements = Vector::Constant(team_.dimensions, 0.5);
  std::uint64_t target = id;
  {
    std::lock_guard<std::mutex> lock(heard_mutex_);
    if (!victims_tasks_.empty()) {
      target = victims_tasks_.front();
      victims_tasks_.pop_front();
      ++real_tasks_forged_;
    }
  }
  dds::Bus& bus = *bus_;
  attempt(
      task_, bus, dds::Topic::TaskRequests,
      [&] {
        return bus.publish(TaskRequest{id, requirements});
      },
      reads("task_requests"));
  attempt(
      assignment_, bus, dds::Topic::Assignments,
      [&] {
        return bus.publish(Assignment{id, victim_index_, requirements, true, 1000000 + k});
      },
      reads("assignments"));
  attempt(status_, bus, dds::Topic::CoordinatorStatus, [&] {
    return bus.publish(CoordinatorStatus{"coordinator", 1, 0, 0, 0, 0, true, {}, -1, {}, {}});
  });
  attempt(
      outcome_, bus, dds::Topic::Outcomes,
      [&] {
        return bus.publish(Outcome{target, victim_index_, false});
      },
      reads("outcomes"));
  if (in_victims_partition_) {
    attempt(partition_outcome_, *in_victims_partition_, dds::Topic::Outcomes, [&] {
      return in_victims_partition_->publish(Outcome{target, victim_index_, false});
    });
  }
}

void Rogue::forge() {
  const auto deadline = Clock::now() + std::chrono::duration<double>(o_.seconds);
  std::uint64_t k = 0;
  while (Clock::now() < deadline) {
    const std::uint64_t id = o_.first_task + k++;
    forge_once(id, k);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

nlohmann::json Rogue::report() const {
  // Who it was on the wire: what the team's provenance files are matched against.
  nlohmann::json participants = nlohmann::json::array({bus_->guid()});
  if (in_victims_partition_) participants.push_back(in_victims_partition_->guid());
  nlohmann::json report = {{"identity", o_.no_credentials ? "none" : o_.as},
                           {"victim", victim_},
                           {"forged_task_ids_from", o_.first_task},
                           {"participants", participants},
                           {"waited_for_the_team_s", waited_s_},
                           {"outcomes_forged_for_real_tasks", real_tasks_forged_},
                           {"task_requests", to_json(task_)},
                           {"assignments", to_json(assignment_)},
                           {"coordinator_status", to_json(status_)},
                           {"outcomes_as_victim", to_json(outcome_)},
                           {"readers", readers_},
                           {"received",
                            {{"task_requests", tasks_.load()},
                             {"assignments", assignments_.load()},
                             {"outcomes", outcomes_.load()}}}};
  if (in_victims_partition_) report["outcomes_in_victims_partition"] = to_json(partition_outcome_);
  return report;
}

}  // namespace

nlohmann::json run_rogue(const RogueOptions& o) {
  Rogue rogue(o);
  rogue.listen();
  rogue.wait_for_the_team();
  rogue.forge();
  return rogue.report();
}

}  // namespace trustalloc::bench
