#include "trustalloc/core/team_simulation.hpp"

#include "trustalloc/core/simulation.hpp"

#include <algorithm>
#include <limits>

namespace trustalloc {

TeamSimulation::TeamSimulation(const Scenario& s, std::uint64_t sd)
    : scenario(s), seed(sd), coordinator(s) {
  agents.reserve(s.agents.size());
  for (AgentIndex a = 0; a < s.agents.size(); ++a) agents.emplace_back(s, a);
  for (auto& agent : agents) wire.push_back(agent.take_belief_update(true));
  if (!s.time) return;
  shift = draw_shift_inputs(s, 0, seed);
  work.reserve(s.agents.size());
  for (AgentIndex a = 0; a < s.agents.size(); ++a) {
    work.emplace_back(s, a, shift.people[a], CapacityFilter::Mode::Person,
                      shift_filter_seed(seed, 0, a), shift_report_seed(seed, 0, a));
  }
}

void TeamSimulation::work_until(AgentIndex a, double t) {
  AgentLogic& agent = agents[a];
  AgentLogic::Output out;
  work[a].advance(t, agent.beliefs().model(a), [&](const ExecutionEvent& e) {
    const std::uint64_t id = e.run.job.task;
    Outcome o;
    if (e.kind == ExecutionEvent::Kind::Finished) {
      o = agent.complete(id, e.run.success, out);
      o.capacity = work[a].report_after(e);
    } else if (e.kind == ExecutionEvent::Kind::Missed) {
      o = agent.miss(id, out);
    } else {
      return;
    }
    o.finished = e.at;
    wire.push_back(o);
  });
  send(agent, out);
}

double TeamSimulation::next_event(AgentIndex a) const {
  const ExecutionQueue& q = work[a].queue();
  if (q.running()) return q.running()->finish;
  if (!q.queue().empty()) return std::max(q.free_since(), q.queue().front().arrival);
  return std::numeric_limits<double>::infinity();
}

void TeamSimulation::settle() {
  for (;;) {  // the earliest event first, and what it causes, up to the minute reached
    AgentIndex first = 0;
    double at = std::numeric_limits<double>::infinity();
    for (AgentIndex a = 0; a < agents.size(); ++a) {
      if (next_event(a) < at) at = next_event(a), first = a;
    }
    if (at > minute || at == std::numeric_limits<double>::infinity()) return;
    work_until(first, at);
    pump();
  }
}

void TeamSimulation::send(const Coordination::Output& out) {
  for (const auto& a : out.announcements) wire.push_back(a);
  for (const auto& a : out.assignments) wire.push_back(a);
  for (const auto& c : out.calls) wire.push_back(c);
  for (const auto& t : out.transcripts) transcripts.push_back(t);
  for (const auto& r : out.results) wire.push_back(r);
}

void TeamSimulation::send(AgentLogic& agent, AgentLogic::Output& out) {
  for (const auto& p : out.preferences) wire.push_back(p);
  for (const auto& r : out.replies) wire.push_back(r);
  for (const auto& task : out.to_execute) {
    if (scenario.time) {  // into the queue: done (or missed) as the shift goes on
      work[agent.self()].push({task.task_id, task.requirements, task.arrival,
                               shift_duration_draw(seed, 0, task.task_id),
                               outcome_draw(seed, 0, task.task_id)});
      continue;
    }
    const double p = scenario.outcome.success_probability(
        scenario.agents[agent.self()].capabilities, task.requirements);
    const bool success = outcome_draw(seed, 0, task.task_id) <= p;
    AgentLogic::Output after;
    wire.push_back(agent.complete(task.task_id, success, after));
    out.beliefs_changed = out.beliefs_changed || after.beliefs_changed;
    for (const auto& pref : after.preferences) wire.push_back(pref);
  }
  if (out.beliefs_changed) wire.push_back(agent.take_belief_update(false));
  if (scenario.time && !out.to_execute.empty()) work_until(agent.self(), minute);  // may start
}

void TeamSimulation::pump() {
  while (!wire.empty()) {
    Message m = wire.front();
    wire.pop_front();
    Coordination::Output c;
    if (auto* t = std::get_if<TaskRequest>(&m)) coordinator.on_task(*t, now, c);
    if (auto* u = std::get_if<BeliefUpdate>(&m)) coordinator.on_beliefs(*u, now, c);
    if (auto* p = std::get_if<Preference>(&m)) coordinator.on_preference(*p, now, c);
    if (auto* o = std::get_if<Outcome>(&m)) coordinator.on_outcome(*o, now, c);
    if (auto* r = std::get_if<negotiation::Reply>(&m)) coordinator.on_negotiation_reply(*r, now, c);
    send(c);
    for (auto& agent : agents) {
      AgentLogic::Output out;
      if (auto* a = std::get_if<TaskAnnouncement>(&m)) agent.on_announcement(*a, out);
      if (auto* a = std::get_if<Assignment>(&m)) agent.on_assignment(*a, out);
      if (auto* call = std::get_if<negotiation::Call>(&m)) agent.on_negotiation_call(*call, out);
      if (auto* r = std::get_if<TaskResult>(&m)) agent.on_result(*r, out);
      send(agent, out);
    }
    if (auto* a = std::get_if<Assignment>(&m)) decisions.push_back(*a);
    if (auto* r = std::get_if<TaskResult>(&m)) results.push_back(*r);
  }
}

void TeamSimulation::run() {
  if (scenario.time) {
    for (std::size_t k = 0; k < shift.tasks.size(); ++k) {
      minute = shift.arrivals[k];
      settle();
      wire.push_back(TaskRequest{k, shift.tasks[k], minute});
      pump();
    }
    minute = std::numeric_limits<double>::infinity();
    settle();
    return;
  }
  TaskGenerator generator = scenario.tasks;
  Rng rng(task_stream_seed(seed, 0));
  for (int t = 0; t < scenario.tasks_per_run; ++t) {
    wire.push_back(TaskRequest{static_cast<std::uint64_t>(t), generator.next(rng)});
  }
  pump();
}

double team_total_reward(const Scenario& scenario, const Coordination& coordination) {
  double total = coordination.forgotten().reward;  // an open-ended team's older tasks
  for (std::uint64_t id : coordination.order()) {
    const LedgerEntry* e = coordination.entry(id);
    if (e->state == TaskState::Succeeded || e->state == TaskState::Failed)
      total += task_reward(scenario, *e);
  }
  return total;
}

}  // namespace trustalloc
