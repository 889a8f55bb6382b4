#include "trustalloc/core/shift_simulation.hpp"

#include "trustalloc/core/agent_work.hpp"
#include "trustalloc/core/allocation.hpp"
#include "trustalloc/core/trustee_model.hpp"
#include "trustalloc/core/work_forecast.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

namespace trustalloc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Random streams of one run of a shift, shared by every method (the task stream and the outcome
// draws are simulate()'s: a task and its draw are the same with and without time).
enum ShiftStream : std::uint64_t {
  kArrivals = 0,
  kDurations = 1,
  kPeople = 2,
  kFilters = 3,
  kReports = 4,
};
std::uint64_t shift_seed(std::uint64_t seed, int run, ShiftStream s) {
  constexpr std::uint64_t kShift = 0x5348494654ULL;  // "SHIFT": apart from simulate()'s streams
  return Rng::derive(Rng::derive(seed, kShift), static_cast<std::uint64_t>(run) * 8 + s);
}

// A standard normal draw fixed by (stream, index), whoever asks for it.
double normal_draw(std::uint64_t stream, std::uint64_t index) {
  Rng rng(Rng::derive(stream, index));
  return rng.normal();
}

double percent(double part, double whole) {
  return whole > 0 ? 100.0 * part / whole : kNaN;
}

ShiftInputs draw_inputs(const Scenario& scenario, int run, std::uint64_t seed) {
  const TimeSpec& time = *scenario.time;
  ShiftInputs in;
  TaskGenerator generator = scenario.tasks;
  generator.reset();
  Rng task_rng(task_stream_seed(seed, run));
  Rng arrivals(shift_seed(seed, run, kArrivals));
  double start = 0;
  for (const LoadPhase& phase : time.phases) {
    double t = start;
    while (phase.mean_gap > 0) {
      t += -phase.mean_gap * std::log(1.0 - arrivals.uniform());
      if (t >= start + phase.minutes) break;
      in.arrivals.push_back(t);
      in.tasks.push_back(generator.next(task_rng));
    }
    start += phase.minutes;
  }
  Rng people(shift_seed(seed, run, kPeople));
  const CapacityParams& c = time.capacity;
  for (const AgentSpec& a : scenario.agents) {
    PersonTraits p;  // drawn for everyone, so that one person's draw does not move another's
    p.m_lambda = std::exp(c.rate_spread * people.normal());
    p.m_mu = std::exp(c.rate_spread * people.normal());
    p.f0 = people.uniform() * c.f0_max;
    in.people.push_back(a.person.value_or(p));
  }
  return in;
}

// One agent during one method's run: its work (the truth), and the method's estimates.
struct AgentRun {
  std::optional<AgentWork> work;
  std::optional<WorkView> view;            // capacity-reported: what the allocator knows
  std::optional<TrusteeModel> model, raw;  // raw: fed the outcomes unnormalised (diagnostic)
  int assigned = 0;
  double tired_since = -1, detected_at = -1;
  /// The person's capacity filter, for a method that estimates capacity.
  const CapacityFilter* filter() const { return work->filter(); }
};

// An agent's expected course, from when it could next start a task: what the look-ahead oracle
// rolls its choices out on.
struct Projection {
  double free_at = 0;
  CapacityState state;
};

class ShiftRun {
 public:
  ShiftRun(const Scenario& scenario, const MethodSpec& method, const ShiftInputs& in, int run,
           std::uint64_t seed);
  void arrive(std::size_t k);
  ShiftMetrics finish();
  /// Keeps every person's capacity at each task start and end (ShiftMethodResult::first_run_trace).
  void record() { trace_.emplace(agents_.size()); }
  std::vector<std::vector<CapacityPoint>> take_trace() {
    return trace_ ? std::move(*trace_) : std::vector<std::vector<CapacityPoint>>{};
  }

 private:
  void advance(std::size_t a, double t);
  void started(std::size_t a, const ExecutionEvent& e);
  void finished(std::size_t a, const ExecutionEvent& e);
  void learn(std::size_t a, const TaskRun& run);
  void snapshot_beliefs();
  void trace(std::size_t a, double minute, CapacityState truth);
  std::size_t choose(std::size_t k, double t);
  std::size_t choose_ahead(std::size_t k, double t);
  double project(std::size_t a, Projection& p, std::size_t task, double t) const;
  double expected_reward(std::size_t a, const Vector& task, double t, double& u_start,
                         double& f_start);
  double rolled_fatigue(std::size_t a, double f, const PersonTraits& traits, double t,
                        double& start, double& u) const;
  double expected_duration(std::size_t a, const Vector& task, double f) const {
    return trustalloc::expected_duration(scenario_, a, task, f);
  }
  bool is_human(std::size_t a) const { return scenario_.agents[a].kind == AgentKind::Human; }
  /// The quarter of the shift in which minute `s` falls (after the shift: the last).
  int quarter(double s) const {
    return std::clamp(static_cast<int>(4.0 * s / time_.shift_minutes()), 0, 3);
  }
  double nominal(std::size_t a, const Vector& task) const {
    return agents_[a].work->queue().nominal(task);
  }
  const ExecutionQueue& queue(std::size_t a) const { return agents_[a].work->queue(); }

  const Scenario& scenario_;
  const TimeSpec& time_;
  const MethodSpec& method_;
  const ShiftInputs& in_;
  int run_;
  std::uint64_t seed_, durations_;
  double phi_ = 0;
  double rho_ = 0;  // the time price (TimeSpec::time_price) of a queue-aware method
  double offset_at_;
  bool offset_taken_ = false;
  std::vector<AgentRun> agents_;
  std::vector<Candidate> candidates_;
  std::vector<std::size_t> assignees_;
  // Tallies.
  double earned_ = 0;
  int successes_ = 0, human_executed_ = 0, missed_ = 0, arrived_ = 0;
  std::array<int, 4> quarter_tasks_{}, quarter_successes_{};
  double u_sum_ = 0, f_error_sum_ = 0;
  int starts_ = 0, filtered_starts_ = 0;
  double offset_ = kNaN, offset_raw_ = kNaN;
  std::optional<std::vector<std::vector<CapacityPoint>>> trace_;
};

ShiftRun::ShiftRun(const Scenario& scenario, const MethodSpec& method, const ShiftInputs& in,
                   int run, std::uint64_t seed)
    : scenario_(scenario),
      time_(*scenario.time),
      method_(method),
      in_(in),
      run_(run),
      seed_(seed),
      durations_(shift_seed(seed, run, kDurations)) {
  if (method.kind == MethodKind::CapacityShadow)
    phi_ = method.shadow_price.value_or(time_.shadow_price);
  if (prices_time(method.kind)) rho_ = method.time_price.value_or(time_.time_price);
  offset_at_ = time_.belief_offset_at >= 0 ? time_.belief_offset_at : time_.shift_minutes();
  const std::size_t n = scenario.agents.size();
  agents_.resize(n);
  candidates_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const AgentSpec& spec = scenario.agents[a];
    AgentRun& r = agents_[a];
    std::optional<CapacityFilter::Mode> mode;
    if (estimates_capacity(method.kind)) {
      mode = method.kind == MethodKind::CapacityPopulation ? CapacityFilter::Mode::Population
                                                           : CapacityFilter::Mode::Person;
    }
    r.work.emplace(scenario, a, in.people[a], mode, shift_filter_seed(seed, run, a),
                   shift_report_seed(seed, run, a));
    r.model.emplace(spec.belief, spec.model);
    candidates_[a].kind = spec.kind;
    if (r.filter() && normalises_evidence(method.kind)) r.raw.emplace(spec.belief, spec.model);
    if (method.kind == MethodKind::CapacityReported) r.view.emplace(scenario, a);
  }
}

void ShiftRun::arrive(std::size_t k) {
  const double t = in_.arrivals[k];
  if (!offset_taken_ && t >= offset_at_) {
    for (std::size_t a = 0; a < agents_.size(); ++a) advance(a, offset_at_);
    snapshot_beliefs();
  }
  for (std::size_t a = 0; a < agents_.size(); ++a) advance(a, t);
  ++arrived_;
  const std::size_t a = choose(k, t);
  ++agents_[a].assigned;
  assignees_.push_back(a);
  agents_[a].work->push(
      {k, in_.tasks[k], t, normal_draw(durations_, k), outcome_draw(seed_, run_, k)});
  if (agents_[a].view) agents_[a].view->assigned(k, in_.tasks[k], t);
  advance(a, t);
}

void ShiftRun::advance(std::size_t a, double t) {
  AgentRun& r = agents_[a];
  r.work->advance(t, *r.model, [&](const ExecutionEvent& e) {
    switch (e.kind) {
      case ExecutionEvent::Kind::Missed: {  // a failure, its cost charged
        const Vector& task = e.run.job.requirements;
        earned_ += scenario_.reward.failure(task) - scenario_.agents[a].cost(task);
        ++missed_;
        if (r.view) r.view->removed(e.run.job.task);
        break;
      }
      case ExecutionEvent::Kind::Started:
        started(a, e);
        break;
      case ExecutionEvent::Kind::Finished:
        if (r.view) r.view->finished(e.run.job.task, e.at, r.work->report_after(e));
        finished(a, e);
        break;
    }
  });
}

void ShiftRun::started(std::size_t a, const ExecutionEvent& e) {
  if (!is_human(a)) return;
  AgentRun& r = agents_[a];
  const CapacityState truth = e.run.at_start;
  u_sum_ += truth.u;
  ++starts_;
  ++quarter_tasks_[quarter(e.at)];
  const double f_hat = r.work->f_hat_at_start();
  if (r.filter()) {
    f_error_sum_ += (f_hat - truth.f) * (f_hat - truth.f);
    ++filtered_starts_;
  }
  if (r.tired_since < 0 && truth.f >= time_.tired_at) r.tired_since = e.at;
  if (r.tired_since >= 0 && r.detected_at < 0 && r.filter() && f_hat >= time_.tired_at)
    r.detected_at = e.at;
  trace(a, e.at, truth);
}

void ShiftRun::finished(std::size_t a, const ExecutionEvent& e) {
  const TaskRun& run = e.run;
  const Vector& task = run.job.requirements;
  earned_ += (run.success ? scenario_.reward.success(task) : scenario_.reward.failure(task)) -
             scenario_.agents[a].cost(task);
  if (run.success) ++successes_;
  if (is_human(a)) {
    ++human_executed_;
    if (run.success) ++quarter_successes_[quarter(run.started)];
  }
  learn(a, run);
  if (is_human(a)) trace(a, e.at, e.after);
}

// The outcome as evidence: raw, or (capacity methods, humans) at the rested-equivalent
// requirement with a failure weighted by the chance that it was not a lapse.
void ShiftRun::learn(std::size_t a, const TaskRun& run) {
  AgentRun& r = agents_[a];
  const Vector& task = run.job.requirements;
  if (!r.raw) {
    r.model->observe(task, run.success);
    return;
  }
  const CapacityParams& c = time_.capacity;
  const double u = run.at_start.u;  // known exactly from the schedule
  const double f = r.work->f_hat_at_start();
  const Vector rested = rested_equivalent(c, task, f);
  const double w = run.success ? 1.0 : failure_weight(lapse(c, u, f), r.model->trust(rested));
  r.model->observe(rested, run.success, w);
  r.raw->observe(task, run.success);
}

void ShiftRun::trace(std::size_t a, double minute, CapacityState truth) {
  if (!trace_) return;
  const AgentRun& r = agents_[a];
  (*trace_)[a].push_back({minute, truth.u, truth.f, r.filter() ? r.filter()->mean_f() : kNaN});
}

void ShiftRun::snapshot_beliefs() {
  offset_taken_ = true;
  double sum = 0, raw = 0;
  int count = 0;
  for (std::size_t a = 0; a < agents_.size(); ++a) {
    if (!is_human(a)) continue;
    const Vector& truth = scenario_.agents[a].capabilities;
    auto offset = [&](const TrusteeModel& m) {
      const Bounds& b = m.bounds();
      return (truth - 0.5 * (b.lower + b.upper)).mean();
    };
    sum += offset(*agents_[a].model);
    raw += offset(agents_[a].raw ? *agents_[a].raw : *agents_[a].model);
    ++count;
  }
  if (count > 0) {
    offset_ = sum / count;
    offset_raw_ = raw / count;
  }
}

// Rolls a hypothesis (fatigue f at the agent's last event, `traits`) forward over what the agent
// is doing and holds, with expected durations, to when it could start a task arriving at t.
// Returns the fatigue then; `start` and `u` are that moment and the workload.
double ShiftRun::rolled_fatigue(std::size_t a, double f, const PersonTraits& traits, double t,
                                double& start, double& u) const {
  const CapacityParams& c = time_.capacity;
  const ExecutionQueue& w = queue(a);
  CapacityState s{w.state().u, f};  // at the running task's start, else when it last finished
  double clock = w.free_since();
  if (const auto& run = w.running()) {
    const double d = std::max(t - run->started, expected_duration(a, run->job.requirements, f));
    s = after_busy(s, d, run->iota, traits, c);
    clock = run->started + d;
  }
  for (const QueuedTask& job : w.queue()) {
    const double st = std::max(clock, job.arrival);
    if (st - job.arrival > time_.max_wait) continue;  // it will be missed: takes no time
    s = after_idle(s, st - clock, traits, c);
    const Vector& task = job.requirements;
    const double d = expected_duration(a, task, s.f);
    s = after_busy(s, d, intensity(c, task), traits, c);
    clock = st + d;
  }
  start = std::max(clock, t);
  s = after_idle(s, start - clock, traits, c);
  u = s.u;
  return s.f;
}

double ShiftRun::expected_reward(std::size_t a, const Vector& task, double t, double& u_start,
                                 double& f_start) {
  const AgentRun& r = agents_[a];
  const CapacityParams& c = time_.capacity;
  const double rs = scenario_.reward.success(task), rf = scenario_.reward.failure(task);
  const double cost = scenario_.agents[a].cost(task);
  auto e_of = [&](double tau) { return expected_total_reward(tau, rs, rf, cost); };
  double start = t;
  u_start = queue(a).state().u;
  f_start = 0;
  if (method_.kind == MethodKind::Oracle) {
    const double f0 = queue(a).state().f;
    const double f =
        rolled_fatigue(a, is_human(a) ? f0 : 0.0, queue(a).traits(), t, start, u_start);
    f_start = is_human(a) ? f : 0.0;
    if (start - t > time_.max_wait) return e_of(0.0);
    return e_of(queue(a).success_probability(task, {u_start, f_start}));
  }
  if (r.view) {  // the coordinator's rule: the capacity its agents report, rolled forward
    const Forecast forecast = r.view->forecast(t);
    const CapacityState mean = forecast.mean();
    u_start = mean.u;
    f_start = mean.f;
    return e_of(
        effective_trust(forecast, c, task, [&](const Vector& x) { return r.model->trust(x); }));
  }
  if (method_.kind != MethodKind::Queue && !estimates_capacity(method_.kind))
    return e_of(r.model->trust(task));  // blind to queues and capacity
  if (!r.filter()) {                    // queues and waits only: the queue method, and robots
    rolled_fatigue(a, 0.0, PersonTraits{}, t, start, u_start);
    return e_of(start - t > time_.max_wait ? 0.0 : r.model->trust(task));
  }
  double tau = 0, added = 0, u_mean = 0;
  const double iota = intensity(c, task), d0 = nominal(a, task);
  for (const auto& p : r.filter()->particles()) {
    double u = 0;
    const double f = rolled_fatigue(a, p.f, p.traits, t, start, u);
    u_mean += p.weight * u;
    f_start += p.weight * f;
    if (start - t > time_.max_wait) continue;
    tau += p.weight * (1.0 - lapse(c, u, f)) * r.model->trust(rested_equivalent(c, task, f));
    if (phi_ > 0) {
      const double d = expected_human_duration(c, d0, f);
      added += p.weight * (after_busy({u, f}, d, iota, p.traits, c).f - f);
    }
  }
  u_start = u_mean;
  return e_of(tau) - phi_ * added;
}

// Task `task` arriving at t given to the projected agent, with the true model and expected
// duration and outcome; returns its expected reward.
double ShiftRun::project(std::size_t a, Projection& p, std::size_t task, double t) const {
  const Vector& x = in_.tasks[task];
  const CapacityParams& c = time_.capacity;
  const double rs = scenario_.reward.success(x), rf = scenario_.reward.failure(x);
  const double cost = scenario_.agents[a].cost(x);
  const double start = std::max(p.free_at, t);
  if (start - t > time_.max_wait) return rf - cost;
  const PersonTraits& traits = queue(a).traits();
  if (is_human(a)) p.state = after_idle(p.state, start - p.free_at, traits, c);
  const double q = queue(a).success_probability(x, p.state);
  const double d = expected_duration(a, x, p.state.f);
  if (is_human(a)) p.state = after_busy(p.state, d, intensity(c, x), traits, c);
  p.free_at = start + d;
  return expected_total_reward(q, rs, rf, cost);
}

// Each candidate for task k, then the next `horizon` tasks as the myopic oracle would give them,
// all with the true model: the candidate whose roll-out earns most.
std::size_t ShiftRun::choose_ahead(std::size_t k, double t) {
  const std::size_t n = agents_.size();
  std::vector<Projection> now(n);
  for (std::size_t a = 0; a < n; ++a) {
    double start = t, u = 0;
    const double f0 = is_human(a) ? queue(a).state().f : 0.0;
    const double f = rolled_fatigue(a, f0, queue(a).traits(), t, start, u);
    now[a] = {start, {u, is_human(a) ? f : 0.0}};
  }
  const std::size_t end =
      std::min(in_.tasks.size(), k + 1 + static_cast<std::size_t>(method_.horizon));
  std::size_t choice = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<Projection> p = now;
    double total = project(a, p[a], k, t);
    for (std::size_t j = k + 1; j < end; ++j) {
      std::size_t next = 0;
      double next_e = -std::numeric_limits<double>::infinity();
      for (std::size_t b = 0; b < n; ++b) {
        Projection trial = p[b];
        const double e = project(b, trial, j, in_.arrivals[j]);
        if (e > next_e) {
          next_e = e;
          next = b;
        }
      }
      total += project(next, p[next], j, in_.arrivals[j]);
    }
    if (total > best) {
      best = total;
      choice = a;
    }
  }
  return choice;
}

std::size_t ShiftRun::choose(std::size_t k, double t) {
  if (method_.kind == MethodKind::OracleLookahead) return choose_ahead(k, t);
  const Vector& task = in_.tasks[k];
  const std::size_t n = agents_.size();
  std::vector<double> u(n), f(n);
  for (std::size_t a = 0; a < n; ++a) {
    // The time price: each assignment claims d₀ of its assignee's time (TimeSpec::time_price).
    candidates_[a].expected_reward =
        expected_reward(a, task, t, u[a], f[a]) - rho_ * nominal(a, task);
    candidates_[a].assigned = agents_[a].assigned;
  }
  if (!estimates_capacity(method_.kind)) return allocate(candidates_, scenario_.tolerance).agent;
  std::vector<CapacityState> at_start(n);
  std::vector<double> d0(n);
  for (std::size_t a = 0; a < n; ++a) {
    at_start[a] = {u[a], f[a]};
    d0[a] = nominal(a, task);
  }
  return allocate_with_capacity(candidates_, at_start, d0, time_, scenario_.tolerance).agent;
}

ShiftMetrics ShiftRun::finish() {
  const double end = std::numeric_limits<double>::infinity();
  if (!offset_taken_) {
    for (std::size_t a = 0; a < agents_.size(); ++a) advance(a, offset_at_);
    snapshot_beliefs();
  }
  for (std::size_t a = 0; a < agents_.size(); ++a) advance(a, end);
  ShiftMetrics m;
  m.total_reward = earned_;
  m.tasks = arrived_;
  m.missed = missed_;
  m.team_performance = percent(successes_, arrived_);
  m.human_share = percent(human_executed_, arrived_);
  for (int q = 0; q < 4; ++q)
    m.human_success_by_quarter[q] = percent(quarter_successes_[q], quarter_tasks_[q]);
  m.utilisation_at_start = starts_ > 0 ? u_sum_ / starts_ : kNaN;
  m.fatigue_rmse = filtered_starts_ > 0 ? std::sqrt(f_error_sum_ / filtered_starts_) : kNaN;
  double delay = 0;
  int tired = 0;
  for (const AgentRun& r : agents_) {
    if (!r.filter() || r.tired_since < 0) continue;
    delay += (r.detected_at >= 0 ? r.detected_at : time_.shift_minutes()) - r.tired_since;
    ++tired;
  }
  m.detection_minutes = tired > 0 ? delay / tired : kNaN;
  m.belief_offset = offset_;
  m.belief_offset_raw = offset_raw_;
  for (const AgentRun& r : agents_) m.tasks_per_agent.push_back(r.assigned);
  m.assignees = std::move(assignees_);
  return m;
}

}  // namespace

ShiftInputs draw_shift_inputs(const Scenario& scenario, int run, std::uint64_t seed) {
  return draw_inputs(scenario, run, seed);
}

double shift_duration_draw(std::uint64_t seed, int run, std::uint64_t task) {
  return normal_draw(shift_seed(seed, run, kDurations), task);
}

std::uint64_t shift_filter_seed(std::uint64_t seed, int run, std::size_t agent) {
  return Rng::derive(shift_seed(seed, run, kFilters), agent);
}

std::uint64_t shift_report_seed(std::uint64_t seed, int run, std::size_t agent) {
  return Rng::derive(shift_seed(seed, run, kReports), agent);
}

const char* metric_key(ShiftMetric metric) {
  switch (metric) {
    case ShiftMetric::TotalReward:
      return "total_reward";
    case ShiftMetric::Regret:
      return "regret";
    case ShiftMetric::Missed:
      return "missed";
    case ShiftMetric::TeamPerformance:
      return "team_performance";
    case ShiftMetric::HumanShare:
      return "human_share";
    case ShiftMetric::UtilisationAtStart:
      return "utilisation_at_start";
    case ShiftMetric::FatigueRmse:
      return "fatigue_rmse";
    case ShiftMetric::DetectionMinutes:
      return "detection_minutes";
    case ShiftMetric::BeliefOffset:
      return "belief_offset";
    case ShiftMetric::BeliefOffsetRaw:
      return "belief_offset_raw";
  }
  return "";
}

double metric_value(const ShiftMetrics& run, ShiftMetric metric) {
  switch (metric) {
    case ShiftMetric::TotalReward:
      return run.total_reward;
    case ShiftMetric::Regret:
      return run.regret;
    case ShiftMetric::Missed:
      return run.missed;
    case ShiftMetric::TeamPerformance:
      return run.team_performance;
    case ShiftMetric::HumanShare:
      return run.human_share;
    case ShiftMetric::UtilisationAtStart:
      return run.utilisation_at_start;
    case ShiftMetric::FatigueRmse:
      return run.fatigue_rmse;
    case ShiftMetric::DetectionMinutes:
      return run.detection_minutes;
    case ShiftMetric::BeliefOffset:
      return run.belief_offset;
    case ShiftMetric::BeliefOffsetRaw:
      return run.belief_offset_raw;
  }
  return kNaN;
}

Summary summarize(const ShiftMethodResult& method, ShiftMetric metric) {
  std::vector<double> values;
  for (const auto& run : method.runs) values.push_back(metric_value(run, metric));
  return summarize(values);
}

Summary summarize_quarter(const ShiftMethodResult& method, int quarter) {
  std::vector<double> values;
  for (const auto& run : method.runs) values.push_back(run.human_success_by_quarter[quarter]);
  return summarize(values);
}

ShiftResult simulate_shift(const Scenario& scenario, int runs, std::uint64_t seed,
                           const ProgressFn& progress) {
  ShiftResult result;
  result.runs = runs;
  result.seed = seed;
  std::optional<std::size_t> oracle;
  for (std::size_t m = 0; m < scenario.methods.size(); ++m) {
    result.methods.push_back({scenario.methods[m].name, scenario.methods[m].kind, {}, {}});
    if (!oracle && scenario.methods[m].kind == MethodKind::Oracle) oracle = m;
  }
  for (int run = 0; run < runs; ++run) {
    const ShiftInputs in = draw_inputs(scenario, run, seed);
    std::vector<ShiftRun> method_runs;
    method_runs.reserve(scenario.methods.size());
    for (const auto& m : scenario.methods) {
      method_runs.emplace_back(scenario, m, in, run, seed);
      if (run == 0) method_runs.back().record();
    }
    for (std::size_t k = 0; k < in.tasks.size(); ++k) {
      for (auto& m : method_runs) m.arrive(k);
    }
    std::vector<ShiftMetrics> metrics;
    for (auto& m : method_runs) metrics.push_back(m.finish());
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      metrics[m].regret = oracle ? metrics[*oracle].total_reward - metrics[m].total_reward : kNaN;
      result.methods[m].runs.push_back(metrics[m]);
      if (run == 0) result.methods[m].first_run_trace = method_runs[m].take_trace();
    }
    if (progress) progress(run + 1, runs);
  }
  return result;
}

}  // namespace trustalloc
