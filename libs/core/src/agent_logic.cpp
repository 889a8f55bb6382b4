#include "trustalloc/core/agent_logic.hpp"

#include "trustalloc/core/limits.hpp"

#include <algorithm>

namespace trustalloc {

AgentLogic::AgentLogic(const Scenario& scenario, AgentIndex self)
    : scenario_(scenario),
      self_(self),
      beliefs_(scenario, self),
      assigned_(scenario.agents.size(), 0),
      observed_(observed_peers(scenario, self)),
      specs_(trustor_models(scenario)[self]),
      strategy_(negotiation::make_strategy(scenario.team.negotiation.strategy)) {}

std::optional<Rejection> AgentLogic::reject(Rejection r) {
  ++rejected_[static_cast<int>(r)];
  return r;
}

std::uint64_t AgentLogic::rejected_total() const {
  std::uint64_t n = 0;
  for (auto r : rejected_) n += r;
  return n;
}

std::optional<Rejection> AgentLogic::on_announcement(const TaskAnnouncement& a, Output& out) {
  if (!a.ask || forgotten_.contains(a.task_id)) return std::nullopt;
  // Asked again before we could answer (a new coordinator re-announces what it took over): the
  // answer under way serves both.
  if (pending_answers_.count(a.task_id)) return std::nullopt;
  pending_answers_.emplace(a.task_id, a);
  answer_ready(out);
  return std::nullopt;
}

void AgentLogic::execute(const Assignment& a, Output& out) {
  if (a.outcomes_before > beliefs_.version()) {
    // A result it was decided on is still on its way. (Bounded: a decision dropped here is
    // executed when the coordinator publishes it again, at once.)
    if (early_decisions_.size() >= kMaxWaitingOutcomes)
      early_decisions_.erase(early_decisions_.begin());
    early_decisions_.push_back(a);
    return;
  }
  out.to_execute.push_back(a);
}

namespace {

// Takes out of `waiting`, in order, every entry whose results this agent has all learned
// (`needed(entry)` ≤ `version`) and hands it to `act`.
template <class Container, class Needed, class Act>
void release(Container& waiting, std::uint64_t version, Needed needed, Act act) {
  for (auto it = waiting.begin(); it != waiting.end();) {
    if (needed(*it) > version) {
      ++it;
      continue;
    }
    auto entry = std::move(*it);
    it = waiting.erase(it);
    act(entry);
  }
}

}  // namespace

void AgentLogic::answer_ready(Output& out) {
  const std::uint64_t v = beliefs_.version();
  release(
      early_decisions_, v, [](const Assignment& a) { return a.outcomes_before; },
      [&](const Assignment& a) {
        if (holds(a.task_id) &&
            known_.at(a.task_id).assignment.sequence_number == a.sequence_number)
          out.to_execute.push_back(a);  // (not when it was taken from us meanwhile)
      });
  release(
      early_calls_, v, [](const auto& c) { return c.second.outcomes_before; },
      [&](const auto& c) {
        if (!known_.count(c.first)) answer_call(c.second, out);  // (decided meanwhile: no answer)
      });
  release(
      pending_answers_, v, [](const auto& a) { return a.second.outcomes_before; },
      [&](const auto& a) {
        out.preferences.push_back(beliefs_.preference(a.first, a.second.requirements, assigned_));
      });
}

std::optional<Rejection> AgentLogic::on_assignment(const Assignment& a, Output& out) {
  if (forgotten_.contains(a.task_id)) return std::nullopt;  // final long ago
  if (auto it = known_.find(a.task_id); it != known_.end()) {
    Known& k = it->second;
    // The decision we hold, delivered again (a coordinator taking over publishes every decision
    // in force): nothing to do.
    if (k.holds(a)) {
      if (k.direct_first) {  // the broadcast of what we heard directly: the same news
        k.direct_first = false;
        return std::nullopt;
      }
      if (a.assignee == self_ && k.refused) {  // the coordinator did not hear our refusal
        out.to_republish.push_back({a.task_id, self_, false, true});
        return std::nullopt;
      }
      if (a.assignee == self_ && k.outcome_seen) {
        if (auto u = unconfirmed_.find(a.task_id); u != unconfirmed_.end()) {
          out.to_republish.push_back(u->second);
        }
      }
      return std::nullopt;
    }
    // A reallocation (a later decision about an unfinished task) supersedes the earlier one.
    if (a.sequence_number <= k.assignment.sequence_number || k.outcome_seen)
      return reject(Rejection::Duplicate);
    const bool was_mine = k.assignment.assignee == self_ && !k.refused;
    k.refused = false;
    --assigned_[k.assignment.assignee];
    ++assigned_[a.assignee];
    k.assignment = a;
    out.accepted.push_back(a);
    if (was_mine && a.assignee != self_) --load_;  // taken from us: not ours to finish any more
    if (!was_mine && a.assignee == self_) {
      ++load_;
      execute(a, out);
    }
    return std::nullopt;
  }
  known_.emplace(a.task_id, Known{a, false, std::nullopt});
  out.accepted.push_back(a);
  ++assigned_[a.assignee];
  if (a.assignee == self_) {
    ++load_;
    execute(a, out);
  }
  // Once decided, a pending question or negotiation about this task has no use any more.
  pending_answers_.erase(a.task_id);
  parties_.erase(a.task_id);
  early_calls_.erase(a.task_id);
  auto early = early_.find(a.task_id);
  if (early != early_.end()) {
    const Outcome o = early->second;
    early_.erase(early);
    on_outcome(o, out);
  }
  return std::nullopt;
}

std::optional<Rejection> AgentLogic::on_direct_assignment(const Assignment& a, Output& out) {
  if (a.assignee != self_) return reject(Rejection::NotAssignee);
  if (forgotten_.contains(a.task_id)) return std::nullopt;
  if (auto it = known_.find(a.task_id); it != known_.end() && it->second.holds(a)) {
    return std::nullopt;  // the broadcast came first
  }
  const auto r = on_assignment(a, out);
  if (!r) known_.at(a.task_id).direct_first = true;
  return r;
}

std::optional<Rejection> AgentLogic::on_outcome(const Outcome& o, Output& out) {
  if (forgotten_.contains(o.task_id)) return std::nullopt;
  auto it = known_.find(o.task_id);
  if (it == known_.end()) {
    if (early_.count(o.task_id)) return reject(Rejection::Duplicate);
    if (early_.size() >= kMaxWaitingOutcomes) return reject(Rejection::UnknownTask);
    early_.emplace(o.task_id, o);
    return std::nullopt;
  }
  Known& k = it->second;
  if (o.agent != k.assignment.assignee) return reject(Rejection::NotAssignee);
  // The assignee's own word after the ledger's (the result overtook it): the same fact.
  if (k.from_result == o.success) {
    k.from_result.reset();
    return std::nullopt;
  }
  if (k.outcome_seen) return reject(Rejection::Duplicate);
  // Our own outcomes are learned from in complete(); one claiming to be ours is forged.
  if (o.agent == self_) return reject(Rejection::NotAssignee);
  learn(k, o.success && !o.missed, out, !o.missed);
  return std::nullopt;
}

std::optional<Rejection> AgentLogic::on_result(const TaskResult& r, Output& out) {
  const Assignment& d = r.decision;
  if (d.assignee >= assigned_.size()) return reject(Rejection::UnknownAgent);
  if (forgotten_.contains(d.task_id)) return std::nullopt;  // learned long ago
  auto it = known_.find(d.task_id);
  const bool heard = it != known_.end();
  if (!heard) {  // the decision never reached us: take it from the result
    it = known_.emplace(d.task_id, Known{d, false, std::nullopt}).first;
    ++assigned_[d.assignee];
    out.accepted.push_back(d);
    pending_answers_.erase(d.task_id);
    parties_.erase(d.task_id);
    early_calls_.erase(d.task_id);
    early_.erase(d.task_id);
  }
  Known& k = it->second;
  unconfirmed_.erase(d.task_id);
  if (k.outcome_seen) {  // learned already: results repeat outcomes
    finished(k);
    return std::nullopt;
  }
  if (heard && d.sequence_number < k.assignment.sequence_number) return reject(Rejection::Stale);
  // In hand until now; final in the ledger, so not ours to finish or report any more.
  if (heard && k.assignment.assignee == self_) --load_;
  if (d.sequence_number > k.assignment.sequence_number) {  // a reallocation we did not hear
    --assigned_[k.assignment.assignee];
    ++assigned_[d.assignee];
    k.assignment = d;
    out.accepted.push_back(d);
  }
  k.from_result = r.success;
  learn(k, r.success, out, !r.missed);
  finished(k);
  return std::nullopt;
}

void AgentLogic::finished(Known& k) {
  if (k.final || !scenario_.open_ended()) return;
  k.final = true;
  finished_.push_back(k.assignment.task_id);
  for (; finished_.size() > kOpenEndedKeptTasks; finished_.pop_front()) {
    forgotten_.insert(finished_.front());
    known_.erase(finished_.front());
  }
}

std::size_t AgentLogic::held() const {
  return known_.size() + early_.size() + pending_answers_.size() + parties_.size() +
         early_calls_.size() + early_decisions_.size() + unconfirmed_.size() + finished_.size() +
         forgotten_.ranges();
}

Outcome AgentLogic::complete(std::uint64_t task_id, bool success, Output& out) {
  auto it = known_.find(task_id);
  if (it == known_.end()) return {task_id, self_, success};  // (final long ago: not ours)
  Known& k = it->second;
  if (!k.outcome_seen && k.assignment.assignee == self_) {  // (not when it was taken from us)
    --load_;
    ++executed_;
    if (success) ++successes_;
    unconfirmed_[task_id] = {task_id, self_, success};
    learn(k, success, out);
  }
  return {task_id, self_, success};
}

Outcome AgentLogic::miss(std::uint64_t task_id, Output& out) {
  const Outcome missed{task_id, self_, false, false, true};
  auto it = known_.find(task_id);
  if (it == known_.end()) return missed;
  Known& k = it->second;
  if (!k.outcome_seen && k.assignment.assignee == self_) {
    --load_;
    unconfirmed_[task_id] = missed;
    learn(k, false, out, false);
  }
  return missed;
}

Outcome AgentLogic::refuse(std::uint64_t task_id) {
  auto it = known_.find(task_id);
  if (it == known_.end()) return {task_id, self_, false, true};
  Known& k = it->second;
  if (!k.outcome_seen && k.assignment.assignee == self_ && !k.refused) {
    k.refused = true;
    --load_;
  }
  return {task_id, self_, false, true};
}

std::vector<Outcome> AgentLogic::unconfirmed() const {
  std::vector<Outcome> out;
  for (const auto& [id, outcome] : unconfirmed_) out.push_back(outcome);
  return out;
}

void AgentLogic::restore(const std::vector<Assignment>& accepted,
                         const std::vector<LearnedOutcome>& learned, Output& out) {
  Output replay;
  for (const auto& a : accepted) on_assignment(a, replay);
  for (const auto& l : learned) {
    if (l.own) {
      if (l.missed) {
        miss(l.task_id, replay);
      } else {
        complete(l.task_id, l.success, replay);
      }
    } else if (auto k = known_.find(l.task_id); k != known_.end() && !k->second.outcome_seen) {
      // The journal is ours: no checks of a peer's word.
      learn(k->second, l.success, replay, !l.missed);
    }
  }
  // Own tasks still in hand when the previous incarnation stopped: execute them now.
  for (const auto& a : accepted) {
    const Known& k = known_.at(a.task_id);
    if (a.assignee == self_ && !k.outcome_seen) out.to_execute.push_back(a);
  }
  out.beliefs_changed = true;
}

std::optional<Rejection> AgentLogic::on_negotiation_call(const negotiation::Call& call,
                                                         Output& out) {
  if (known_.count(call.task_id) || forgotten_.contains(call.task_id))
    return reject(Rejection::Stale);                // decided already
  if (call.outcomes_before > beliefs_.version()) {  // the latest result is still on its way
    if (early_calls_.size() >= kMaxNegotiations && !early_calls_.count(call.task_id))
      early_calls_.erase(early_calls_.begin());
    early_calls_.insert_or_assign(call.task_id, call);
    return std::nullopt;
  }
  return answer_call(call, out);
}

std::optional<Rejection> AgentLogic::answer_call(const negotiation::Call& call, Output& out) {
  // Not a party: counted as agreeing (docs/negotiation.md, "Who takes part"); nothing to say.
  if (std::find(call.parties.begin(), call.parties.end(), self_) == call.parties.end())
    return std::nullopt;
  // Round 1 opens a negotiation: one under way for this task was given up (its coordinator is
  // gone) and this party starts afresh.
  if (call.round == 1) parties_.erase(call.task_id);
  auto it = parties_.find(call.task_id);
  if (it == parties_.end()) {
    if (parties_.size() >= kMaxNegotiations) parties_.erase(parties_.begin());
    const negotiation::Context context = decision_context(scenario_, assigned_);
    const BeliefSnapshot own = beliefs_.snapshot();
    // By value: the party outlives nothing of this object but the scenario.
    auto evaluate = [&scenario = scenario_, self = self_, specs = specs_, task = call.task_id,
                     requirements = call.requirements,
                     assigned = assigned_](const std::vector<Bounds>& b) {
      return preference_from(scenario, self, specs, b, task, requirements, assigned)
          .expected_rewards;
    };
    it = parties_
             .emplace(call.task_id,
                      negotiation::Party(self_, context, *strategy_, evaluate,
                                         negotiation::Evidence{own.beliefs, own.observations}))
             .first;
  }
  out.replies.push_back(it->second.on_call(call));
  return std::nullopt;
}

// `evidence` false (a missed task): processed and counted in the version, not learned from.
void AgentLogic::learn(Known& task, bool success, Output& out, bool evidence) {
  task.outcome_seen = true;
  const AgentIndex assignee = task.assignment.assignee;
  const bool observed = evidence && observes(assignee);
  out.learned.push_back({task.assignment.task_id, assignee, task.assignment.requirements, success,
                         assignee == self_, observed, !evidence});
  if (observed) {
    beliefs_.observe(task.assignment.assignee, task.assignment.requirements, success);
  } else {
    beliefs_.skip();  // processed, not learned from: partial observation
  }
  out.beliefs_changed = true;
  answer_ready(out);
}

}  // namespace trustalloc
