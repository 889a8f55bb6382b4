#include "trustalloc/report/table.hpp"

#include <fmt/format.h>

namespace trustalloc::report {
namespace {

std::string cell(const Summary& s, bool percent) {
  if (s.count == 0) return "—";
  return percent ? fmt::format("{:6.2f} / {:6.2f} ± {:5.2f}", s.median, s.mean, s.sd)
                 : fmt::format("{:7.2f} / {:7.2f} ± {:6.2f}", s.median, s.mean, s.sd);
}

std::string bounds_text(const Bounds& b) {
  std::string out;
  for (int i = 0; i < b.dimensions(); ++i) {
    out += fmt::format("{}[{:.3f}, {:.3f}]", i ? " " : "", b.lower[i], b.upper[i]);
  }
  return out;
}

}  // namespace

std::string simulation_table(const Scenario& scenario, const SimulationResult& result) {
  std::string out = fmt::format("scenario {} — {} runs × {} tasks, seed {}\n", scenario.name,
                                result.runs, scenario.tasks_per_run, result.seed);
  if (!scenario.description.empty()) out += scenario.description + "\n";
  if (result.drawn_capabilities)
    out += "capabilities drawn per run, uniformly inside each agent's initial belief\n";
  out += "cells: median / mean ± sd over runs; percent except total reward and regret\n\n";
  std::size_t width = 6;
  for (const auto& m : result.methods) width = std::max(width, m.name.size());
  const char* headers[] = {"team perf %",   "team total reward %", "human perf %", "robot perf %",
                           "human share %", "total reward",        "regret"};
  std::size_t h = 0;
  for (Metric metric : kMetrics) {
    const bool percent = metric != Metric::TotalReward && metric != Metric::Regret;
    out += fmt::format("{}\n", headers[h++]);
    for (const auto& m : result.methods) {
      out += fmt::format("  {:<{}}  {}\n", m.name, width, cell(summarize(m, metric), percent));
    }
  }
  return out;
}

std::string shift_table(const Scenario& scenario, const ShiftResult& result) {
  std::string out =
      fmt::format("scenario {} — {} runs × a {:.0f}-minute shift, seed {}\n", scenario.name,
                  result.runs, scenario.time->shift_minutes(), result.seed);
  if (!scenario.description.empty()) out += scenario.description + "\n";
  out += "cells: median / mean ± sd over runs\n\n";
  std::size_t width = 6;
  for (const auto& m : result.methods) width = std::max(width, m.name.size());
  const char* headers[] = {"total reward",
                           "regret (oracle − method)",
                           "missed tasks",
                           "team performance %",
                           "human share %",
                           "humans' workload U at task start",
                           "fatigue estimate RMSE",
                           "minutes until a tired person is detected",
                           "belief offset (λ − belief centre), humans",
                           "the same, learned from raw outcomes"};
  std::size_t h = 0;
  for (ShiftMetric metric : kShiftMetrics) {
    out += fmt::format("{}\n", headers[h++]);
    for (const auto& m : result.methods)
      out += fmt::format("  {:<{}}  {}\n", m.name, width, cell(summarize(m, metric), false));
  }
  out += "human success % by quarter of the shift (medians)\n";
  for (const auto& m : result.methods) {
    out += fmt::format("  {:<{}} ", m.name, width);
    for (int q = 0; q < 4; ++q) {
      const Summary s = summarize_quarter(m, q);
      out += s.count ? fmt::format(" {:6.1f}", s.median) : std::string("      —");
    }
    out += "\n";
  }
  return out;
}

std::string convergence_table(const ConvergenceResult& result) {
  std::string truth;
  for (Eigen::Index i = 0; i < result.truth.size(); ++i) {
    truth += fmt::format("{}{:.3f}", i ? ", " : "", result.truth[i]);
  }
  std::string out = fmt::format("trustee {} — true capabilities ({})\n\n", result.trustee, truth);
  out += fmt::format("{:>7}  {:<40}  {:<24}  {}\n", "tasks", "bounds [ℓ, u] per dimension",
                     "offset |ℓ−λ|+|u−λ|", "loss");
  auto row = [&](const ConvergencePoint& p) {
    const Vector off = bound_offset(p.bounds, result.truth);
    std::string offsets;
    for (Eigen::Index i = 0; i < off.size(); ++i)
      offsets += fmt::format("{}{:.3f}", i ? " " : "", off[i]);
    out += fmt::format("{:>7}  {:<40}  {:<24}  {:.2e}\n", p.tasks, bounds_text(p.bounds), offsets,
                       p.loss);
  };
  for (const auto& p : result.checkpoints) row(p);
  if (!result.trajectory.empty() &&
      (result.checkpoints.empty() ||
       result.checkpoints.back().tasks != result.trajectory.back().tasks)) {
    row(result.trajectory.back());
  }
  return out;
}

}  // namespace trustalloc::report
