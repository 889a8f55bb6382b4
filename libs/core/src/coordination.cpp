#include "trustalloc/core/coordination.hpp"

#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/simulation.hpp"
#include "trustalloc/core/team_beliefs.hpp"

#include <algorithm>
#include <limits>

namespace trustalloc {

namespace {
// Outcomes a standby holds for decisions it has not heard yet: a handful in practice (the
// decision and the outcome race on different topics); the bound keeps a flood harmless.
constexpr std::size_t kMaxEarlyOutcomes = 4096;
// How far a new active coordinator's sequence numbers jump past the last decision it heard:
// decisions its predecessor made but it never heard (the predecessor died while publishing)
// stay below its own, so an agent holding one takes the new decision as the later.
constexpr std::uint64_t kTakeOverSequenceGap = 1'000'000;
// An unfinished decision is published again this long after it was last published: an agent that
// holds it ignores it; one that never got it (measured: after a take-over, agents whose readers
// still took the dead primary as the owner dropped every new decision, and the run stalled) gets
// it.
constexpr double kRepublishAfter = 2.0;
}  // namespace

Coordination::Coordination(const Scenario& scenario, Role role)
    : scenario_(scenario),
      role_(role),
      models_(trustor_models(scenario)),
      assigned_(scenario.agents.size(), 0),
      answers_(scenario.agents.size()),
      lost_since_(scenario.agents.size()),
      incarnation_(scenario.agents.size()),
      open_fault_(scenario.agents.size(), 0),
      latest_given_(scenario.agents.size(), 0),
      agent_clock_(scenario.agents.size(), -1),
      outcomes_published_(scenario.agents.size(), 0),
      outcomes_heard_(scenario.agents.size(), 0) {
  forgotten_.tasks.assign(scenario.agents.size(), 0);
  forgotten_.successes.assign(scenario.agents.size(), 0);
  gap_.assign(scenario.agents.size(), false);
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a) {
    BeliefSnapshot prior;
    prior.agent = a;
    for (const auto& peer : scenario.agents) prior.beliefs.push_back(peer.belief);
    prior.observations.assign(scenario.agents.size(), 0);
    mirror_.push_back(std::move(prior));
  }
  if (replicates_beliefs(scenario)) {
    replica_.emplace(scenario);
    replicated_.assign(scenario.agents.size(), true);
    ahead_.resize(scenario.agents.size());
    published_.assign(scenario.agents.size(), 0);
  }
  if (scenario.time) {
    for (AgentIndex a = 0; a < scenario.agents.size(); ++a) work_.emplace_back(scenario, a);
  } else if (scenario.exploration.rule != ExplorationRule::None) {
    explorer_.emplace(scenario, scenario.exploration.rule, exploration_seed(scenario.seed, 0));
  }
}

std::vector<double> Coordination::explored(const LedgerEntry& e) {
  std::vector<double> rewards(scenario_.agents.size(), 0.0);
  if (!explorer_) return rewards;
  auto trust = [&](std::size_t a, const Vector& x) {
    return trust_of(scenario_.agents[a].model, scenario_.agents[a].belief, x);
  };
  // A known agent's E by its trust, as the simulator gives it (patient Bayes-UCB and IDS read it).
  const Vector& x = e.requirements;
  for (std::size_t a = 0; a < rewards.size(); ++a) {
    rewards[a] = expected_total_reward(trust(a, x), scenario_.reward.success(x),
                                       scenario_.reward.failure(x), scenario_.agents[a].cost(x));
  }
  explorer_->adjust(x, rewards, trust);
  return rewards;
}

std::vector<Forecast> Coordination::forecasts(const LedgerEntry& e) const {
  std::vector<Forecast> f;
  if (!scenario_.time || !scenario_.time->team_uses_capacity) return f;
  f.reserve(work_.size());
  for (const WorkView& w : work_) f.push_back(w.forecast(e.arrival));
  return f;
}

std::optional<Rejection> Coordination::reject(Rejection r) {
  count_rejection(r);
  return r;
}

std::vector<AgentIndex> Coordination::beliefs_awaited() const {
  std::vector<AgentIndex> awaited;
  for (AgentIndex a = 0; replica_ && a < replicated_.size(); ++a) {
    if (!replicated_[a]) awaited.push_back(a);
  }
  return awaited;
}

std::vector<AgentIndex> Coordination::beliefs_wanted() const {
  std::vector<AgentIndex> wanted;
  for (AgentIndex a = 0; a < gap_.size(); ++a) {
    if (gap_[a]) wanted.push_back(a);
  }
  return wanted;
}

const LedgerEntry* Coordination::entry(std::uint64_t task_id) const {
  auto it = ledger_.find(task_id);
  return it == ledger_.end() ? nullptr : &it->second;
}

std::optional<Rejection> Coordination::on_task(const TaskRequest& task, double now, Output& out) {
  if (decided_unrequested_.erase(task.task_id))
    return std::nullopt;  // standby: known from its decision
  if (ledger_.count(task.task_id) || forgotten_.ids.contains(task.task_id))
    return reject(Rejection::Duplicate);
  LedgerEntry& entry = ledger_.emplace(task.task_id, LedgerEntry{task.requirements}).first->second;
  entry.arrival = task.arrival;
  changed_.push_back(task.task_id);
  order_.push_back(task.task_id);
  queue_.push_back(task.task_id);
  ++counters_.tasks_published;
  advance(now, out);
  return std::nullopt;
}

std::optional<Rejection> Coordination::on_beliefs(const BeliefUpdate& update, double now,
                                                  Output& out) {
  if (update.full) {
    ++counters_.belief_full;
  } else {
    ++counters_.belief_deltas;
    counters_.belief_delta_entries += update.beliefs.size();
  }
  if (replicated(update.agent)) {
    // Older than one it sent before: a replay (what it says is checked only once).
    if (update.version < published_[update.agent]) return reject(Rejection::Stale);
    published_[update.agent] = update.version;
    check_replica(update, out);
    if (replicated_[update.agent] || !update.full) return std::nullopt;
  }
  switch (apply_update(update, mirror_[update.agent])) {
    case BeliefApply::Stale:
      return reject(Rejection::Stale);
    case BeliefApply::Gap:
      ++counters_.belief_gaps;
      gap_[update.agent] = true;
      return std::nullopt;
    case BeliefApply::Applied:
      break;
  }
  if (update.full) gap_[update.agent] = false;
  advance(now, out);
  return std::nullopt;
}

std::optional<Rejection> Coordination::on_preference(const Preference& preference, double now,
                                                     Output& out) {
  if (role_ == Role::Standby) return std::nullopt;  // answers to the active coordinator
  if (forgotten_.ids.contains(preference.task_id)) return reject(Rejection::Stale);
  if (!ledger_.count(preference.task_id)) return reject(Rejection::UnknownTask);
  if (deciding_ != preference.task_id) return reject(Rejection::Stale);  // decided already
  auto& slot = answers_[preference.agent];
  if (slot) return reject(Rejection::Duplicate);
  slot = preference;
  advance(now, out);
  return std::nullopt;
}

std::optional<Rejection> Coordination::on_outcome(const Outcome& outcome, double now, Output& out) {
  if (outcome.agent < outcomes_heard_.size()) ++outcomes_heard_[outcome.agent];
  if (forgotten_.ids.contains(outcome.task_id)) return reject(Rejection::Duplicate);
  auto it = ledger_.find(outcome.task_id);
  const bool decided = it != ledger_.end() && it->second.state != TaskState::Queued &&
                       it->second.state != TaskState::Deciding;
  if (role_ == Role::Standby && !decided) {
    // The active coordinator's decision may not have reached us yet.
    if (early_outcomes_.count(outcome.task_id)) return reject(Rejection::Duplicate);
    if (early_outcomes_.size() >= kMaxEarlyOutcomes) return reject(Rejection::UnknownTask);
    early_outcomes_.emplace(outcome.task_id, outcome);
    return std::nullopt;
  }
  if (it == ledger_.end()) return reject(Rejection::UnknownTask);
  LedgerEntry& e = it->second;
  if (!decided || e.assignee != outcome.agent) return reject(Rejection::NotAssignee);
  if (e.state != TaskState::Assigned) return reject(Rejection::Duplicate);
  if (!work_.empty()) {  // what the agent's work is now
    if (outcome.refused || outcome.missed) {
      work_[outcome.agent].removed(outcome.task_id);
    } else {
      work_[outcome.agent].finished(outcome.task_id, outcome.finished, outcome.capacity);
    }
  }
  if (outcome.refused) return on_refusal(e, outcome, now, out);
  if (outcome.missed) {
    e.missed = true;
    ++counters_.missed;
  } else if (explorer_) {
    explorer_->observe(e.assignee, e.requirements, outcome.success);
  }
  finish(outcome.task_id, outcome.success && !outcome.missed, out);
  advance(now, out);
  return std::nullopt;
}

// A refused task goes to another agent, never again to one who refused it; when everyone still
// alive has refused it, it fails.
std::optional<Rejection> Coordination::on_refusal(LedgerEntry& e, const Outcome& refusal,
                                                  double now, Output& out) {
  // (A refuser is never the assignee again: its refusal repeated is refused as NotAssignee.)
  e.refused_by.push_back(refusal.agent);
  ++counters_.refusals;
  if (role_ == Role::Standby) return std::nullopt;  // the active coordinator decides; we follow
  const std::vector<bool> others = offerable(e);
  if (std::find(others.begin(), others.end(), true) == others.end()) {
    finish(refusal.task_id, false, out);
  } else {
    reassign(refusal.task_id, now, out);
  }
  advance(now, out);
  return std::nullopt;
}

void Coordination::finish(std::uint64_t task_id, bool success, Output& out) {
  LedgerEntry& e = ledger_.at(task_id);
  changed_.push_back(task_id);
  e.state = success ? TaskState::Succeeded : TaskState::Failed;
  in_flight_tasks_.erase(task_id);
  if (scenario_.open_ended()) finished_.push_back(task_id);
  ++counters_.tasks_completed;
  if (success) ++counters_.successes;
  --in_flight_;
  const TaskResult result{
      {task_id, e.assignee, e.requirements, e.agreed, e.sequence, e.arrival}, success, e.missed};
  replicate(result, out);
  // The ledger's word for everyone, late joiners included (a standby's ledger is not the word).
  if (role_ == Role::Active) out.results.push_back(result);
}

void Coordination::replicate(const TaskResult& result, Output& out) {
  if (!replica_) return;
  replica_->learn(result);
  const AgentIndex trustee = result.decision.assignee;
  for (AgentIndex a = 0; a < mirror_.size(); ++a) {
    if (!replicated_[a]) continue;
    BeliefSnapshot& view = mirror_[a];
    view.version = replica_->version();
    if (trustee < view.beliefs.size()) {
      view.beliefs[trustee] = replica_->belief(a, trustee);
      view.observations[trustee] = replica_->observations(a, trustee);
    }
    if (ahead_[a] && ahead_[a]->version <= replica_->version()) {
      const BeliefUpdate update = std::move(*ahead_[a]);
      ahead_[a].reset();
      check_replica(update, out);
    }
  }
}

void Coordination::check_replica(const BeliefUpdate& update, Output& out) {
  const AgentIndex a = update.agent;
  if (update.version > replica_->version()) {
    ahead_[a] = update;  // checked once the ledger gets there (a newer one replaces it)
    return;
  }
  bool same = true;
  for (const PeerBelief& b : update.beliefs) {
    const BeliefCheck c = replica_->check(a, b, update.version);
    if (c == BeliefCheck::Same) ++counters_.beliefs_checked;
    same = same && c != BeliefCheck::Different;
  }
  if (same) return;
  // It learns otherwise than this coordinator would: its own beliefs from now on, all of them
  // first (a delta cannot start from the replica's), waited for as without a replica.
  ++counters_.belief_divergences;
  replicated_[a] = false;
  ahead_[a].reset();
  out.diverged.push_back(a);
  mirror_[a].version = 0;
  gap_[a] = true;  // asks for every belief (beliefs_wanted); on_beliefs applies a full one
}

std::optional<Rejection> Coordination::on_result(const TaskResult& r, double now) {
  if (role_ != Role::Standby) return reject(Rejection::Stale);  // only one ledger decides
  const std::uint64_t id = r.decision.task_id;
  if (forgotten_.ids.contains(id)) return std::nullopt;  // final long ago
  auto it = ledger_.find(id);
  if (it != ledger_.end()) {
    const TaskState st = it->second.state;
    if (st == TaskState::Succeeded || st == TaskState::Failed) return std::nullopt;  // known
  }
  // The decision first, when it is news (its sample, or this task's request, never reached us).
  const bool held = it != ledger_.end() && it->second.state == TaskState::Assigned &&
                    it->second.sequence >= r.decision.sequence_number;
  if (!held) {
    if (auto rejected = on_decision(r.decision, now)) return rejected;
  }
  LedgerEntry& e = ledger_.at(id);
  if (e.state != TaskState::Assigned) return std::nullopt;  // an early outcome finished it
  if (e.assignee != r.decision.assignee) return reject(Rejection::Stale);
  Output none;
  finish(id, r.success, none);
  early_outcomes_.erase(id);
  return std::nullopt;
}

std::optional<Rejection> Coordination::on_negotiation_reply(const negotiation::Reply& reply,
                                                            double now, Output& out) {
  if (role_ == Role::Standby) return std::nullopt;  // replies to the active coordinator
  if (forgotten_.ids.contains(reply.task_id)) return reject(Rejection::Stale);
  if (!ledger_.count(reply.task_id)) return reject(Rejection::UnknownTask);
  if (!negotiation_ || negotiation_->task_id() != reply.task_id) return reject(Rejection::Stale);
  negotiation::Mediator::Output m;
  negotiation_->on_reply(reply, now, m);
  collect(m, out);
  advance(now, out);
  return std::nullopt;
}

void Coordination::on_negotiation_malformed(const std::string& what, double now) {
  if (negotiation_) negotiation_->on_malformed(std::nullopt, what, now);
}

void Coordination::on_agent_lost(AgentIndex agent, double now, Output& out) {
  if (agent >= lost_since_.size() || lost_since_[agent]) return;
  lost_since_[agent] = now;
  ++counters_.agents_lost;
  open_fault_[agent] = faults_.size();
  faults_.push_back(FaultEvent{agent, now, std::nullopt, {}, std::nullopt});
  if (negotiation_) {
    negotiation::Mediator::Output m;
    negotiation_->on_party_lost(agent, now, m);
    collect(m, out);
  }
  advance(now, out);
}

bool Coordination::on_agent_back(AgentIndex agent, double now, Output& out) {
  if (agent >= lost_since_.size() || !lost_since_[agent]) return false;
  faults_[open_fault_[agent]].back_at = now;
  lost_since_[agent].reset();
  advance(now, out);
  return true;
}

void Coordination::on_agent_status(const AgentStatus& s, double now, Output& out) {
  if (s.agent >= incarnation_.size()) return;
  const bool restarted = incarnation_[s.agent] && *incarnation_[s.agent] != s.incarnation;
  incarnation_[s.agent] = s.incarnation;
  if (virtual_time_) {
    agent_clock_[s.agent] = s.clock_reached;
    outcomes_published_[s.agent] = s.outcomes_published;
    if (restarted) outcomes_heard_[s.agent] = 0;  // counted anew by the new incarnation
  }
  // Heard again after its loss: back. With the same incarnation it was cut off, not dead (its
  // lease is renewed every 0.45 s, the loss came after 2 s of silence) and kept its state.
  on_agent_back(s.agent, now, out);
  if (!restarted) {
    if (virtual_time_) advance(now, out);
    return;
  }
  // A new incarnation that holds nothing (it kept no state) cannot finish what the old one held.
  if (s.load == 0) {
    std::vector<std::uint64_t> held;
    for (std::uint64_t id : in_flight_tasks_) {
      if (ledger_.at(id).assignee == s.agent) held.push_back(id);
    }
    for (std::uint64_t id : held) reassign(id, now, out);
  }
  advance(now, out);
}

std::vector<bool> Coordination::alive() const {
  std::vector<bool> a(lost_since_.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = !lost_since_[i];
  return a;
}

std::vector<bool> Coordination::offerable(const LedgerEntry& e) const {
  std::vector<bool> a = alive();
  for (AgentIndex r : e.refused_by) a[r] = false;  // not offered to a refuser again
  return a;
}

void Coordination::reallocate(double now, Output& out) {
  std::vector<std::uint64_t> due;
  for (std::uint64_t id : in_flight_tasks_) {
    const auto& since = lost_since_[ledger_.at(id).assignee];
    if (since && now - *since >= scenario_.team.reallocation_grace) due.push_back(id);
  }
  for (std::uint64_t id : due) reassign(id, now, out);
}

void Coordination::reassign(std::uint64_t task_id, double now, Output& out) {
  if (role_ == Role::Standby) return;  // the active coordinator reallocates; we follow it
  LedgerEntry& e = ledger_.at(task_id);
  const std::vector<bool> available = offerable(e);
  if (std::find(available.begin(), available.end(), true) == available.end())
    return;  // nobody to take it
  // The fallback rule over the views of the agents still alive, among them.
  const std::size_t n = scenario_.agents.size();
  const std::vector<Forecast> work = forecasts(e);
  std::vector<std::vector<double>> rewards;
  for (AgentIndex a = 0; a < n; ++a) {
    if (!available[a]) continue;
    rewards.push_back(preference_from(scenario_, a, models_[a], mirror_[a].beliefs, task_id,
                                      e.requirements, assigned_, work)
                          .expected_rewards);
  }
  std::vector<const std::vector<double>*> views;
  for (const auto& r : rewards) views.push_back(&r);
  const AgentIndex to =
      negotiation::fallback_choice(views, available, decision_context(scenario_, assigned_));
  reallocated(task_id, to, false, ++sequence_, now);
  out.assignments.push_back(
      {task_id, to, e.requirements, false, e.sequence, e.arrival, rests_on()});
}

// Transitions of the ledger. Queued or deciding → assigned: a decision.
void Coordination::decided(std::uint64_t task_id, AgentIndex assignee, bool agreed,
                           std::uint64_t sequence, double now) {
  LedgerEntry& e = ledger_.at(task_id);
  e.state = TaskState::Assigned;
  e.assignee = assignee;
  e.agreed = agreed;
  e.decided_at = now;
  e.sequence = sequence;
  if (!work_.empty()) work_[assignee].assigned(task_id, e.requirements, e.arrival);
  if (explorer_) explorer_->decided();
  ++assigned_[assignee];
  latest_given_[assignee] = std::max(latest_given_[assignee], task_id + 1);
  ++in_flight_;
  in_flight_tasks_.insert(task_id);
  changed_.push_back(task_id);
}

// Assigned → assigned to another: a reallocation (of a lost agent's task, by this coordinator
// or, followed by a standby, by the active one).
void Coordination::reallocated(std::uint64_t task_id, AgentIndex to, bool agreed,
                               std::uint64_t sequence, double now) {
  LedgerEntry& e = ledger_.at(task_id);
  const AgentIndex from = e.assignee;
  if (lost_since_[from]) {
    FaultEvent& f = faults_[open_fault_[from]];
    f.reallocated.push_back(task_id);
    if (!f.reallocated_at) f.reallocated_at = now;
  }
  if (!work_.empty()) {
    work_[from].removed(task_id);
    work_[to].assigned(task_id, e.requirements, e.arrival);
  }
  --assigned_[from];
  ++assigned_[to];
  latest_given_[to] = std::max(latest_given_[to], task_id + 1);
  e.assignee = to;
  e.agreed = agreed;
  e.decided_at = now;
  e.sequence = sequence;
  // A refused task moves too, but it is counted as a refusal (on_refusal), not a reallocation.
  if (std::find(e.refused_by.begin(), e.refused_by.end(), from) == e.refused_by.end())
    ++counters_.reallocations;
  changed_.push_back(task_id);
}

void Coordination::collect(negotiation::Mediator::Output& m, Output& out) {
  for (auto& call : m.calls) {
    // Decided without waiting for the agents' beliefs: each party answers from beliefs that
    // have learned every result so far, as the replica's views it was split on did.
    call.outcomes_before = rests_on();
    out.calls.push_back(std::move(call));
  }
  if (m.result) out.transcripts.push_back(negotiation_->transcript());
}

void Coordination::on_tick(double now, Output& out) {
  reallocate(now, out);
  republish(now, out);
  advance(now, out);
}

void Coordination::republish(double now, Output& out) {
  if (role_ != Role::Active) return;
  for (std::uint64_t id : in_flight_tasks_) {
    LedgerEntry& e = ledger_.at(id);
    if (lost_since_[e.assignee] || now - e.decided_at < kRepublishAfter)
      continue;  // lost: reallocated
    e.decided_at = now;
    out.assignments.push_back({id, e.assignee, e.requirements, e.agreed, e.sequence, e.arrival});
  }
}

bool Coordination::ready(std::uint64_t task_id) const {
  // Every view must reflect every outcome recorded so far: with max_in_flight = 1 this makes
  // the decision exactly the one a central allocator would take after the previous outcome.
  const auto slack = static_cast<std::uint64_t>(scenario_.team.staleness);
  const std::uint64_t needed =
      counters_.tasks_completed > slack ? counters_.tasks_completed - slack : 0;
  for (AgentIndex a = 0; a < mirror_.size(); ++a) {
    if (lost_since_[a]) continue;  // not waited for
    if (scenario_.team.protocol == Protocol::Ask) {
      if (!answers_[a] || answers_[a]->task_id != task_id || answers_[a]->belief_version < needed) {
        return false;
      }
    } else if (mirror_[a].version < needed) {
      return false;
    }
  }
  return true;
}

void Coordination::advance(double now, Output& out) {
  if (role_ == Role::Standby) return;  // decides nothing until take_over()
  // With time, tasks wait in the agents' queues: each is decided when it arrives.
  const std::uint64_t limit = scenario_.time
                                  ? std::numeric_limits<std::uint64_t>::max()
                                  : static_cast<std::uint64_t>(scenario_.team.max_in_flight);
  while (!queue_.empty() && in_flight_ < limit) {
    const std::uint64_t task_id = queue_.front();
    LedgerEntry& e = ledger_.at(task_id);
    if (negotiation_) {  // this task is being negotiated: only its result decides it
      negotiation::Mediator::Output m;
      negotiation_->on_tick(now, m);
      collect(m, out);
      if (!negotiation_->finished()) return;
      conclude(task_id, now, out);
      queue_.pop_front();
      deciding_.reset();
      continue;
    }
    // Virtual time: not before every outcome up to its arrival is in (no timeout: none is late).
    if (virtual_time_) {
      clock_ = std::max(clock_, e.arrival);
      if (!busy_agents_reached(e.arrival)) return;
    }
    if (deciding_ != task_id) {
      deciding_ = task_id;
      deciding_since_ = now;
      e.state = TaskState::Deciding;
      for (auto& a : answers_) a.reset();
      if (scenario_.team.protocol == Protocol::Ask) {
        out.announcements.push_back(
            {task_id, e.requirements, scenario_.reward.success(e.requirements),
             scenario_.reward.failure(e.requirements), counters_.tasks_completed, true});
      }
    }
    const bool timed_out = now - deciding_since_ >= scenario_.team.decision_timeout;
    if (!ready(task_id) && !timed_out) return;
    if (!ready(task_id)) ++counters_.timeouts;
    if (!decide(task_id, now, out)) return;  // a negotiation is open
    queue_.pop_front();
    deciding_.reset();
  }
  if (virtual_time_ && queue_.empty() &&
      counters_.tasks_published >= static_cast<std::uint64_t>(scenario_.tasks_per_run)) {
    clock_ = kEndOfShift;  // every task decided: the agents work to the end of their queues
  }
}

bool Coordination::busy_agents_reached(double minute) const {
  for (std::uint64_t id : in_flight_tasks_) {
    const AgentIndex a = ledger_.at(id).assignee;
    if (lost_since_[a]) continue;  // not waited for: its tasks are reallocated
    if (agent_clock_[a] < minute || outcomes_heard_[a] < outcomes_published_[a]) return false;
  }
  return true;
}

bool Coordination::decide(std::uint64_t task_id, double now, Output& out) {
  LedgerEntry& e = ledger_.at(task_id);
  const std::size_t n = scenario_.agents.size();
  // One view per agent: its answer when it gave one, else its preference evaluated from its
  // latest beliefs — the same function the agent itself runs.
  std::vector<std::vector<double>> views(n);
  std::vector<AgentIndex> preferred(n, 0);
  bool agreed = true;
  std::optional<AgentIndex> first;
  // A lost agent has no say and takes nothing (unless every agent is lost: then all count).
  std::vector<bool> voters = alive();
  if (std::find(voters.begin(), voters.end(), true) == voters.end()) voters.assign(n, true);
  // With time: where each agent's queue leaves the task, and the capacity its person reported.
  const std::vector<Forecast> work = forecasts(e);
  // Exploring (docs/model.md): the rule's E of each learned agent, the same for every voter.
  const std::vector<double> exploring = explored(e);
  for (AgentIndex a = 0; a < n; ++a) {
    if (!voters[a]) continue;
    Preference p;
    if (answers_[a] && answers_[a]->task_id == task_id) {
      p = *answers_[a];
      ++counters_.asked;
    } else {
      p = preference_from(scenario_, a, models_[a], mirror_[a].beliefs, task_id, e.requirements,
                          assigned_, work);
      ++counters_.predicted;
    }
    if (explorer_) explore_view(exploring, p);
    if (!first) first = p.preferred;
    agreed = agreed && p.preferred == *first && voters[p.preferred];
    preferred[a] = p.preferred;
    views[a] = p.expected_rewards;
  }
  if (agreed) {
    ++counters_.agreements;
    assign(task_id, *first, true, now, out);
    return true;
  }
  ++counters_.disagreements;
  if (scenario_.team.negotiation.enabled) {
    // The parties: the agents outside a majority camp, and every candidate some
    // agent prefers; the rest of the majority is counted as agreeing with its preference
    // (docs/negotiation.md, "Who takes part"). The views above are the fallback's estimate of a
    // party that never answers.
    std::vector<AgentIndex> parties, silent;
    split_parties(views, preferred, voters, parties, silent);
    const auto followers = delegate(parties, preferred, voters);
    negotiation_.emplace(scenario_.team.negotiation, decision_context(scenario_, assigned_),
                         task_id, e.requirements, parties, views, silent,
                         voters);  // a lost agent is no candidate
    negotiation_->follow(followers);
    ++counters_.negotiations;
    negotiation::Mediator::Output m;
    negotiation_->start(now, m);
    collect(m, out);
    if (!negotiation_->finished()) return false;
    conclude(task_id, now, out);
    return true;
  }
  {
    // Negotiation off: the fallback rule at once — the candidate with the largest mean expected
    // reward over every voter's view, with the usual tolerance and tie-break.
    std::vector<const std::vector<double>*> counted;
    for (AgentIndex a = 0; a < n; ++a) {
      if (voters[a]) counted.push_back(&views[a]);
    }
    ++counters_.fallbacks;
    assign(task_id,
           negotiation::fallback_choice(counted, voters, decision_context(scenario_, assigned_)),
           false, now, out);
  }
  return true;
}

void Coordination::explore_view(const std::vector<double>& exploring, Preference& p) const {
  std::vector<Candidate> candidates(scenario_.agents.size());
  for (AgentIndex b = 0; b < candidates.size(); ++b) {
    if (explorer_->judges(b)) p.expected_rewards[b] = exploring[b];
    candidates[b] = {p.expected_rewards[b], assigned_[b], scenario_.agents[b].kind};
  }
  p.preferred = allocate(candidates, scenario_.tolerance).agent;
}

std::vector<std::pair<AgentIndex, AgentIndex>> Coordination::delegate(
    std::vector<AgentIndex>& parties, const std::vector<AgentIndex>& preferred,
    const std::vector<bool>& voters) const {
  std::vector<std::pair<AgentIndex, AgentIndex>> followers;
  if (!replica_ || !scenario_.team.negotiation.delegates) return followers;
  std::vector<bool> candidate(mirror_.size(), false);
  for (AgentIndex a = 0; a < mirror_.size(); ++a) {
    if (voters[a]) candidate[preferred[a]] = true;
  }
  // Parties that are no candidates (a candidate may refuse, for itself alone) and learn alike
  // would answer every round alike: the first of them speaks, the others follow it.
  std::vector<AgentIndex> kept, speakers;
  for (AgentIndex p : parties) {
    if (candidate[p] || !replicated_[p]) {
      kept.push_back(p);
      continue;
    }
    const auto d = std::find_if(speakers.begin(), speakers.end(),
                                [&](AgentIndex s) { return replica_->alike(s, p); });
    if (d == speakers.end()) {
      speakers.push_back(p);
      kept.push_back(p);
    } else {
      followers.emplace_back(p, *d);
    }
  }
  parties = std::move(kept);
  return followers;
}

void split_parties(const std::vector<std::vector<double>>& views,
                   const std::vector<AgentIndex>& preferred, const std::vector<bool>& voters,
                   std::vector<AgentIndex>& parties, std::vector<AgentIndex>& silent) {
  const std::size_t n = voters.size();
  // The largest camp (on a tie, the one whose candidate has the lower index).
  std::vector<std::size_t> size(n, 0);
  for (AgentIndex a = 0; a < n; ++a) {
    if (voters[a] && !views[a].empty()) ++size[preferred[a]];
  }
  const auto largest =
      static_cast<AgentIndex>(std::max_element(size.begin(), size.end()) - size.begin());
  std::size_t voting = 0;
  std::vector<bool> candidate(n, false);
  for (AgentIndex a = 0; a < n; ++a) {
    if (voters[a] && !views[a].empty()) candidate[preferred[a]] = true, ++voting;
  }
  // Without a majority there is no rest of the team to speak for: every voter takes part.
  const bool majority = 2 * size[largest] > voting;
  for (AgentIndex a = 0; a < n; ++a) {
    if (!voters[a]) continue;
    if (!majority || candidate[a] || views[a].empty() || preferred[a] != largest) {
      parties.push_back(a);
    } else {
      silent.push_back(a);
    }
  }
}

void Coordination::conclude(std::uint64_t task_id, double now, Output& out) {
  const negotiation::Result r = *negotiation_->transcript().result;
  negotiation_.reset();
  counters_.negotiation_rounds += static_cast<std::uint64_t>(r.rounds);
  if (r.agreed) {
    ++counters_.negotiated_agreements;
  } else {
    ++counters_.fallbacks;
  }
  ledger_.at(task_id).negotiation_rounds = r.rounds;
  assign(task_id, r.assignee, r.agreed, now, out);
}

void Coordination::assign(std::uint64_t task_id, AgentIndex assignee, bool agreed, double now,
                          Output& out) {
  decided(task_id, assignee, agreed, ++sequence_, now);
  const LedgerEntry& e = ledger_.at(task_id);
  out.assignments.push_back(
      {task_id, assignee, e.requirements, agreed, e.sequence, e.arrival, rests_on()});
}

std::optional<Rejection> Coordination::on_decision(const Assignment& d, double now) {
  if (role_ != Role::Standby) return reject(Rejection::Stale);  // only one coordinator decides
  if (d.assignee >= assigned_.size()) return reject(Rejection::UnknownAgent);
  sequence_ = std::max(sequence_, d.sequence_number);
  if (forgotten_.ids.contains(d.task_id)) return reject(Rejection::Stale);  // final long ago
  auto it = ledger_.find(d.task_id);
  if (it == ledger_.end()) {  // its request has not reached us yet
    it = ledger_.emplace(d.task_id, LedgerEntry{d.requirements}).first;
    order_.push_back(d.task_id);
    decided_unrequested_.insert(d.task_id);
    ++counters_.tasks_published;
  }
  LedgerEntry& e = it->second;
  if (e.state == TaskState::Succeeded || e.state == TaskState::Failed)
    return reject(Rejection::Stale);
  if (e.state == TaskState::Assigned) {
    if (d.sequence_number <= e.sequence) return reject(Rejection::Duplicate);
    reallocated(d.task_id, d.assignee, d.agreed, d.sequence_number,
                now);  // by the active coordinator
  } else {
    queue_.erase(std::remove(queue_.begin(), queue_.end(), d.task_id), queue_.end());
    ++(d.agreed ? counters_.agreements : counters_.disagreements);
    decided(d.task_id, d.assignee, d.agreed, d.sequence_number, now);
  }
  if (auto early = early_outcomes_.find(d.task_id); early != early_outcomes_.end()) {
    const Outcome o = early->second;
    early_outcomes_.erase(early);
    Output none;
    on_outcome(o, now, none);
  }
  return std::nullopt;
}

void Coordination::take_over(double now, Output& out) {
  if (role_ == Role::Active) return;
  role_ = Role::Active;
  sequence_ += kTakeOverSequenceGap;
  // An outcome whose decision never reached us: its sender was evidently the assignee (the
  // predecessor died while publishing the decision). Recorded as that decision, then applied.
  for (const auto& [id, o] : early_outcomes_) {
    auto it = ledger_.find(id);
    if (it == ledger_.end() || o.agent >= assigned_.size()) continue;  // unknown: nothing to finish
    queue_.erase(std::remove(queue_.begin(), queue_.end(), id), queue_.end());
    decided(id, o.agent, false, it->second.sequence, now);
    Output none;
    on_outcome(o, now, none);
  }
  early_outcomes_.clear();
  for (std::uint64_t id : order_) {
    LedgerEntry& e = ledger_.at(id);
    const Assignment decision{id, e.assignee, e.requirements, e.agreed, e.sequence, e.arrival};
    if (e.state == TaskState::Assigned) {
      out.assignments.push_back(decision);
    } else if (e.state == TaskState::Deciding) {
      e.state = TaskState::Queued;
    } else if (e.state == TaskState::Succeeded || e.state == TaskState::Failed) {
      // The results of its predecessor died with its writer: late joiners get them from us.
      out.results.push_back({decision, e.state == TaskState::Succeeded, e.missed});
    }
  }
  deciding_.reset();
  for (auto& a : answers_) a.reset();
  advance(now, out);
}

void Coordination::restore(const std::vector<LedgerRecord>& saved, double now, Output& out) {
  for (const LedgerRecord& r : saved) {
    const std::uint64_t id = r.task_id;
    if (ledger_.count(id) || forgotten_.ids.contains(id) || r.entry.assignee >= assigned_.size())
      continue;
    LedgerEntry& e = ledger_.emplace(id, r.entry).first->second;
    order_.push_back(id);
    decided_unrequested_.insert(id);  // its request will come again (TRANSIENT_LOCAL)
    ++counters_.tasks_published;
    sequence_ = std::max(sequence_, e.sequence);
    const Assignment decision{id, e.assignee, e.requirements, e.agreed, e.sequence, e.arrival};
    switch (e.state) {
      case TaskState::Queued:
      case TaskState::Deciding:
        e.state = TaskState::Queued;
        queue_.push_back(id);
        break;
      case TaskState::Assigned:
        ++assigned_[e.assignee];
        ++in_flight_;
        in_flight_tasks_.insert(id);
        ++(e.agreed ? counters_.agreements : counters_.disagreements);
        if (role_ == Role::Active) out.assignments.push_back(decision);
        break;
      case TaskState::Succeeded:
      case TaskState::Failed: {
        const bool success = e.state == TaskState::Succeeded;
        replicate({decision, success, e.missed}, out);  // learned again, in the ledger's order
        ++assigned_[e.assignee];
        ++counters_.tasks_completed;
        if (scenario_.open_ended()) finished_.push_back(id);
        if (success) ++counters_.successes;
        if (e.missed) ++counters_.missed;
        ++(e.agreed ? counters_.agreements : counters_.disagreements);
        if (role_ == Role::Active)
          out.results.push_back(
              {decision, success, e.missed});  // its writer's history died with it
        break;
      }
    }
  }
  sequence_ += kTakeOverSequenceGap;
  advance(now, out);
}

double task_reward(const Scenario& scenario, const LedgerEntry& e) {
  const double reward = e.state == TaskState::Succeeded ? scenario.reward.success(e.requirements)
                                                        : scenario.reward.failure(e.requirements);
  return reward - scenario.agents[e.assignee].cost(e.requirements);
}

void Coordination::forget_finished(std::size_t keep) {
  if (finished_.size() <= keep) return;
  for (; finished_.size() > keep; finished_.pop_front()) {
    const auto it = ledger_.find(finished_.front());
    if (it == ledger_.end()) continue;
    const LedgerEntry& e = it->second;
    forgotten_.ids.insert(it->first);
    ++forgotten_.tasks[e.assignee];
    if (e.state == TaskState::Succeeded) ++forgotten_.successes[e.assignee];
    forgotten_.reward += task_reward(scenario_, e);
    decided_unrequested_.erase(it->first);
    ledger_.erase(it);
  }
  order_.erase(std::remove_if(order_.begin(), order_.end(),
                              [this](std::uint64_t id) { return !ledger_.count(id); }),
               order_.end());
}

std::size_t Coordination::held() const {
  return ledger_.size() + order_.size() + queue_.size() + in_flight_tasks_.size() +
         early_outcomes_.size() + decided_unrequested_.size() + changed_.size() + finished_.size() +
         forgotten_.ids.ranges();
}

std::vector<std::uint64_t> Coordination::take_changed() {
  std::vector<std::uint64_t> ids;
  std::set<std::uint64_t> seen;
  for (std::uint64_t id : changed_) {
    if (seen.insert(id).second) ids.push_back(id);
  }
  changed_.clear();
  return ids;
}

std::vector<LedgerRecord> Coordination::records(const std::vector<std::uint64_t>& ids) const {
  std::vector<LedgerRecord> out;
  out.reserve(ids.size());
  for (std::uint64_t id : ids) {
    if (auto it = ledger_.find(id); it != ledger_.end()) out.push_back({id, it->second});
  }
  return out;
}

}  // namespace trustalloc
