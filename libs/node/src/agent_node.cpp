#include "trustalloc/node/agent_node.hpp"

#include "trustalloc/core/belief_replica.hpp"
#include "trustalloc/core/shift_simulation.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/store/agent_store.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace trustalloc::node {
namespace {

// When a belief delta goes out: with a replicating coordinator at most every belief_period (no
// decision waits for it; it is checked against the replica); in a pipelined team held a few ms
// or a few outcomes (pipelined_pacing); otherwise at once. Pacing needs the clock.
Pacing belief_pacing(const Scenario& scenario, const AgentOptions& options) {
  if (!options.clock) return {};
  if (replicates_beliefs(scenario)) {
    Pacing p;
    p.period = std::max(0.0, options.belief_period);
    return p;
  }
  return pipelined_pacing(scenario, options.pipelined_belief_period);
}

}  // namespace

AgentNode::AgentNode(const Scenario& scenario, AgentIndex self, std::uint64_t incarnation,
                     AgentPort& port, spdlog::logger& log, AgentOptions options)
    : scenario_(scenario),
      self_(self),
      incarnation_(incarnation),
      port_(port),
      log_(log),
      options_(std::move(options)),
      agent_(scenario, self),
      belief_pacing_(belief_pacing(scenario, options_)),
      outcome_pacing_(options_.clock ? pipelined_pacing(scenario, options_.pipelined_outcome_period)
                                     : Pacing{}) {
  if (scenario.time && options_.execute && (options_.time_scale <= 0 || !options_.clock)) {
    throw std::invalid_argument(
        "a person in the loop over a shift works in scaled real time: give the agent a time "
        "scale");
  }
  virtual_time_ = scenario.time && !options_.execute && options_.time_scale <= 0;
  if (scenario.time && options_.execute && scenario.agents[self].kind == AgentKind::Human) {
    observed_.emplace(scenario, self, shift_filter_seed(scenario.seed, 0, self));
  } else if (scenario.time && !options_.execute) {
    work_.emplace(scenario, self, draw_shift_inputs(scenario, 0, scenario.seed).people.at(self),
                  CapacityFilter::Mode::Person, shift_filter_seed(scenario.seed, 0, self),
                  shift_report_seed(scenario.seed, 0, self));
  }
  if (options_.state.empty()) return;
  db_ = std::make_unique<store::AgentStore>(options_.state, scenario, self);
  const auto saved = db_->load();
  agent_.restore(saved.accepted, saved.learned, resumed_);
  for (const auto& a : saved.accepted) received_ = std::max(received_, a.task_id + 1);
  for (const auto& l : saved.learned) {
    if (l.own && std::count(saved.unpublished.begin(), saved.unpublished.end(), l.task_id)) {
      to_republish_.push_back({l.task_id, self, l.success, false, l.missed});
    }
  }
  log_.info("resumed from {}: {} assignments, {} outcomes processed, {} tasks in hand",
            options_.state, saved.accepted.size(), saved.learned.size(),
            resumed_.to_execute.size());
}

AgentNode::~AgentNode() = default;

void AgentNode::check(std::optional<Rejection> r, const char* what, std::uint64_t task_id) {
  if (!r) return;
  status_dirty_ = true;
  log_.warn("dropped {} of task {}: {}", what, task_id, rejection_key(*r));
}

void AgentNode::journal(AgentLogic::Output& o) {
  accepted_.insert(accepted_.end(), o.accepted.begin(), o.accepted.end());
  learned_.insert(learned_.end(), o.learned.begin(), o.learned.end());
  o.accepted.clear();
  o.learned.clear();
}

void AgentNode::flush() {
  journal(out_);
  for (const auto& p : out_.preferences) port_.publish(p);
  for (const auto& r : out_.replies) {
    port_.publish(r);
    log_.debug("negotiation of task {}, round {}: {}", r.task_id, r.round,
               r.kind == negotiation::ReplyKind::Refuse
                   ? "refuses"
                   : "proposes " + scenario_.agents[r.proposal].id);
  }
  beliefs_dirty_ = beliefs_dirty_ || out_.beliefs_changed;
  for (const auto& o : out_.to_republish) {
    log_.info("task {}: the coordinator is still waiting for our outcome; published again",
              o.task_id);
    outcomes_.push_back(o);
  }
  const auto to_execute = std::move(out_.to_execute);
  out_.clear();
  if (work_) {  // a task given to another while it waited here takes none of this agent's time
    std::vector<std::uint64_t> released;
    for (const QueuedTask& q : work_->queue().queue()) {
      if (!agent_.holds(q.task)) released.push_back(q.task);
    }
    for (std::uint64_t id : released) {
      work_->remove(id);
      log_.info("task {} was reallocated while in the queue; taken out of it", id);
    }
  }
  const AgentSpec& me = scenario_.agents[self_];
  for (const auto& task : to_execute) {
    if (work_) {  // into the queue: done (or missed) as the shift goes by (tick, or the clock)
      if (!virtual_time_) anchor_shift(task.arrival);
      work_->push({task.task_id, task.requirements, task.arrival,
                   shift_duration_draw(scenario_.seed, 0, task.task_id),
                   outcome_draw(scenario_.seed, 0, task.task_id)});
      received_ = std::max(received_, task.task_id + 1);
      continue;
    }
    if (options_.execute) {
      if (observed_) {
        anchor_shift(task.arrival);
        observed_->received(task.task_id, task.requirements, shift_minute(options_.clock()));
      }
      options_.execute(task);
    } else {
      const double p = scenario_.outcome.success_probability(me.capabilities, task.requirements);
      finish(task, outcome_draw(scenario_.seed, 0, task.task_id) <= p);
    }
  }
  if (virtual_time_ && !to_execute.empty()) follow_clock();  // the clock may wait for these
}

void AgentNode::follow_clock() {
  if (!work_ || clock_ <= clock_reached_ || received_ < given_) return;
  advance_work(clock_);
  clock_reached_ = clock_;
  status_dirty_ = true;  // the status says so, after the outcomes (publish_state)
}

void AgentNode::finish(const Assignment& task, bool success, std::optional<double> minutes) {
  if (!agent_.holds(task.task_id)) {
    log_.info("task {} was reallocated while in hand; its outcome is not reported", task.task_id);
    return;
  }
  AgentLogic::Output done;
  Outcome o = agent_.complete(task.task_id, success, done);
  if (observed_) {  // the time it took them, and what their filter makes of it
    o.capacity = observed_->answered(task.task_id, success, shift_minute(options_.clock()),
                                     agent_.beliefs().model(self_), minutes);
    o.finished = observed_->free_since();
  }
  outcomes_.push_back(o);
  journal(done);
  for (const auto& p : done.preferences) port_.publish(p);
  beliefs_dirty_ = beliefs_dirty_ || done.beliefs_changed;
  status_dirty_ = true;
  log_.debug("task {}: {}", task.task_id, success ? "success" : "failure");
}

void AgentNode::anchor_shift(double arrival) {
  if (!shift_origin_) shift_origin_ = options_.clock() - arrival * 60.0 / options_.time_scale;
}

void AgentNode::self_report(int level, double now) {
  if (!observed_ || !shift_origin_) return;  // before the first task: nothing to compare with
  observed_->self_report(level, shift_minute(now));
  status_dirty_ = true;
  log_.info("self-report: load {} of 9", level);
}

bool AgentNode::self_report_due(double now) const {
  return observed_ && shift_origin_ && observed_->report_due(shift_minute(now));
}

double AgentNode::shift_minute(double now) const {
  return (now - *shift_origin_) * options_.time_scale / 60.0;
}

double AgentNode::real_time(double minute) const {
  return *shift_origin_ + minute * 60.0 / options_.time_scale;
}

void AgentNode::work_until(double now) {
  if (!work_ || !shift_origin_ || virtual_time_) return;
  if (!advance_work(shift_minute(now))) return;
  after_inputs();
  publish_state();
}

bool AgentNode::advance_work(double minute) {
  bool reported = false;
  // A person's filter follows their schedule and outcomes as the `capacity` method's does
  // (AgentWork), under their own belief about their capability.
  work_->advance(minute, agent_.beliefs().model(self_), [&](const ExecutionEvent& e) {
    if (e.kind == ExecutionEvent::Kind::Started) {
      status_dirty_ = status_dirty_ || work_->filter();  // a person's workload moved
      return;
    }
    const std::uint64_t id = e.run.job.task;
    if (!agent_.holds(id)) {
      log_.info("task {} was reallocated while in the queue; its outcome is not reported", id);
      return;
    }
    const bool missed = e.kind == ExecutionEvent::Kind::Missed;
    AgentLogic::Output done;
    Outcome o = missed ? agent_.miss(id, done) : agent_.complete(id, e.run.success, done);
    o.finished = e.at;
    if (!missed) o.capacity = work_->report_after(e);
    outcomes_.push_back(o);
    journal(done);
    for (const auto& p : done.preferences) port_.publish(p);
    beliefs_dirty_ = beliefs_dirty_ || done.beliefs_changed;
    status_dirty_ = reported = true;
    log_.debug("task {} at minute {:.2f}: {}", id, e.at,
               missed          ? "missed"
               : e.run.success ? "success"
                               : "failure");
  });
  return reported;
}

double AgentNode::next_work_in(double now) const {
  if (!work_ || !shift_origin_) return std::numeric_limits<double>::infinity();
  double minute = std::numeric_limits<double>::infinity();
  const ExecutionQueue& q = work_->queue();
  if (const auto& run = q.running()) {
    minute = run->finish;
  } else if (!q.queue().empty()) {
    minute = std::max(q.free_since(), q.queue().front().arrival);
  }
  return std::max(0.0, real_time(minute) - now);
}

void AgentNode::refuse(const Assignment& task) {
  if (!agent_.holds(task.task_id)) {
    log_.info("task {} was reallocated while in hand; the refusal is not sent", task.task_id);
    return;
  }
  outcomes_.push_back(agent_.refuse(task.task_id));
  if (observed_) observed_->refused(task.task_id);
  status_dirty_ = true;
  log_.info("task {}: refused", task.task_id);
}

void AgentNode::on_assignment(const Assignment& a) {
  check(agent_.on_assignment(a, out_), "assignment", a.task_id);
  flush();
}

void AgentNode::on_direct_assignment(const Assignment& a) {
  check(agent_.on_direct_assignment(a, out_), "direct assignment", a.task_id);
  flush();
}

void AgentNode::on_result(const TaskResult& r) {
  check(agent_.on_result(r, out_), "result", r.decision.task_id);
  flush();
}

void AgentNode::on_call(const negotiation::Call& c) {
  check(agent_.on_negotiation_call(c, out_), "negotiation call", c.task_id);
  flush();
}

void AgentNode::on_announcement(const TaskAnnouncement& a) {
  check(agent_.on_announcement(a, out_), "announcement", a.task_id);
  flush();
}

void AgentNode::on_coordinator_status(const CoordinatorStatus& s) {
  if (virtual_time_ && s.clock >= 0 && self_ < s.latest_task.size()) {
    clock_ = std::max(clock_, s.clock);
    given_ = std::max(given_, s.latest_task[self_]);
    follow_clock();
  }
  // Our beliefs differed from the coordinator's replica: it waits for every change of them.
  awaited_ = std::find(s.beliefs_awaited.begin(), s.beliefs_awaited.end(), self_) !=
             s.beliefs_awaited.end();
  // The coordinator missed one of our belief deltas: all of them again.
  if (std::find(s.beliefs_wanted.begin(), s.beliefs_wanted.end(), self_) !=
      s.beliefs_wanted.end()) {
    beliefs_full_ = beliefs_dirty_ = true;
  }
  // A coordinator that restarted may have died before it heard our last outcomes: say them
  // again. (What this agent missed meanwhile comes in the new incarnation's results.)
  auto [it, fresh] = coordinators_.emplace(s.coordinator_id, s.incarnation);
  if (fresh || it->second == s.incarnation) return;
  it->second = s.incarnation;
  const auto again = agent_.unconfirmed();
  log_.info("{} restarted (incarnation {}): {} outcome(s) it has not confirmed are published again",
            s.coordinator_id, s.incarnation, again.size());
  outcomes_.insert(outcomes_.end(), again.begin(), again.end());
}

void AgentNode::on_beliefs_reader_joined() {
  beliefs_full_ = beliefs_dirty_ = true;
}

void AgentNode::on_rejected(Rejection r, const std::string& topic, const std::string& sender) {
  agent_.count_rejection(r);
  status_dirty_ = true;
  log_.warn("dropped a sample on {} from {}: {}", topic, sender, rejection_key(r));
}

void AgentNode::tick(double now) {
  if (started_ < 0) started_ = last_waiting_ = now;
  work_until(now);
  if (!introduced_ && now - last_waiting_ >= 5.0) {
    last_waiting_ = now;
    log_.info("waiting for the coordinator: {}", port_.waiting_for());
  }
  // Introduce ourselves once the coordinator hears our outcomes and beliefs and we hear its
  // decisions and results: an agent needs no other process.
  if (!introduced_ &&
      (port_.coordinator_ready(now) || now - started_ > options_.introduction_timeout)) {
    introduced_ = true;
    port_.publish(agent_.take_belief_update(true));
    beliefs_full_ = false;
    belief_pacing_.sent(now);
    beliefs_sent_at_ = agent_.outcomes_processed();
    if (!to_republish_.empty() || !resumed_.to_execute.empty()) {
      // A restart: what the previous incarnation may not have said, then the tasks it held.
      outcomes_.insert(outcomes_.end(), to_republish_.begin(), to_republish_.end());
      to_republish_.clear();
      out_.to_execute = resumed_.to_execute;
      resumed_.clear();
      flush();
      after_inputs();
    }
  }
  if (now - last_status_ >= status_period()) {
    last_status_ = now;
    // Unchanged, the status is already every reader's (TRANSIENT_LOCAL, last 1): only the lease
    // needs renewing. A sample would cost its acknowledgement by every reader, and at 100
    // agents that was a third of what an idle agent's threads woke for.
    if (published_status_ && *published_status_ == current_status()) {
      port_.assert_liveliness();
    } else {
      publish_status();
    }
  }
  if (next_beliefs_in(now) <= 0) publish_state();  // a delta held back by belief_period
  publish_outcomes();                              // held ones, when due
}

void AgentNode::after_inputs() {
  // Saved first: a process killed after the publish restarts knowing what it told the team.
  if (db_ && (!accepted_.empty() || !learned_.empty())) {
    std::vector<AgentIndex> touched;
    for (const auto& l : learned_) touched.push_back(l.assignee);
    db_->save(accepted_, learned_, agent_.beliefs().beliefs_of(touched));
    accepted_.clear();
    learned_.clear();
  }
  publish_outcomes();
}

void AgentNode::publish_outcomes() {
  if (outcomes_.empty()) return;
  const double now = outcome_pacing_.period > 0 ? options_.clock() : 0.0;
  if (!outcome_pacing_.due(now, outcomes_.size())) return;  // held: the tick sends them
  port_.publish(outcomes_);
  outcome_pacing_.sent(now);
  outcomes_published_ += outcomes_.size();
  if (db_) {
    std::vector<std::uint64_t> ids;
    for (const auto& o : outcomes_) ids.push_back(o.task_id);
    db_->mark_published(ids);
  }
  outcomes_.clear();
}

double AgentNode::next_outcomes_in(double now) const {
  if (outcomes_.empty() || outcome_pacing_.period <= 0)
    return std::numeric_limits<double>::infinity();
  return outcome_pacing_.next_in(now);
}

void AgentNode::publish_state() {
  // Beliefs once introduced (the introduction carries all of them first); a held delta
  // (belief_pacing_) takes in what changes meanwhile, and the tick sends it when due.
  if (beliefs_dirty_ && introduced_) {
    const double now = belief_pacing_.period > 0 ? options_.clock() : 0.0;
    const std::uint64_t learned = agent_.outcomes_processed() - beliefs_sent_at_;
    if (beliefs_full_ || awaited_ || belief_pacing_.due(now, learned)) {
      port_.publish(agent_.take_belief_update(beliefs_full_));
      beliefs_full_ = beliefs_dirty_ = false;
      belief_pacing_.sent(now);
      beliefs_sent_at_ = agent_.outcomes_processed();
    }
  }
  if (status_dirty_) publish_status();
  status_dirty_ = false;
}

double AgentNode::next_beliefs_in(double now) const {
  if (belief_pacing_.period <= 0 || !beliefs_dirty_ || !introduced_)
    return std::numeric_limits<double>::infinity();
  if (awaited_) return 0.0;
  return belief_pacing_.next_in(now);
}

AgentStatus AgentNode::current_status() const {
  AgentStatus s{self_,
                incarnation_,
                agent_.load(),
                agent_.executed(),
                agent_.successes(),
                agent_.rejected_total()};
  const auto report = observed_ ? std::optional<CapacityReport>(observed_->report())
                      : work_   ? work_->report()
                                : std::nullopt;
  if (report) {
    s.capacity = true;
    s.workload = report->u;
    s.fatigue = report->f;
    s.fatigue_sd = report->f_sd;
  }
  s.clock_reached = clock_reached_;
  s.outcomes_published = outcomes_published_;
  return s;
}

void AgentNode::publish_status() {
  published_status_ = current_status();
  port_.publish(*published_status_);
}

}  // namespace trustalloc::node
