// coordinator — runs allocation for a team over DDS: collects every agent's view of each task,
// assigns, keeps the ledger, and writes the run summary. The logic is trustalloc::Coordination
// (libs/core); this file wires it to the bus.
#include "trustalloc/core/coordination.hpp"
#include "trustalloc/core/team_simulation.hpp"
#include "trustalloc/report/negotiation_report.hpp"
#include "trustalloc/report/team_summary.hpp"
#include "trustalloc/service/handshake_watch.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"
#include "trustalloc/store/ledger_store.hpp"

#include <filesystem>
#include <fstream>
#include <tuple>

using namespace trustalloc;
using service::monotonic_seconds;

namespace {
// A standby takes over this long after it saw the primary's liveliness expire. The agents'
// readers release the primary's (EXCLUSIVE) instances when the same 1 s lease runs out for them,
// which happens at about the same moment but not at exactly the same one; a sample the standby
// publishes before an agent has let go of the primary is dropped by that agent.
constexpr double kTakeOverMargin = 0.3;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coordinator: allocates a team's tasks by trust over DDS and keeps the ledger"};
  service::ConfigFlags flags(app);
  flags.add_summary_flag(app);
  flags.add_state_flag(app);
  double assemble_timeout = 30.0;
  app.add_option("--assemble-timeout", assemble_timeout,
                 "Seconds to wait for every agent before deciding anyway")
      ->capture_default_str();
  bool stay = false;
  app.add_flag("--stay", stay, "Keep running after the scenario's tasks are done");
  bool standby = false;
  app.add_flag("--standby", standby,
               "Hot standby: keep the ledger from the traffic and the primary's decisions, publish "
               "nothing, take over when the primary's liveliness is lost");
  auto log = service::make_logger("coordinator");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  service::install_stop_handlers();

  const std::size_t n = scenario.agents.size();
  service::EventLoop loop;
  // The ledger on disk (--state): saved after every burst, before what it decided is published.
  // A coordinator that finds one resumes from it: as a standby (it follows the traffic, sends
  // nothing) until the team is there, then it takes over from itself.
  std::unique_ptr<store::LedgerStore> db;
  std::vector<LedgerRecord> saved;
  if (!config.state.empty()) {
    try {
      db = std::make_unique<store::LedgerStore>(config.state, scenario);
      saved = db->load();
    } catch (const store::StoreError& e) {
      log->error("{}", e.what());
      return 2;
    }
  }
  const bool resuming = !standby && !saved.empty();
  Coordination coordination(scenario, standby || resuming ? Coordination::Role::Standby : Coordination::Role::Active);
  if (!saved.empty()) {
    Coordination::Output none;  // a standby's restore publishes nothing
    coordination.restore(saved, service::monotonic_seconds(), none);
    log->info("resumed from {}: {} tasks, {} final", config.state, saved.size(), coordination.counters().tasks_completed);
  }
  const std::string self_id = standby ? "coordinator-standby" : "coordinator";
  Coordination::Output out;
  std::vector<report::AgentReport> reports(n);
  std::vector<bool> heard(n, false);
  std::vector<TaskRequest> early;
  std::unordered_map<std::string, AgentIndex> status_writers;
  bool started = standby;  // a standby decides nothing: it records tasks as they come
  const double start = monotonic_seconds();
  // Failover (standby only): when the primary was lost, when this one took over.
  std::optional<double> primary_lost_at, took_over_at;
  const std::uint64_t incarnation = static_cast<std::uint64_t>(start * 1e6);

  dds::BusOptions bus_options = config.bus(self_id);
  // Readers of the coordinator's topics take the strongest live writer (EXCLUSIVE ownership).
  bus_options.ownership_strength = standby ? 10 : 20;
  dds::Bus bus(scenario, bus_options,
               [&](Rejection r, dds::Topic t, const std::string& sender) {
                 loop.post([&, r, t, sender] {
                   coordination.count_rejection(r);
                   if (t == dds::Topic::NegotiationReplies) {
                     coordination.on_negotiation_malformed(
                         std::string("a reply dropped by validation (") + rejection_key(r) + ") from " + sender,
                         monotonic_seconds());
                   }
                   log->warn("dropped a sample on {} from {}: {}", dds::topic_name(t), sender,
                             rejection_key(r));
                 });
               });
  std::vector<std::string> ids;
  for (const auto& a : scenario.agents) ids.push_back(a.id);
  bool direct = false;  // decisions also sent to their assignee alone (set once advertised)
  bool direct_calls = false;  // negotiation rounds sent to each party alone (set once advertised)
  auto flush = [&] {
    const auto changed = coordination.take_changed();
    if (db) db->save(coordination.records(changed));
    for (const auto& a : out.announcements) bus.publish(a);
    // A round goes to its parties only: the agents counted as agreeing hear nothing of it.
    for (const auto& c : out.calls) {
      if (!direct_calls) {
        bus.publish(c);
        continue;
      }
      for (AgentIndex party : c.parties) bus.publish_direct(party, c);
    }
    for (const auto& t : out.transcripts) {
      bus.publish(t);
      log->info("task {} negotiated: {} after {} round{}", t.task_id,
                t.result->agreed ? "agreed on " + ids[t.result->assignee]
                                 : "fallback to " + ids[t.result->assignee] + " (" + t.result->reason + ")",
                t.result->rounds, t.result->rounds == 1 ? "" : "s");
      log->debug("transcript of task {}:\n{}", t.task_id, report::transcript_text(t, ids));
    }
    // Every decision goes to the whole team on the broadcast, one sample for a burst. A lone
    // decision (the coordinator was idle: latency, not throughput, is what counts) first goes
    // to its assignee alone, which then hears it after one send instead of behind every
    // teammate's copy (docs/architecture.md, "Direct delivery").
    if (direct && out.assignments.size() == 1) bus.publish_direct(out.assignments.front().assignee, out.assignments);
    if (!out.assignments.empty()) bus.publish(out.assignments);
    for (const auto& r : out.results) bus.publish(r);
    for (const auto& a : out.assignments) {
      log->debug("task {} → {}{} (published at {:.6f})", a.task_id, scenario.agents[a.assignee].id,
                 a.agreed ? "" : " (disagreement, settled by the rule)", monotonic_seconds());
    }
    out.clear();
  };
  // Rejections found by the ledger: the message was well formed but not acceptable.
  auto check = [&](std::optional<Rejection> r, const char* what, std::uint64_t id) {
    if (r) log->warn("dropped {} for task {}: {}", what, id, rejection_key(*r));
  };
  for (auto t : {dds::Topic::Assignments, dds::Topic::CoordinatorStatus, dds::Topic::Results}) bus.advertise(t);
  // Only the ask protocol announces tasks; a writer nobody needs still asserts its liveliness to
  // every agent four times a second.
  if (scenario.team.protocol == Protocol::Ask) bus.advertise(dds::Topic::Announcements);
  // Direct delivery is an optimisation: without it (credentials whose permissions predate the
  // topic) the team runs on the broadcast alone.
  try {
    bus.advertise(dds::Topic::DirectAssignments);
    direct = true;
  } catch (const std::exception& e) {
    log->warn("direct delivery of decisions is off ({}); decisions go on the broadcast only. With DDS "
              "Security, credentials made before trustalloc/direct_assignments existed lack it: run "
              "`trustalloc security init` again",
              e.what());
  }
  if (scenario.team.negotiation.enabled) {
    try {
      bus.advertise(dds::Topic::DirectCalls);
      direct_calls = true;
    } catch (const std::exception& e) {  // as for direct delivery: the broadcast does it all
      log->warn("negotiation rounds go to every agent, not only the parties ({}). With DDS Security, "
                "credentials made before trustalloc/direct_negotiation_calls existed lack it: run "
                "`trustalloc security init` again",
                e.what());
      bus.advertise(dds::Topic::NegotiationCalls);
    }
    bus.advertise(dds::Topic::NegotiationTranscripts);
    bus.on_negotiation_reply([&](const negotiation::Reply& r) {
      loop.post([&, r] {
        check(coordination.on_negotiation_reply(r, monotonic_seconds(), out), "a negotiation reply", r.task_id);
      });
    });
  }
  // A task request is decided on the DDS thread that delivered it when the event thread is idle
  // (EventLoop::run_or_post): the decision goes out without waking another thread.
  bus.on_task_request([&](const TaskRequest& t) {
    const double heard_at = monotonic_seconds();
    loop.run_or_post([&, t, heard_at] {
      log->debug("task {} heard at {:.6f}, handled at {:.6f}", t.task_id, heard_at, monotonic_seconds());
      if (!started) {
        early.push_back(t);
        return;
      }
      check(coordination.on_task(t, monotonic_seconds(), out), "a task request", t.task_id);
    });
  });
  bus.on_beliefs([&](const BeliefUpdate& s) {
    loop.post([&, s] {
      heard[s.agent] = true;
      if (auto r = coordination.on_beliefs(s, monotonic_seconds(), out)) {
        log->warn("dropped beliefs of {} at version {}: {}", scenario.agents[s.agent].id, s.version,
                  rejection_key(*r));
      }
    });
  });
  bus.on_preference([&](const Preference& p) {
    loop.post([&, p] {
      check(coordination.on_preference(p, monotonic_seconds(), out), "a preference", p.task_id);
    });
  });
  bus.on_outcome([&](const Outcome& o) {
    loop.post([&, o] {
      check(coordination.on_outcome(o, monotonic_seconds(), out), "an outcome", o.task_id);
    });
  });
  bus.on_agent_status([&](const AgentStatus& s) {
    loop.post([&, s] {
      reports[s.agent].status = s;
      const bool was_lost = coordination.lost(s.agent);
      coordination.on_agent_status(s, monotonic_seconds(), out);
      if (was_lost && !coordination.lost(s.agent)) log->info("{} is back (incarnation {})", scenario.agents[s.agent].id, s.incarnation);
    });
  });
  if (standby) {
    bus.on_assignment([&](const Assignment& a) {
      loop.post([&, a] {
        if (coordination.role() != Coordination::Role::Standby) return;  // ours now
        check(coordination.on_decision(a, monotonic_seconds()), "a decision of the primary", a.task_id);
      });
    });
    bus.on_result([&](const TaskResult& r) {
      loop.post([&, r] {
        if (coordination.role() != Coordination::Role::Standby) return;
        check(coordination.on_result(r, monotonic_seconds()), "a result of the primary", r.decision.task_id);
      });
    });
    bus.on_coordinator_status([&](const CoordinatorStatus& s) {
      if (!s.finished) return;
      loop.post([&] {
        if (coordination.role() != Coordination::Role::Standby) return;
        log->info("the primary coordinator finished the run; the standby stops");
        service::request_stop();
      });
    });
    bus.on_coordinator_lost([&](const std::string& writer) {
      loop.post([&, writer] {
        if (coordination.role() != Coordination::Role::Standby || primary_lost_at) return;
        primary_lost_at = monotonic_seconds();
        log->warn("the primary coordinator's liveliness expired (writer {}); taking over in {:.2f} s",
                  writer, kTakeOverMargin);
      });
    });
  }
  bus.on_agent_lost([&](const std::string& writer, std::optional<AgentIndex> agent) {
    loop.post([&, writer, agent] {
      if (!agent) {
        log->warn("a writer's liveliness expired ({}), not an agent this coordinator had heard", writer);
        return;
      }
      reports[*agent].lost = true;
      log->warn("{} lost (liveliness expired, writer {}); its tasks are reallocated in {:.1f} s unless it returns",
                scenario.agents[*agent].id, writer, scenario.team.reallocation_grace);
      coordination.on_agent_lost(*agent, monotonic_seconds(), out);
    });
  });

  const auto expected = static_cast<std::uint64_t>(scenario.tasks_per_run);
  double last_status = 0, finished_at = 0, last_assert = 0, last_waiting = start;
  bool summary_written = false;
  std::tuple<std::uint64_t, std::uint64_t, bool, std::vector<AgentIndex>> last_progress;
  auto publish_status = [&](bool finished) {
    const auto& c = coordination.counters();
    std::uint64_t rejected = 0;
    for (auto r : c.rejected) rejected += r;
    bus.publish(CoordinatorStatus{self_id, incarnation, c.tasks_published, c.tasks_completed,
                                  coordination.unfinished(), rejected, finished, coordination.beliefs_wanted()});
  };
  log->info("coordinating {} agents on domain {}, {} tasks expected", n, config.domain, expected);

  service::HandshakeWatch handshakes;
  service::EventLoop::Hooks hooks;
  hooks.tick_period = std::chrono::milliseconds(20);
  hooks.after_jobs = flush;  // every decision of a burst of inputs in one sample
  hooks.tick = [&] {
    const double now = monotonic_seconds();
    if (now - last_assert >= 0.25) {  // the coordinator's writers have a 1 s liveliness lease
      last_assert = now;
      bus.assert_liveliness();
    }
    // DDS Security: a stalled handshake, while the team assembles. The task requests heard so
    // far come again from the task source's durable history: dropped here, not counted twice.
    if (!started && now - start < assemble_timeout && handshakes.check(bus, now, *log)) early.clear();
    if (resuming && !started && coordination.role() == Coordination::Role::Standby) {
      const bool all_heard = std::all_of(heard.begin(), heard.end(), [](bool h) { return h; });
      if ((all_heard && bus.matched_readers(dds::Topic::Assignments) >= static_cast<int>(n)) ||
          now - start > assemble_timeout) {
        coordination.take_over(now, out);
        log->info("team assembled in {:.2f} s; resumed as the active coordinator: {} tasks unfinished, "
                  "{} decisions in force published again", now - start, coordination.unfinished(), out.assignments.size());
        started = true;
        for (const auto& t : early) check(coordination.on_task(t, now, out), "a task request", t.task_id);
        early.clear();
        flush();
      }
      return;
    }
    if (coordination.role() == Coordination::Role::Standby) {
      if (primary_lost_at && now - *primary_lost_at >= kTakeOverMargin) {
        took_over_at = now;
        coordination.take_over(now, out);
        log->warn("took over as the active coordinator {:.3f} s after the primary was lost: {} tasks "
                  "unfinished, {} decisions in force published again",
                  now - *primary_lost_at, coordination.unfinished(), out.assignments.size());
        flush();
      }
      return;  // a standby publishes nothing, not even its status
    }
    if (!started) {
      const bool all_heard = std::all_of(heard.begin(), heard.end(), [](bool h) { return h; });
      const int readers = bus.matched_readers(dds::Topic::Assignments);
      // Every agent's reader, and the handshakes settled: a tool's or a rogue's reader counts too.
      const bool matched = readers >= static_cast<int>(n) && handshakes.settled(bus, now);
      if (now - last_waiting >= 5.0) {  // who is missing, while the team assembles
        last_waiting = now;
        std::string missing;
        for (std::size_t a = 0; a < n; ++a) missing += heard[a] ? "" : " " + scenario.agents[a].id;
        log->info("assembling: beliefs heard from {} of {} agents{}{}, {} of {} assignment readers matched",
                  std::count(heard.begin(), heard.end(), true), n, missing.empty() ? "" : " (missing:",
                  missing.empty() ? "" : missing + ")", readers, n);
      }
      if ((all_heard && matched) || now - start > assemble_timeout) {
        started = true;
        if (!(all_heard && matched)) log->warn("starting without the whole team");
        log->info("team assembled in {:.2f} s", now - start);
        for (const auto& t : early) check(coordination.on_task(t, now, out), "a task request", t.task_id);
        early.clear();
      }
    }
    coordination.on_tick(now, out);
    flush();
    const bool done = coordination.counters().tasks_completed >= expected;
    if (done && finished_at == 0) finished_at = now;
    // Give the agents a moment to report their last beliefs and status before summarising.
    std::uint64_t executed = 0;
    for (const auto& r : reports) executed += r.status ? r.status->executed : 0;
    const bool settled =
        done && executed >= expected &&
        std::all_of(coordination.beliefs().begin(), coordination.beliefs().end(),
                    [&](const BeliefSnapshot& b) { return b.version >= expected; });
    if (done && !summary_written && (settled || now - finished_at > 2.0)) {
      summary_written = true;
      // The same seed with the coordinator deciding alone, for comparison: in memory, in a blink.
      std::optional<report::Baseline> baseline;
      if (scenario.team.negotiation.enabled) {
        Scenario alone = scenario;
        alone.team.negotiation.enabled = false;
        TeamSimulation team(alone, alone.seed);
        team.run();
        baseline = report::Baseline{"the same seed, negotiation off (the coordinator decides by the fallback rule)",
                                    team_total_reward(alone, team.coordinator),
                                    team.coordinator.counters().successes};
      }
      auto summary =
          report::team_summary_json(scenario, coordination, reports, finished_at - start, baseline, start);
      if (took_over_at) {
        summary["failover"] = {{"primary_lost_at_s", *primary_lost_at - start},
                               {"took_over_at_s", *took_over_at - start},
                               {"took_over_after_s", *took_over_at - *primary_lost_at}};
      }
      if (!config.summary.empty()) {
        const std::string tmp = config.summary + ".tmp";
        std::ofstream(tmp) << summary.dump(2) << "\n";
        std::filesystem::rename(tmp, config.summary);
        log->info("summary written to {}", config.summary);
      }
      log->info("{} tasks completed, {} lost", coordination.counters().tasks_completed,
                coordination.unfinished());
      publish_status(true);
      if (!stay) service::request_stop();
    }
    // Progress as it changes (at most every 0.2 s), and every second whatever happens: every
    // agent and tool reads it.
    if (now - last_status > 0.2) {
      const auto& c = coordination.counters();
      const auto progress = std::make_tuple(c.tasks_published, c.tasks_completed, summary_written,
                                            coordination.beliefs_wanted());
      if (progress != last_progress || now - last_status > 1.0) {
        last_status = now;
        last_progress = progress;
        publish_status(summary_written);
      }
    }
  };
  loop.run(hooks);
  log->info("stopping");
  service::write_provenance(config, self_id, bus, *log);
  return 0;
}
