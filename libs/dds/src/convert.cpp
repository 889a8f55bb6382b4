#include "convert.hpp"

#include "trustalloc/core/limits.hpp"
#include "trustalloc/dds/topics.hpp"

#include <algorithm>
#include <cmath>

namespace trustalloc::dds {
namespace {

std::vector<double> to_std(const Vector& v) {
  return {v.data(), v.data() + v.size()};
}

// Names as the IDL's bounded strings (string<64>, longer ones cut), at most 64.
std::vector<eprosima::fastrtps::fixed_string<64>> names(const std::vector<std::string>& in) {
  std::vector<eprosima::fastrtps::fixed_string<64>> out;
  for (std::size_t k = 0; k < std::min<std::size_t>(in.size(), 64); ++k) out.emplace_back(in[k]);
  return out;
}

msg::LinearForm form(const LinearForm& f) {
  msg::LinearForm out;
  out.weights(to_std(f.weights));
  out.bias(f.bias);
  return out;
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// A minute of the shift (an arrival): finite and not before the shift began.
std::optional<Rejection> check_minute(double minute) {
  if (!std::isfinite(minute)) return Rejection::NotFinite;
  if (minute < 0) return Rejection::OutOfRange;
  return std::nullopt;
}

// A person's workload, fatigue and its spread: each finite, in [0, 1].
std::optional<Rejection> check_capacity(double u, double f, double f_sd) {
  for (double v : {u, f, f_sd}) {
    if (!std::isfinite(v)) return Rejection::NotFinite;
    if (v < 0 || v > 1) return Rejection::OutOfRange;
  }
  return std::nullopt;
}

}  // namespace

Converter::Converter(const Scenario& team, std::uint64_t incarnation)
    : team_(team), incarnation_(incarnation) {
  for (AgentIndex a = 0; a < team.agents.size(); ++a) ids_[team.agents[a].id] = a;
}

std::optional<AgentIndex> Converter::index(const std::string& id) const {
  auto it = ids_.find(id);
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

std::optional<Rejection> Converter::check_point(const std::vector<double>& v, Vector& out) const {
  if (static_cast<int>(v.size()) != team_.dimensions) return Rejection::WrongDimension;
  if (!all_finite(v)) return Rejection::NotFinite;
  for (double x : v) {
    if (x < 0.0 || x > 1.0) return Rejection::OutOfRange;
  }
  out = Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
  return std::nullopt;
}

// --- core → IDL ---------------------------------------------------------------------------

void Converter::to_idl(const TaskRequest& in, msg::TaskRequest& out) const {
  out.task_id(in.task_id);
  out.source_id(in.source);
  out.requirements(to_std(in.requirements));
  out.arrival(in.arrival);
}

void Converter::to_idl(const TaskAnnouncement& in, msg::TaskAnnouncement& out) const {
  out.task_id(in.task_id);
  out.requirements(to_std(in.requirements));
  out.reward_success(in.reward_success);
  out.reward_failure(in.reward_failure);
  out.outcomes_before(in.outcomes_before);
  out.ask(in.ask);
  out.coordinator_incarnation(incarnation_);
}

void Converter::to_idl(const Preference& in, msg::Preference& out) const {
  out.task_id(in.task_id);
  out.agent_id(team_.agents[in.agent].id);
  out.preferred(team_.agents[in.preferred].id);
  out.expected_rewards(in.expected_rewards);
  out.belief_version(in.belief_version);
}

void Converter::to_idl(const std::vector<Assignment>& in, msg::AssignmentBatch& out) const {
  std::vector<msg::AssignmentEntry> entries(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    entries[k].task_id(in[k].task_id);
    entries[k].assignee(team_.agents[in[k].assignee].id);
    entries[k].requirements(to_std(in[k].requirements));
    entries[k].agreed(in[k].agreed);
    entries[k].sequence_number(in[k].sequence_number);
    entries[k].arrival(in[k].arrival);
    entries[k].outcomes_before(in[k].outcomes_before);
  }
  out.coordinator_incarnation(incarnation_);
  out.entries(std::move(entries));
}

void Converter::to_idl(const std::vector<Outcome>& in, msg::OutcomeBatch& out) const {
  out.agent_id(in.empty() ? std::string() : team_.agents[in.front().agent].id);
  out.agent_incarnation(incarnation_);
  std::vector<msg::OutcomeEntry> entries(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    entries[k].task_id(in[k].task_id);
    entries[k].success(in[k].success);
    entries[k].refused(in[k].refused);
    entries[k].missed(in[k].missed);
    entries[k].finished(in[k].finished);
    if (const auto& c = in[k].capacity) {
      entries[k].capacity_known(true);
      entries[k].workload(c->u);
      entries[k].fatigue(c->f);
      entries[k].fatigue_sd(c->f_sd);
    }
  }
  out.entries(std::move(entries));
}

void Converter::to_idl(const BeliefUpdate& in, msg::BeliefUpdate& out) const {
  out.agent_id(team_.agents[in.agent].id);
  out.version(in.version);
  out.agent_incarnation(incarnation_);
  out.full(in.full);
  out.base_version(in.base_version);
  auto& beliefs = out.beliefs();
  beliefs.resize(in.beliefs.size());
  for (std::size_t k = 0; k < in.beliefs.size(); ++k) {
    const PeerBelief& b = in.beliefs[k];
    beliefs[k].peer_id(id_of(b.peer));
    beliefs[k].lower(to_std(b.bounds.lower));
    beliefs[k].upper(to_std(b.bounds.upper));
    beliefs[k].observations(b.observations);
  }
}

void Converter::to_idl(const AgentStatus& in, msg::AgentStatus& out) const {
  out.agent_id(team_.agents[in.agent].id);
  out.kind(to_string(team_.agents[in.agent].kind));
  out.agent_incarnation(in.incarnation);
  out.load(static_cast<std::uint32_t>(in.load));
  out.executed(in.executed);
  out.successes(in.successes);
  out.rejected_samples(in.rejected);
  out.capacity_known(in.capacity);
  out.workload(in.workload);
  out.fatigue(in.fatigue);
  out.fatigue_sd(in.fatigue_sd);
  out.clock_reached(in.clock_reached);
  out.outcomes_published(in.outcomes_published);
}

void Converter::to_idl(const CoordinatorStatus& in, msg::CoordinatorStatus& out) const {
  out.coordinator_id(in.coordinator_id);
  out.coordinator_incarnation(in.incarnation);
  out.tasks_published(in.tasks_published);
  out.tasks_completed(in.tasks_completed);
  out.tasks_pending(in.tasks_pending);
  out.rejected_samples(in.rejected);
  out.finished(in.finished);
  std::vector<std::string> wanted;
  for (AgentIndex a : in.beliefs_wanted) wanted.push_back(id_of(a));
  out.beliefs_wanted(wanted);
  out.clock(in.clock);
  out.latest_task(in.latest_task);
  std::vector<std::string> awaited;
  for (AgentIndex a : in.beliefs_awaited) awaited.push_back(id_of(a));
  out.beliefs_awaited(awaited);
}

// --- IDL → core, validated ------------------------------------------------------------------

Checked<TaskRequest> Converter::from_idl(const msg::TaskRequest& in) const {
  TaskRequest out;
  out.source = in.source_id().to_string();
  const auto& sources = team_.task_sources;
  if (std::find(sources.begin(), sources.end(), out.source) == sources.end())
    return Rejection::UnknownSource;
  out.task_id = in.task_id();
  if (auto r = check_point(in.requirements(), out.requirements)) return *r;
  if (auto r = check_minute(in.arrival())) return *r;
  out.arrival = in.arrival();
  return out;
}

Checked<TaskAnnouncement> Converter::from_idl(const msg::TaskAnnouncement& in) const {
  TaskAnnouncement out;
  out.task_id = in.task_id();
  if (auto r = check_point(in.requirements(), out.requirements)) return *r;
  if (!std::isfinite(in.reward_success()) || !std::isfinite(in.reward_failure())) {
    return Rejection::NotFinite;
  }
  out.reward_success = in.reward_success();
  out.reward_failure = in.reward_failure();
  out.outcomes_before = in.outcomes_before();
  out.ask = in.ask();
  return out;
}

Checked<Preference> Converter::from_idl(const msg::Preference& in) const {
  Preference out;
  out.task_id = in.task_id();
  const auto agent = index(in.agent_id().to_string());
  const auto preferred = index(in.preferred().to_string());
  if (!agent || !preferred) return Rejection::UnknownAgent;
  if (in.expected_rewards().size() != team_.agents.size()) return Rejection::WrongDimension;
  if (!all_finite(in.expected_rewards())) return Rejection::NotFinite;
  out.agent = *agent;
  out.preferred = *preferred;
  out.expected_rewards = in.expected_rewards();
  out.belief_version = in.belief_version();
  return out;
}

std::vector<Checked<Assignment>> Converter::from_idl(const msg::AssignmentBatch& in) const {
  std::vector<Checked<Assignment>> out;
  out.reserve(in.entries().size());
  for (const auto& e : in.entries()) {
    Assignment a;
    a.task_id = e.task_id();
    const auto assignee = index(e.assignee().to_string());
    if (!assignee) {
      out.emplace_back(Rejection::UnknownAgent);
      continue;
    }
    if (auto r = check_point(e.requirements(), a.requirements)) {
      out.emplace_back(*r);
      continue;
    }
    if (auto r = check_minute(e.arrival())) {
      out.emplace_back(*r);
      continue;
    }
    a.assignee = *assignee;
    a.agreed = e.agreed();
    a.sequence_number = e.sequence_number();
    a.arrival = e.arrival();
    a.outcomes_before = e.outcomes_before();
    out.emplace_back(std::move(a));
  }
  return out;
}

void Converter::to_idl(const std::vector<TaskResult>& in, msg::ResultBatch& out) const {
  std::vector<msg::ResultEntry> entries(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Assignment& d = in[k].decision;
    entries[k].task_id(d.task_id);
    entries[k].assignee(team_.agents[d.assignee].id);
    entries[k].requirements(to_std(d.requirements));
    entries[k].agreed(d.agreed);
    entries[k].sequence_number(d.sequence_number);
    entries[k].success(in[k].success);
    entries[k].missed(in[k].missed);
    entries[k].arrival(d.arrival);
  }
  out.coordinator_incarnation(incarnation_);
  out.entries(std::move(entries));
}

void Converter::to_idl(const TeamCard& in, msg::TeamDescription& out) const {
  out.coordinator_id(in.coordinator_id);
  out.protocol_version(kProtocolVersion);
  out.dimensions(static_cast<std::uint32_t>(team_.dimensions));
  out.dimension_names(names(team_.dimension_names));
  out.reward_success(form(team_.reward.success));
  out.reward_failure(form(team_.reward.failure));
  std::vector<msg::TeamMember> agents(team_.agents.size());
  for (std::size_t k = 0; k < agents.size(); ++k) {
    agents[k].agent_id(team_.agents[k].id);
    agents[k].kind(to_string(team_.agents[k].kind));
    agents[k].cost(form(team_.agents[k].cost));
  }
  out.agents(std::move(agents));
  out.task_sources(names(team_.task_sources));
  out.tasks_expected(static_cast<std::uint64_t>(team_.tasks_per_run));
}

Checked<HeardTeam> Converter::from_idl(const msg::TeamDescription& in) const {
  HeardTeam h;
  h.coordinator_id = in.coordinator_id().to_string();
  h.protocol_version = in.protocol_version();
  Scenario& t = h.team;
  const std::uint32_t n = in.dimensions();
  if (n < 1 || n > kMaxDimensions || in.agents().empty() || in.agents().size() > kMaxAgents)
    return Rejection::OutOfRange;
  t.name = "(described by " + h.coordinator_id + ")";
  t.dimensions = static_cast<int>(n);
  auto linear = [n](const msg::LinearForm& f, LinearForm& out) -> std::optional<Rejection> {
    if (f.weights().size() != n) return Rejection::WrongDimension;
    if (!all_finite(f.weights()) || !std::isfinite(f.bias())) return Rejection::NotFinite;
    out.weights = Eigen::Map<const Vector>(f.weights().data(), static_cast<Eigen::Index>(n));
    out.bias = f.bias();
    return std::nullopt;
  };
  if (auto r = linear(in.reward_success(), t.reward.success)) return *r;
  if (auto r = linear(in.reward_failure(), t.reward.failure)) return *r;
  for (const auto& name : in.dimension_names()) t.dimension_names.push_back(name.to_string());
  if (!t.dimension_names.empty() && t.dimension_names.size() != n) return Rejection::WrongDimension;
  for (const auto& m : in.agents()) {
    AgentSpec a;
    a.id = m.agent_id().to_string();
    const std::string kind = m.kind().to_string();
    if (kind != "human" && kind != "robot") return Rejection::OutOfRange;
    a.kind = kind == "human" ? AgentKind::Human : AgentKind::Robot;
    if (auto r = linear(m.cost(), a.cost)) return *r;
    a.capabilities = Vector::Zero(n);
    a.belief = Bounds::uninformed(static_cast<int>(n));
    t.agents.push_back(std::move(a));
  }
  t.task_sources.clear();
  for (const auto& s : in.task_sources()) t.task_sources.push_back(s.to_string());
  if (in.tasks_expected() > 10000000) return Rejection::OutOfRange;
  t.tasks_per_run = static_cast<int>(in.tasks_expected());
  return h;
}

std::vector<Checked<TaskResult>> Converter::from_idl(const msg::ResultBatch& in) const {
  std::vector<Checked<TaskResult>> out;
  out.reserve(in.entries().size());
  for (const auto& e : in.entries()) out.push_back(result(e));
  return out;
}

Checked<TaskResult> Converter::result(const msg::ResultEntry& in) const {
  TaskResult r;
  const auto assignee = index(in.assignee().to_string());
  if (!assignee) return Rejection::UnknownAgent;
  if (auto e = check_point(in.requirements(), r.decision.requirements)) return *e;
  r.decision.task_id = in.task_id();
  r.decision.assignee = *assignee;
  r.decision.agreed = in.agreed();
  r.decision.sequence_number = in.sequence_number();
  if (auto e = check_minute(in.arrival())) return *e;
  if (in.missed() && in.success()) return Rejection::OutOfRange;  // a missed task failed
  r.decision.arrival = in.arrival();
  r.success = in.success();
  r.missed = in.missed();
  return r;
}

std::vector<Checked<Outcome>> Converter::from_idl(const msg::OutcomeBatch& in) const {
  const auto agent = index(in.agent_id().to_string());
  if (!agent) return {Rejection::UnknownAgent};
  std::vector<Checked<Outcome>> out;
  out.reserve(in.entries().size());
  for (const auto& e : in.entries()) {
    if (e.missed() && (e.success() || e.refused())) {  // never executed, so neither
      out.emplace_back(Rejection::OutOfRange);
      continue;
    }
    if (auto r = check_minute(e.finished())) {
      out.emplace_back(*r);
      continue;
    }
    Outcome o{e.task_id(), *agent, e.success(), e.refused(), e.missed()};
    o.finished = e.finished();
    if (e.capacity_known()) {
      if (auto r = check_capacity(e.workload(), e.fatigue(), e.fatigue_sd())) {
        out.emplace_back(*r);
        continue;
      }
      o.capacity = CapacityReport{e.workload(), e.fatigue(), e.fatigue_sd()};
    }
    out.emplace_back(o);
  }
  return out;
}

Checked<BeliefUpdate> Converter::from_idl(const msg::BeliefUpdate& in) const {
  BeliefUpdate out;
  const auto agent = index(in.agent_id().to_string());
  if (!agent) return Rejection::UnknownAgent;
  out.agent = *agent;
  out.version = in.version();
  out.full = in.full();
  out.base_version = in.base_version();
  if (!out.full && out.base_version > out.version) return Rejection::OutOfRange;
  const std::size_t n = team_.agents.size();
  // Full: every member once (in any order; held in team order). A delta: each at most once.
  if (out.full ? in.beliefs().size() != n : in.beliefs().size() > n)
    return Rejection::WrongDimension;
  std::vector<bool> seen(n, false);
  out.beliefs.reserve(in.beliefs().size());
  for (const auto& peer : in.beliefs()) {
    const auto p = index(peer.peer_id().to_string());
    if (!p) return Rejection::UnknownAgent;
    if (seen[*p]) return Rejection::Duplicate;
    seen[*p] = true;
    PeerBelief b;
    b.peer = *p;
    if (auto r = check_point(peer.lower(), b.bounds.lower)) return *r;
    if (auto r = check_point(peer.upper(), b.bounds.upper)) return *r;
    if ((b.bounds.lower.array() > b.bounds.upper.array()).any()) return Rejection::OutOfRange;
    b.observations = peer.observations();
    out.beliefs.push_back(std::move(b));
  }
  if (out.full) {
    std::sort(out.beliefs.begin(), out.beliefs.end(),
              [](const PeerBelief& a, const PeerBelief& b) { return a.peer < b.peer; });
  }
  return out;
}

Checked<AgentStatus> Converter::from_idl(const msg::AgentStatus& in) const {
  const auto agent = index(in.agent_id().to_string());
  if (!agent) return Rejection::UnknownAgent;
  AgentStatus s{*agent,        in.agent_incarnation(), in.load(),
                in.executed(), in.successes(),         in.rejected_samples()};
  if (in.capacity_known()) {
    if (auto r = check_capacity(in.workload(), in.fatigue(), in.fatigue_sd())) return *r;
    s.capacity = true;
    s.workload = in.workload();
    s.fatigue = in.fatigue();
    s.fatigue_sd = in.fatigue_sd();
  }
  if (!std::isfinite(in.clock_reached())) return Rejection::NotFinite;
  s.clock_reached = in.clock_reached();
  s.outcomes_published = in.outcomes_published();
  return s;
}

Checked<CoordinatorStatus> Converter::from_idl(const msg::CoordinatorStatus& in) const {
  CoordinatorStatus out;
  out.coordinator_id = in.coordinator_id().to_string();
  out.incarnation = in.coordinator_incarnation();
  out.tasks_published = in.tasks_published();
  out.tasks_completed = in.tasks_completed();
  out.tasks_pending = in.tasks_pending();
  out.rejected = in.rejected_samples();
  out.finished = in.finished();
  if (in.beliefs_wanted().size() > team_.agents.size()) return Rejection::WrongDimension;
  for (const auto& id : in.beliefs_wanted()) {
    const auto a = index(id);
    if (!a) return Rejection::UnknownAgent;
    out.beliefs_wanted.push_back(*a);
  }
  if (!std::isfinite(in.clock())) return Rejection::NotFinite;
  out.clock = in.clock();
  if (!in.latest_task().empty() && in.latest_task().size() != team_.agents.size())
    return Rejection::WrongDimension;
  out.latest_task = in.latest_task();
  if (in.beliefs_awaited().size() > team_.agents.size()) return Rejection::WrongDimension;
  for (const auto& id : in.beliefs_awaited()) {
    const auto a = index(id);
    if (!a) return Rejection::UnknownAgent;
    out.beliefs_awaited.push_back(*a);
  }
  return out;
}

}  // namespace trustalloc::dds
