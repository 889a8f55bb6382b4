#include "trustalloc/node/coordinator_node.hpp"

#include "trustalloc/core/limits.hpp"
#include "trustalloc/core/team_simulation.hpp"
#include "trustalloc/report/negotiation_report.hpp"
#include "trustalloc/store/ledger_store.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

namespace trustalloc::node {

namespace {

std::unique_ptr<store::LedgerStore> open_ledger(const std::string& path, const Scenario& scenario) {
  return path.empty() ? nullptr : std::make_unique<store::LedgerStore>(path, scenario);
}

}  // namespace

CoordinatorNode::CoordinatorNode(const Scenario& scenario, CoordinatorPort& port,
                                 spdlog::logger& log, CoordinatorOptions options, double now)
    : scenario_(scenario),
      port_(port),
      log_(log),
      options_(std::move(options)),
      db_(open_ledger(options_.state, scenario)),
      saved_(db_ ? db_->load() : std::vector<LedgerRecord>{}),
      // A coordinator that finds a ledger resumes from it: as a standby (it follows the traffic,
      // sends nothing) until the team is there, then it takes over from itself.
      resuming_(!options_.standby && !saved_.empty()),
      coordination_(scenario, options_.standby || resuming_ ? Coordination::Role::Standby
                                                            : Coordination::Role::Active),
      reports_(scenario.agents.size()),
      heard_(scenario.agents.size(), false),
      started_(options_.standby),  // a standby decides nothing: it records tasks as they come
      start_(now),
      last_waiting_(now),
      results_pacing_(pipelined_pacing(scenario, options_.results_period)) {
  if (options_.virtual_time) coordination_.run_in_virtual_time();
  if (!saved_.empty()) {
    Coordination::Output none;  // a standby's restore publishes nothing
    coordination_.restore(saved_, now, none);
    log_.info("resumed from {}: {} tasks, {} final", options_.state, saved_.size(),
              coordination_.counters().tasks_completed);
    saved_.clear();
  }
}

CoordinatorNode::~CoordinatorNode() = default;

void CoordinatorNode::check(std::optional<Rejection> r, const char* what, std::uint64_t id) {
  if (r) log_.warn("dropped {} for task {}: {}", what, id, rejection_key(*r));
}

void CoordinatorNode::on_task(const TaskRequest& t, double now) {
  if (!started_) {
    early_.push_back(t);
    return;
  }
  check(coordination_.on_task(t, now, out_), "a task request", t.task_id);
}

void CoordinatorNode::on_beliefs(const BeliefUpdate& b, double now) {
  if (b.agent < heard_.size()) heard_[b.agent] = true;
  if (auto r = coordination_.on_beliefs(b, now, out_)) {
    log_.warn("dropped beliefs of {} at version {}: {}", scenario_.agents[b.agent].id, b.version,
              rejection_key(*r));
  }
}

void CoordinatorNode::on_preference(const Preference& p, double now) {
  check(coordination_.on_preference(p, now, out_), "a preference", p.task_id);
}

void CoordinatorNode::on_outcome(const Outcome& o, double now) {
  check(coordination_.on_outcome(o, now, out_), "an outcome", o.task_id);
}

void CoordinatorNode::on_reply(const negotiation::Reply& r, double now) {
  check(coordination_.on_negotiation_reply(r, now, out_), "a negotiation reply", r.task_id);
}

void CoordinatorNode::on_agent_status(const AgentStatus& s, double now) {
  if (s.agent >= reports_.size()) return;
  reports_[s.agent].status = s;
  const bool was_lost = coordination_.lost(s.agent);
  coordination_.on_agent_status(s, now, out_);
  if (was_lost && !coordination_.lost(s.agent)) {
    log_.info("{} is back (incarnation {})", scenario_.agents[s.agent].id, s.incarnation);
  }
}

void CoordinatorNode::on_agent_back(std::optional<AgentIndex> agent, double now) {
  if (!agent || *agent >= reports_.size()) return;  // a writer not yet heard: nobody lost
  if (coordination_.on_agent_back(*agent, now, out_))
    log_.info("{} is back (its liveliness renewed)", scenario_.agents[*agent].id);
}

void CoordinatorNode::on_agent_lost(const std::string& writer, std::optional<AgentIndex> agent,
                                    double now) {
  if (!agent || *agent >= reports_.size()) {
    log_.warn("a writer's liveliness expired ({}), not an agent this coordinator had heard",
              writer);
    return;
  }
  reports_[*agent].lost = true;
  log_.warn(
      "{} lost (liveliness expired, writer {}); its tasks are reallocated in {:.1f} s unless it "
      "returns",
      scenario_.agents[*agent].id, writer, scenario_.team.reallocation_grace);
  coordination_.on_agent_lost(*agent, now, out_);
}

void CoordinatorNode::on_decision(const Assignment& a, double now) {
  if (coordination_.role() != Coordination::Role::Standby) return;  // ours now
  check(coordination_.on_decision(a, now), "a decision of the primary", a.task_id);
}

void CoordinatorNode::on_result(const TaskResult& r, double now) {
  if (coordination_.role() != Coordination::Role::Standby) return;
  check(coordination_.on_result(r, now), "a result of the primary", r.decision.task_id);
}

void CoordinatorNode::on_primary_status(const CoordinatorStatus& s) {
  if (!s.finished || coordination_.role() != Coordination::Role::Standby) return;
  log_.info("the primary coordinator finished the run; the standby stops");
  if (options_.stop) options_.stop();
}

void CoordinatorNode::on_primary_lost(const std::string& writer, double now) {
  if (coordination_.role() != Coordination::Role::Standby || primary_lost_at_) return;
  primary_lost_at_ = now;
  log_.warn("the primary coordinator's liveliness expired (writer {}); taking over in {:.2f} s",
            writer, options_.take_over_margin * options_.liveliness_scale);
}

void CoordinatorNode::on_rejected(Rejection r, const std::string& topic, const std::string& sender,
                                  bool negotiation_reply, double now) {
  coordination_.count_rejection(r);
  if (negotiation_reply) {
    coordination_.on_negotiation_malformed(
        std::string("a reply dropped by validation (") + rejection_key(r) + ") from " + sender,
        now);
  }
  log_.warn("dropped a sample on {} from {}: {}", topic, sender, rejection_key(r));
}

void CoordinatorNode::after_inputs(double now) {
  // Saved first: a coordinator killed after the publish restarts with what it told the team.
  const auto changed = coordination_.take_changed();
  if (db_) db_->save(coordination_.records(changed));
  // An open-ended team's older final tasks leave memory, saved (when there is a ledger) first.
  if (scenario_.open_ended()) coordination_.forget_finished(kOpenEndedKeptTasks);
  for (const auto& a : out_.announcements) port_.publish(a);
  for (const auto& c : out_.calls) port_.publish(c);
  for (const auto& t : out_.transcripts) {
    port_.publish(t);
    const std::string& to = scenario_.agents[t.result->assignee].id;
    log_.info(
        "task {} negotiated: {} after {} round{}", t.task_id,
        t.result->agreed ? "agreed on " + to : "fallback to " + to + " (" + t.result->reason + ")",
        t.result->rounds, t.result->rounds == 1 ? "" : "s");
    if (log_.should_log(spdlog::level::debug)) {
      std::vector<std::string> ids;
      for (const auto& a : scenario_.agents) ids.push_back(a.id);
      log_.debug("transcript of task {}:\n{}", t.task_id, report::transcript_text(t, ids));
    }
  }
  if (!out_.assignments.empty())
    port_.publish(out_.assignments);  // every decision of a burst in one sample
  held_results_.insert(held_results_.end(), out_.results.begin(), out_.results.end());
  publish_results(now, false);
  for (AgentIndex a : out_.diverged) {
    log_.warn(
        "{}'s published beliefs differ from what the ledger's results teach: its own beliefs "
        "from now on, and every decision waits for them",
        scenario_.agents[a].id);
  }
  // Virtual time: the clock moved (a task waits for the agents' work up to its arrival), after
  // the decisions it names in latest_given().
  if (coordination_.virtual_time() && coordination_.clock() != published_clock_ &&
      coordination_.role() == Coordination::Role::Active && started_) {
    publish_status(summary_written_);
  }
  for (const auto& a : out_.assignments) {
    log_.debug("task {} → {}{}", a.task_id, scenario_.agents[a.assignee].id,
               a.agreed ? "" : " (disagreement, settled by the rule)");
  }
  out_.clear();
}

bool CoordinatorNode::all_heard() const {
  return std::all_of(heard_.begin(), heard_.end(), [](bool h) { return h; });
}

void CoordinatorNode::start_deciding(double now) {
  started_ = true;
  port_.publish_team(options_.id);  // what a client needs to know of the team
  for (const auto& t : early_)
    check(coordination_.on_task(t, now, out_), "a task request", t.task_id);
  early_.clear();
}

void CoordinatorNode::assemble(double now) {
  const std::size_t n = scenario_.agents.size();
  const int readers = port_.decision_readers();
  // Every agent's reader, and the handshakes settled: a tool's or a rogue's reader counts too.
  const bool matched = readers >= static_cast<int>(n) && port_.handshakes_settled(now);
  if (now - last_waiting_ >= 5.0) {  // who is missing, while the team assembles
    last_waiting_ = now;
    std::string missing;
    for (std::size_t a = 0; a < n; ++a) missing += heard_[a] ? "" : " " + scenario_.agents[a].id;
    log_.info(
        "assembling: beliefs heard from {} of {} agents{}{}, {} of {} assignment readers matched",
        std::count(heard_.begin(), heard_.end(), true), n,
        missing.empty() ? "" : " (missing:", missing.empty() ? "" : missing + ")", readers, n);
  }
  if ((all_heard() && matched) || now - start_ > options_.assemble_timeout) {
    if (!(all_heard() && matched)) log_.warn("starting without the whole team");
    log_.info("team assembled in {:.2f} s", now - start_);
    start_deciding(now);
  }
}

void CoordinatorNode::tick(double now) {
  // The coordinator's writers have a 1 s liveliness lease (times the scale), renewed three times
  // a lease: a renewal may come two thirds of a lease late.
  if (now - last_assert_ >= options_.liveliness_scale / 3.0) {
    last_assert_ = now;
    port_.assert_liveliness();
  }
  // The task requests heard so far come again from the task source's durable history after a
  // rejoin: dropped here, not counted twice.
  if (!started_ && now - start_ < options_.assemble_timeout && port_.check_handshakes(now))
    early_.clear();
  if (coordination_.role() == Coordination::Role::Standby) {
    if (resuming_ && !started_) {
      if ((all_heard() && port_.decision_readers() >= static_cast<int>(scenario_.agents.size())) ||
          now - start_ > options_.assemble_timeout) {
        coordination_.take_over(now, out_);
        log_.info(
            "team assembled in {:.2f} s; resumed as the active coordinator: {} tasks unfinished, "
            "{} decisions in force published again",
            now - start_, coordination_.unfinished(), out_.assignments.size());
        start_deciding(now);
        after_inputs(now);
      }
    } else if (primary_lost_at_ &&
               now - *primary_lost_at_ >= options_.take_over_margin * options_.liveliness_scale) {
      took_over_at_ = now;
      coordination_.take_over(now, out_);
      port_.publish_team(options_.id);
      log_.warn(
          "took over as the active coordinator {:.3f} s after the primary was lost: {} tasks "
          "unfinished, {} decisions in force published again",
          now - *primary_lost_at_, coordination_.unfinished(), out_.assignments.size());
      after_inputs(now);
    }
    return;  // a standby publishes nothing, not even its status
  }
  if (!started_) assemble(now);
  coordination_.on_tick(now, out_);
  after_inputs(now);
  maybe_summarise(now);
  maybe_publish_status(now);
}

// A burst's results in one sample; a pipelined team's wait (results_pacing_) so that a sample
// carries several: every agent reads them. Held ones go by the tick at the latest.
void CoordinatorNode::publish_results(double now, bool force) {
  if (held_results_.empty() || !(force || results_pacing_.due(now, held_results_.size()))) return;
  port_.publish(held_results_);
  held_results_.clear();
  results_pacing_.sent(now);
}

double CoordinatorNode::next_results_in(double now) const {
  return held_results_.empty() ? std::numeric_limits<double>::infinity()
                               : results_pacing_.next_in(now);
}

bool CoordinatorNode::timing() const {
  return !started_ || coordination_.unfinished() > 0 ||
         coordination_.role() == Coordination::Role::Standby;
}

void CoordinatorNode::maybe_summarise(double now) {
  if (scenario_.open_ended()) return;  // summarised when it stops (stop())
  const auto expected = static_cast<std::uint64_t>(scenario_.tasks_per_run);
  const bool done = coordination_.counters().tasks_completed >= expected;
  if (done && finished_at_ == 0) finished_at_ = now;
  if (!done || summary_written_) return;
  publish_results(now, true);  // the last ones are every agent's before its last beliefs
  // Give the agents a moment to report their last beliefs and status before summarising.
  std::uint64_t executed = coordination_.counters().missed;  // (a missed task is never executed)
  for (const auto& r : reports_) executed += r.status ? r.status->executed : 0;
  const bool settled = executed >= expected &&
                       std::all_of(coordination_.beliefs().begin(), coordination_.beliefs().end(),
                                   [&](const BeliefSnapshot& b) { return b.version >= expected; });
  if (!settled && now - finished_at_ <= 2.0) return;
  write_summary();
  log_.info("{} tasks completed, {} lost", coordination_.counters().tasks_completed,
            coordination_.unfinished());
  publish_status(true);
  if (!options_.stay && options_.stop) options_.stop();
}

void CoordinatorNode::write_summary() {
  summary_written_ = true;
  if (options_.summary.empty()) return;
  const std::string tmp = options_.summary + ".tmp";
  std::ofstream(tmp) << report::to_json(summary()).dump(2) << "\n";
  std::filesystem::rename(tmp, options_.summary);
  log_.info("summary written to {}", options_.summary);
}

void CoordinatorNode::stop(double now) {
  if (!scenario_.open_ended() || summary_written_ ||
      coordination_.role() != Coordination::Role::Active || !started_)
    return;
  publish_results(now, true);  // what it decided last, before it goes
  finished_at_ = now;
  write_summary();
  log_.info(
      "stopped: {} tasks completed, {} in flight (in the ledger: a coordinator started from it "
      "resumes them)",
      coordination_.counters().tasks_completed, coordination_.unfinished());
  publish_status(false);  // its last progress; a standby takes over when its liveliness ends
}

report::TeamSummary CoordinatorNode::summary() const {
  // The same seed with the coordinator deciding alone, for comparison: in memory, in a blink.
  std::optional<report::Baseline> baseline;
  if (scenario_.team.negotiation.enabled && !scenario_.open_ended()) {
    Scenario alone = scenario_;
    alone.team.negotiation.enabled = false;
    TeamSimulation team(alone, alone.seed);
    team.run();
    baseline = report::Baseline{
        "the same seed, negotiation off (the coordinator decides by the fallback rule)",
        team_total_reward(alone, team.coordinator), team.coordinator.counters().successes};
  }
  auto s = report::make_team_summary(scenario_, coordination_, reports_, finished_at_ - start_,
                                     baseline, start_);
  if (took_over_at_) {
    s.failover = report::FailoverSummary{*primary_lost_at_ - start_, *took_over_at_ - start_,
                                         *took_over_at_ - *primary_lost_at_};
  }
  return s;
}

std::vector<AgentIndex> CoordinatorNode::beliefs_wanted() const {
  // A gap in an agent's deltas, or no word from it at all: its introduction can be lost when the
  // agent wrote it before our reader had matched its writer (a VOLATILE reader drops what came
  // before), and it sends everything again when it hears its name.
  std::vector<AgentIndex> wanted = coordination_.beliefs_wanted();
  for (AgentIndex a = 0; a < heard_.size(); ++a) {
    if (!heard_[a] && std::find(wanted.begin(), wanted.end(), a) == wanted.end())
      wanted.push_back(a);
  }
  std::sort(wanted.begin(), wanted.end());
  return wanted;
}

void CoordinatorNode::publish_status(bool finished) {
  const auto& c = coordination_.counters();
  std::uint64_t rejected = 0;
  for (auto r : c.rejected) rejected += r;
  CoordinatorStatus s;
  s.coordinator_id = options_.id;
  s.incarnation = options_.incarnation;
  s.tasks_published = c.tasks_published;
  s.tasks_completed = c.tasks_completed;
  s.tasks_pending = coordination_.unfinished();
  s.rejected = rejected;
  s.finished = finished;
  s.beliefs_wanted = beliefs_wanted();
  s.beliefs_awaited = coordination_.beliefs_awaited();
  if (coordination_.virtual_time()) {
    s.clock = published_clock_ = coordination_.clock();
    s.latest_task = coordination_.latest_given();
  }
  port_.publish(s);
}

void CoordinatorNode::maybe_publish_status(double now) {
  // Progress as it changes (at most every 0.2 s). Unchanged, it goes out again every second
  // (times the liveliness scale) only while it asks agents for their beliefs: the request is
  // repeated until they answer (an agent's answer can be lost to a reader not matched yet).
  // Otherwise the readers hold it already (TRANSIENT_LOCAL) and the tick's assertion keeps its
  // lease: each sample costs an acknowledgement from every agent and tool.
  if (now - last_status_ <= 0.2) return;
  const auto& c = coordination_.counters();
  const auto progress = std::make_tuple(c.tasks_published, c.tasks_completed, summary_written_,
                                        beliefs_wanted(), coordination_.beliefs_awaited());
  const bool asking = !std::get<3>(progress).empty();
  if (progress != last_progress_ || (asking && now - last_status_ > options_.liveliness_scale)) {
    last_status_ = now;
    last_progress_ = progress;
    publish_status(summary_written_);
  }
}

}  // namespace trustalloc::node
