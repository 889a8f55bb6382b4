// trust-agent — one team member: holds its trust in every teammate, learns from every outcome,
// executes the tasks assigned to it (simulated, asked at the terminal, or read from stdin) and
// publishes how they went. The logic is trustalloc::AgentLogic (libs/core).
#include "trustalloc/core/agent_logic.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/service/handshake_watch.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>
#include <unordered_map>

using namespace trustalloc;
using service::monotonic_seconds;

namespace {

enum class Mode { Simulated, Interactive, Stdin };

// Reads one outcome for `task` from a person or a script; nullopt at end of input.
std::optional<bool> ask_outcome(const Assignment& task, Mode mode, const std::string& self) {
  if (mode == Mode::Interactive) {
    std::cout << "\n" << self << ": task " << task.task_id << " needs";
    for (Eigen::Index i = 0; i < task.requirements.size(); ++i) {
      std::cout << " λ̄" << i + 1 << "=" << task.requirements[i];
    }
    std::cout << "\n  did it succeed? [s]uccess / [f]ailure: " << std::flush;
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    for (auto& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (line == "s" || line == "success" || line == "1" || line == "y" || line == "yes") return true;
    if (line == "f" || line == "failure" || line == "0" || line == "n" || line == "no") return false;
    if (line.empty() || line[0] == '#') continue;
    std::cerr << "  please answer s or f (got '" << line << "')\n";
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trust-agent: one human or robot of a trustalloc team"};
  service::ConfigFlags flags(app);
  flags.add_agent_flag(app);
  flags.add_state_flag(app);
  bool interactive = false, from_stdin = false;
  app.add_flag("--interactive", interactive, "Ask a person at the terminal how each task went");
  app.add_flag("--outcomes-from-stdin", from_stdin,
               "Read one outcome per assigned task from stdin (s/f, success/failure, 1/0)");
  std::string receipts_file;
  app.add_option("--receipts", receipts_file,
                 "At exit, write here when each of this agent's assignments arrived: a line `TASK SECONDS` "
                 "(monotonic clock, as the process's DDS listener had it; for `trustalloc bench e2e`)");
  auto log = service::make_logger("trust-agent");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  const AgentIndex self = scenario.agent_index(config.agent);
  if (self == scenario.agents.size()) {
    log->error("agent '{}' is not in {} (--agent or agent: in --config)", config.agent, config.scenario);
    return 2;
  }
  log = service::make_logger(config.agent);
  const Mode mode = interactive ? Mode::Interactive : from_stdin ? Mode::Stdin : Mode::Simulated;
  service::install_stop_handlers();

  const std::size_t n = scenario.agents.size();
  const AgentSpec& me = scenario.agents[self];
  const std::uint64_t incarnation = static_cast<std::uint64_t>(monotonic_seconds() * 1e6);
  service::EventLoop loop;
  AgentLogic agent(scenario, self);
  AgentLogic::Output out;
  // Durable state: what a burst accepted and learned is saved (one transaction) before anything
  // the burst produced is published.
  std::unique_ptr<store::AgentStore> db;
  std::vector<Assignment> accepted;
  std::vector<LearnedOutcome> learned;
  std::vector<Outcome> to_republish;  // own outcomes saved, perhaps never published
  AgentLogic::Output resumed;
  if (!config.state.empty()) {
    try {
      db = std::make_unique<store::AgentStore>(config.state, scenario, self);
      const auto saved = db->load();
      agent.restore(saved.accepted, saved.learned, resumed);
      for (const auto& l : saved.learned) {
        if (l.own && std::count(saved.unpublished.begin(), saved.unpublished.end(), l.task_id)) {
          to_republish.push_back({l.task_id, self, l.success});
        }
      }
      log->info("resumed from {}: {} assignments, {} outcomes processed, {} tasks in hand", config.state,
                saved.accepted.size(), saved.learned.size(), resumed.to_execute.size());
    } catch (const store::StoreError& e) {
      log->error("{}", e.what());
      return 2;
    }
  }
  auto journal = [&](AgentLogic::Output& o) {
    accepted.insert(accepted.end(), o.accepted.begin(), o.accepted.end());
    learned.insert(learned.end(), o.learned.begin(), o.learned.end());
    o.accepted.clear();
    o.learned.clear();
  };
  // Beliefs and status are published once per batch of inputs, not once per outcome; beliefs as
  // what changed since the previous update, all of them when a reader joined since.
  bool beliefs_dirty = false, status_dirty = false, beliefs_full = false;

  dds::Bus bus(scenario, config.bus(me.id),
               [&](Rejection r, dds::Topic t, const std::string& sender) {
                 loop.post([&, r, t, sender] {
                   agent.count_rejection(r);
                   status_dirty = true;
                   log->warn("dropped a sample on {} from {}: {}", dds::topic_name(t), sender,
                             rejection_key(r));
                 });
               });
  // A reader of our beliefs that joins late (a standby or restarted coordinator, `team status`)
  // missed the deltas so far: the next update carries every belief.
  bus.on_reader_matched(dds::Topic::Beliefs, [&] {
    loop.post([&] { beliefs_full = beliefs_dirty = true; });
  });
  for (auto t : {dds::Topic::Outcomes, dds::Topic::Beliefs, dds::Topic::Preferences,
                 dds::Topic::AgentStatus}) {
    bus.advertise(t);
  }
  if (scenario.team.negotiation.enabled) bus.advertise(dds::Topic::NegotiationReplies);
  auto publish_status = [&] {
    bus.publish(AgentStatus{self, incarnation, agent.load(), agent.executed(), agent.successes(),
                            agent.rejected_total()});
  };

  // Tasks of a person are answered on their own thread so the team never waits on a prompt
  // for anything but that task.
  std::deque<Assignment> to_ask;
  std::mutex ask_mutex;
  std::condition_variable ask_ready;
  std::thread asker;
  std::vector<Outcome> outcomes;  // published together at the end of a burst of inputs
  auto finish = [&](const Assignment& task, bool success) {
    if (!agent.holds(task.task_id)) {
      log->info("task {} was reallocated while in hand; its outcome is not reported", task.task_id);
      return;
    }
    AgentLogic::Output done;
    outcomes.push_back(agent.complete(task.task_id, success, done));
    journal(done);
    for (const auto& p : done.preferences) bus.publish(p);
    beliefs_dirty = beliefs_dirty || done.beliefs_changed;
    status_dirty = true;
    log->debug("task {}: {}", task.task_id, success ? "success" : "failure");
  };
  auto flush = [&] {
    journal(out);
    for (const auto& p : out.preferences) bus.publish(p);
    for (const auto& r : out.replies) {
      bus.publish(r);
      log->debug("negotiation of task {}, round {}: {}", r.task_id, r.round,
                 r.kind == negotiation::ReplyKind::Refuse ? "refuses" : "proposes " + scenario.agents[r.proposal].id);
    }
    beliefs_dirty = beliefs_dirty || out.beliefs_changed;
    for (const auto& o : out.to_republish) {
      log->info("task {}: the coordinator is still waiting for our outcome; published again", o.task_id);
      outcomes.push_back(o);
    }
    for (const auto& task : out.to_execute) {
      if (mode == Mode::Simulated) {
        const double p = scenario.outcome.success_probability(me.capabilities, task.requirements);
        finish(task, outcome_draw(scenario.seed, 0, task.task_id) <= p);
      } else {
        std::lock_guard<std::mutex> lock(ask_mutex);
        to_ask.push_back(task);
        ask_ready.notify_one();
      }
    }
    out.clear();
  };
  auto publish_outcomes = [&] {
    if (db && (!accepted.empty() || !learned.empty())) {
      std::vector<AgentIndex> touched;
      for (const auto& l : learned) touched.push_back(l.assignee);
      db->save(accepted, learned, agent.beliefs().beliefs_of(touched));
      accepted.clear();
      learned.clear();
    }
    if (outcomes.empty()) return;
    bus.publish(outcomes);
    if (db) {
      std::vector<std::uint64_t> ids;
      for (const auto& o : outcomes) ids.push_back(o.task_id);
      db->mark_published(ids);
    }
    outcomes.clear();
  };
  if (mode != Mode::Simulated) {
    asker = std::thread([&] {
      for (;;) {
        Assignment task;
        {
          std::unique_lock<std::mutex> lock(ask_mutex);
          ask_ready.wait(lock, [&] { return !to_ask.empty() || service::stop_requested(); });
          if (service::stop_requested()) return;
          task = to_ask.front();
          to_ask.pop_front();
        }
        const auto success = ask_outcome(task, mode, me.id);
        if (service::stop_requested()) return;
        if (!success) {
          log->warn("no more outcomes on stdin; task {} stays unfinished", task.task_id);
          return;
        }
        loop.post([&, task, s = *success] { finish(task, s); });
      }
    });
  }

  // Inputs the agent's logic refused: well formed, but not acceptable (duplicates, forgeries).
  auto check = [&](std::optional<Rejection> r, const char* what, std::uint64_t task_id) {
    if (!r) return;
    status_dirty = true;
    log->warn("dropped {} of task {}: {}", what, task_id, rejection_key(*r));
  };
  // Arrival of our own assignments (--receipts), from the DDS listener thread: kept in memory,
  // written at exit, nothing on the path itself but a clock read and a push.
  std::mutex receipts_mutex;
  std::vector<std::pair<std::uint64_t, double>> receipts;
  auto receipt = [&](const Assignment& a) {
    if (!receipts_file.empty() && a.assignee == self) {
      const double at = monotonic_seconds();
      std::lock_guard<std::mutex> lock(receipts_mutex);
      receipts.emplace_back(a.task_id, at);
    }
  };
  bus.on_assignment([&](const Assignment& a) {
    receipt(a);
    loop.post([&, a] {
      check(agent.on_assignment(a, out), "assignment", a.task_id);
      flush();
    });
  });
  // Our own decisions, sent to us alone ahead of the broadcast: handled on the DDS thread when
  // the event thread is idle (EventLoop::run_or_post), so a simulated task is done and its
  // outcome sent without waking it.
  try {
    bus.on_direct_assignment(self, [&](const Assignment& a) {
      receipt(a);
      loop.run_or_post([&, a] {
        check(agent.on_direct_assignment(a, out), "direct assignment", a.task_id);
        flush();
      });
    });
  } catch (const std::exception& e) {  // an optimisation: the broadcast carries every decision
    log->warn("direct delivery of decisions is off ({}): with DDS Security, credentials made before "
              "trustalloc/direct_assignments existed lack it; run `trustalloc security init` again",
              e.what());
  }
  // What every task came to, from the coordinator's ledger (TRANSIENT_LOCAL): how this agent
  // learns its peers. One writer, the coordinator, instead of every teammate's outcomes: an
  // agent discovers and matches only the coordinator's endpoints, so a team of N makes O(N)
  // matches, not N² (docs/architecture.md, "Who reads what"). The durable history is also the
  // catch-up of an agent that starts, restarts or was cut off: what it missed arrives at once.
  bus.on_result([&](const TaskResult& r) {
    loop.post([&, r] {
      check(agent.on_result(r, out), "result", r.decision.task_id);
      flush();
    });
  });
  // A coordinator that restarted may have died before it heard our last outcomes: say them again.
  // (What this agent missed meanwhile comes in the new incarnation's results.)
  std::unordered_map<std::string, std::uint64_t> coordinators;  // id → incarnation (event thread)
  bus.on_coordinator_status([&](const CoordinatorStatus& s) {
    loop.post([&, s] {
      // The coordinator missed one of our belief deltas: all of them again.
      if (std::find(s.beliefs_wanted.begin(), s.beliefs_wanted.end(), self) != s.beliefs_wanted.end()) {
        beliefs_full = beliefs_dirty = true;
      }
      auto [it, fresh] = coordinators.emplace(s.coordinator_id, s.incarnation);
      if (fresh || it->second == s.incarnation) return;
      it->second = s.incarnation;
      const auto again = agent.unconfirmed();
      log->info("{} restarted (incarnation {}): {} outcome(s) it has not confirmed are published again",
                s.coordinator_id, s.incarnation, again.size());
      outcomes.insert(outcomes.end(), again.begin(), again.end());
    });
  });
  if (scenario.team.negotiation.enabled) {
    // Rounds come to this agent alone when it is a party (a coordinator whose credentials lack
    // the direct topic broadcasts them instead).
    auto on_call = [&](const negotiation::Call& c) {
      loop.post([&, c] {
        check(agent.on_negotiation_call(c, out), "negotiation call", c.task_id);
        flush();
      });
    };
    bus.on_negotiation_call(on_call);
    try {
      bus.on_direct_call(self, on_call);
    } catch (const std::exception& e) {
      log->warn("negotiation rounds sent to this agent alone are off ({}): with DDS Security, credentials "
                "made before trustalloc/direct_negotiation_calls existed lack it; run `trustalloc security init` again",
                e.what());
    }
  }
  if (scenario.team.protocol == Protocol::Ask) {  // predicted preferences need no announcements
    bus.on_announcement([&](const TaskAnnouncement& a) {
      loop.post([&, a] {
        check(agent.on_announcement(a, out), "announcement", a.task_id);
        flush();
      });
    });
  }

  // Announce ourselves once the coordinator hears our outcomes and beliefs and we hear its
  // decisions and results: an agent needs no other process (a tool's reader may count too; the
  // coordinator's own assembly waits for every agent's beliefs).
  bool introduced = false;
  const double start = monotonic_seconds();
  double last_status = 0, last_waiting = start;
  service::HandshakeWatch handshakes;  // DDS Security: a stalled handshake, while the team assembles
  log->info("{} ({}) on domain {}, {} teammates", me.id, to_string(me.kind), config.domain, n - 1);
  const auto coordinator_matched = [&] {
    return bus.matched_readers(dds::Topic::Outcomes) >= 1 && bus.matched_readers(dds::Topic::Beliefs) >= 1 &&
           bus.matched_writers(dds::Topic::Assignments) >= 1 && bus.matched_writers(dds::Topic::Results) >= 1;
  };
  service::EventLoop::Hooks hooks;
  hooks.tick = [&] {
    const double now = monotonic_seconds();
    if (!introduced) handshakes.check(bus, now, *log);
    if (!introduced && now - last_waiting >= 5.0) {
      last_waiting = now;
      log->info("waiting for the coordinator: outcomes {} and beliefs {} readers, assignments {} and results {} "
                "writers matched",
                bus.matched_readers(dds::Topic::Outcomes), bus.matched_readers(dds::Topic::Beliefs),
                bus.matched_writers(dds::Topic::Assignments), bus.matched_writers(dds::Topic::Results));
    }
    if (!introduced && ((coordinator_matched() && handshakes.settled(bus, now)) || now - start > 30.0)) {
      introduced = true;
      bus.publish(agent.take_belief_update(true));
      beliefs_full = false;
      if (!to_republish.empty() || !resumed.to_execute.empty()) {
        // A restart: what the previous incarnation may not have said, then the tasks it held.
        outcomes.insert(outcomes.end(), to_republish.begin(), to_republish.end());
        to_republish.clear();
        out.to_execute = resumed.to_execute;
        resumed.clear();
        flush();
        publish_outcomes();
      }
    }
    if (now - last_status > 0.5) {  // the status writer's liveliness lease is 2 s: four periods
      last_status = now;
      publish_status();
    }
  };
  hooks.after_jobs = publish_outcomes;  // every task of a burst in one sample
  hooks.coalesced = [&] {
    if (beliefs_dirty && introduced) {
      bus.publish(agent.take_belief_update(beliefs_full));
      beliefs_full = false;
    }
    if (status_dirty) publish_status();
    beliefs_dirty = status_dirty = false;
  };
  hooks.coalesce_gap = std::chrono::microseconds(1000);
  hooks.tick_period = std::chrono::milliseconds(100);  // an idle team of 100 wakes 1,000 times a second
  loop.run(hooks);
  if (asker.joinable()) {
    ask_ready.notify_all();
    asker.detach();  // it may sit in getline; it checks the stop flag before touching anything
  }
  log->info("stopping: {} tasks executed, {} succeeded", agent.executed(), agent.successes());
  service::write_provenance(config, me.id, bus, *log);
  if (!receipts_file.empty()) {
    std::lock_guard<std::mutex> lock(receipts_mutex);
    std::ofstream file(receipts_file);
    for (const auto& [task, at] : receipts) file << task << ' ' << fmt::format("{:.9f}", at) << '\n';
    if (!file) log->error("cannot write the receipts to {}", receipts_file);
  }
  return 0;
}
