#include "trustalloc/core/team_beliefs.hpp"

#include "trustalloc/core/allocation.hpp"

namespace trustalloc {

std::size_t Scenario::agent_index(const std::string& id) const {
  for (std::size_t a = 0; a < agents.size(); ++a) {
    if (agents[a].id == id) return a;
  }
  return agents.size();
}

TrustModelSpec trustor_model(const Scenario& scenario, AgentIndex trustor, AgentIndex trustee) {
  const AgentSpec& judge = scenario.agents[trustor];
  if (judge.judgement) return *judge.judgement;
  if (judge.kind == AgentKind::Human && scenario.team.humans_use_natural_trust) {
    return TrustModelSpec::natural_trust(scenario.team.natural);
  }
  return scenario.agents[trustee].model;
}

std::vector<bool> observed_peers(const Scenario& scenario, AgentIndex trustor) {
  std::vector<bool> observed(scenario.agents.size(), true);
  if (const auto& only = scenario.agents[trustor].observes) {
    observed.assign(scenario.agents.size(), false);
    for (const auto& id : *only) {
      const std::size_t peer = scenario.agent_index(id);
      if (peer < observed.size()) observed[peer] = true;
    }
  }
  observed[trustor] = true;
  return observed;
}

std::vector<std::vector<TrustModelSpec>> trustor_models(const Scenario& scenario) {
  std::vector<std::vector<TrustModelSpec>> specs(scenario.agents.size());
  for (AgentIndex trustor = 0; trustor < scenario.agents.size(); ++trustor) {
    for (AgentIndex trustee = 0; trustee < scenario.agents.size(); ++trustee) {
      specs[trustor].push_back(trustor_model(scenario, trustor, trustee));
    }
  }
  return specs;
}

Preference preference_from(const Scenario& scenario, AgentIndex trustor,
                           const std::vector<TrustModelSpec>& models,
                           const std::vector<Bounds>& beliefs, std::uint64_t task_id,
                           const Vector& requirements, const std::vector<int>& assigned,
                           const std::vector<Forecast>& work) {
  const double rs = scenario.reward.success(requirements);
  const double rf = scenario.reward.failure(requirements);
  const std::size_t n = scenario.agents.size();
  Preference p;
  p.task_id = task_id;
  p.agent = trustor;
  p.expected_rewards.resize(n);
  std::vector<Candidate> candidates(n);
  for (AgentIndex a = 0; a < n; ++a) {
    const double tau =
        work.empty()
            ? trust_of(models[a], beliefs[a], requirements)
            : effective_trust(work[a], scenario.time->capacity, requirements,
                              [&](const Vector& x) { return trust_of(models[a], beliefs[a], x); });
    p.expected_rewards[a] =
        expected_total_reward(tau, rs, rf, scenario.agents[a].cost(requirements));
    if (!work.empty() && scenario.time->time_price > 0)  // the task claims d₀ of the agent's time
      p.expected_rewards[a] -=
          scenario.time->time_price * nominal_duration(scenario, a, requirements);
    candidates[a] = {p.expected_rewards[a], assigned[a], scenario.agents[a].kind};
  }
  if (work.empty()) {
    p.preferred = allocate(candidates, scenario.tolerance).agent;
    return p;
  }
  std::vector<CapacityState> at_start(n);
  std::vector<double> d0(n);
  for (AgentIndex a = 0; a < n; ++a) {
    at_start[a] = work[a].mean();
    d0[a] = nominal_duration(scenario, a, requirements);
  }
  p.preferred =
      allocate_with_capacity(candidates, at_start, d0, *scenario.time, scenario.tolerance).agent;
  return p;
}

negotiation::Context decision_context(const Scenario& scenario, const std::vector<int>& assigned) {
  negotiation::Context context;
  for (const auto& a : scenario.agents) context.kinds.push_back(a.kind);
  context.assigned = assigned;
  context.tolerance = scenario.tolerance;
  return context;
}

BeliefApply apply_update(const BeliefUpdate& update, BeliefSnapshot& held) {
  if (update.version < held.version) return BeliefApply::Stale;
  if (update.full) {
    held.beliefs.resize(update.beliefs.size());
    held.observations.resize(update.beliefs.size());
  } else if (update.base_version > held.version) {
    return BeliefApply::Gap;
  }
  for (const auto& b : update.beliefs) {
    if (b.peer >= held.beliefs.size()) continue;  // checked by libs/dds before it gets here
    held.beliefs[b.peer] = b.bounds;
    held.observations[b.peer] = b.observations;
  }
  held.agent = update.agent;
  held.version = update.version;
  return BeliefApply::Applied;
}

BeliefUpdate full_update(const BeliefSnapshot& snapshot) {
  BeliefUpdate u;
  u.agent = snapshot.agent;
  u.version = snapshot.version;
  u.full = true;
  for (AgentIndex p = 0; p < snapshot.beliefs.size(); ++p) {
    u.beliefs.push_back(
        {p, snapshot.beliefs[p], p < snapshot.observations.size() ? snapshot.observations[p] : 0});
  }
  return u;
}

TeamBeliefs::TeamBeliefs(const Scenario& scenario, AgentIndex trustor)
    : scenario_(scenario), trustor_(trustor), changed_(scenario.agents.size(), false) {
  for (AgentIndex a = 0; a < scenario.agents.size(); ++a) {
    specs_.push_back(trustor_model(scenario, trustor, a));
    models_.emplace_back(scenario.agents[a].belief, specs_.back());
  }
}

void TeamBeliefs::observe(AgentIndex trustee, const Vector& requirements, bool success) {
  models_[trustee].observe(requirements, success);
  changed_[trustee] = true;
  ++version_;
}

Preference TeamBeliefs::preference(std::uint64_t task_id, const Vector& requirements,
                                   const std::vector<int>& assigned) const {
  Preference p = preference_from(scenario_, trustor_, specs_, snapshot().beliefs, task_id,
                                 requirements, assigned);
  p.belief_version = version_;
  return p;
}

BeliefSnapshot TeamBeliefs::snapshot() const {
  BeliefSnapshot s;
  s.agent = trustor_;
  s.version = version_;
  for (const auto& m : models_) {
    s.beliefs.push_back(m.bounds());
    s.observations.push_back(static_cast<std::uint64_t>(m.observations()));
  }
  return s;
}

BeliefUpdate TeamBeliefs::take_update(bool full) {
  BeliefUpdate u;
  u.agent = trustor_;
  u.version = version_;
  u.full = full;
  u.base_version = published_;
  for (AgentIndex p = 0; p < models_.size(); ++p) {
    if (full || changed_[p]) {
      u.beliefs.push_back(
          {p, models_[p].bounds(), static_cast<std::uint64_t>(models_[p].observations())});
    }
  }
  changed_.assign(models_.size(), false);
  published_ = version_;
  return u;
}

BeliefUpdate TeamBeliefs::beliefs_of(const std::vector<AgentIndex>& peers) const {
  BeliefUpdate u;
  u.agent = trustor_;
  u.version = version_;
  u.full = false;
  u.base_version = version_;
  std::vector<bool> seen(models_.size(), false);
  for (AgentIndex p : peers) {
    if (p >= models_.size() || seen[p]) continue;
    seen[p] = true;
    u.beliefs.push_back(
        {p, models_[p].bounds(), static_cast<std::uint64_t>(models_[p].observations())});
  }
  return u;
}

}  // namespace trustalloc
