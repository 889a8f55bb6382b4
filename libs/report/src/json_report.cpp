#include "trustalloc/report/json_report.hpp"

namespace trustalloc::report {
namespace {

nlohmann::ordered_json summary_json(const Summary& s) {
  if (s.count == 0) return {{"mean", nullptr}, {"median", nullptr}, {"sd", nullptr}};
  return {{"mean", s.mean}, {"median", s.median}, {"sd", s.sd}};
}

nlohmann::ordered_json vector_json(const Vector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::ordered_json point_json(const ConvergencePoint& p) {
  return {{"tasks", p.tasks}, {"bounds", bounds_json(p.bounds)}, {"loss", p.loss}};
}

}  // namespace

nlohmann::ordered_json bounds_json(const Bounds& bounds) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < bounds.dimensions(); ++i) out.push_back({bounds.lower[i], bounds.upper[i]});
  return out;
}

nlohmann::ordered_json simulation_json(const Scenario& scenario, const SimulationResult& result) {
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (const auto& m : result.methods) {
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (Metric metric : kMetrics) metrics[metric_key(metric)] = summary_json(summarize(m, metric));
    methods[m.name] = metrics;
  }
  return {{"scenario", scenario.name},
          {"runs", result.runs},
          {"seed", result.seed},
          {"tasks_per_run", scenario.tasks_per_run},
          {"capabilities", result.drawn_capabilities ? "drawn" : "given"},
          {"methods", methods}};
}

nlohmann::ordered_json shift_json(const Scenario& scenario, const ShiftResult& result) {
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (const auto& m : result.methods) {
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (ShiftMetric metric : kShiftMetrics)
      metrics[metric_key(metric)] = summary_json(summarize(m, metric));
    nlohmann::ordered_json quarters = nlohmann::ordered_json::array();
    for (int q = 0; q < 4; ++q) quarters.push_back(summary_json(summarize_quarter(m, q)));
    metrics["human_success_by_quarter"] = quarters;
    nlohmann::ordered_json split = nlohmann::ordered_json::object();
    for (std::size_t a = 0; a < scenario.agents.size(); ++a) {
      std::vector<double> counts;
      for (const auto& run : m.runs) counts.push_back(run.tasks_per_agent[a]);
      split[scenario.agents[a].id] = summary_json(summarize(counts));
    }
    metrics["tasks_per_agent"] = split;
    methods[m.name] = metrics;
  }
  return {{"scenario", scenario.name},
          {"runs", result.runs},
          {"seed", result.seed},
          {"shift_minutes", scenario.time->shift_minutes()},
          {"methods", methods}};
}

nlohmann::ordered_json convergence_json(const ConvergenceResult& result) {
  nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
  for (const auto& p : result.trajectory) trajectory.push_back(point_json(p));
  nlohmann::ordered_json checkpoints = nlohmann::ordered_json::array();
  for (const auto& p : result.checkpoints) checkpoints.push_back(point_json(p));
  return {{"trustee", result.trustee},
          {"true", vector_json(result.truth)},
          {"bounds", bounds_json(result.bounds)},
          {"loss", result.loss},
          {"offset", vector_json(result.offset)},
          {"tasks", result.trajectory.size()},
          {"checkpoints", checkpoints},
          {"trajectory", trajectory}};
}

}  // namespace trustalloc::report
