#pragma once
/// `trustalloc bench scale`: how a team's costs grow with its size. For each team size N, a
/// fleet of N agent processes (20 % humans learned from scratch, 80 % robots of a few models with
/// datasheet priors) and a coordinator on a private domain, the bench joining as the task source:
/// assembly time, idle CPU, a lockstep run (tasks/s, CPU per task, allocation latency) and a
/// pipelined run (tasks/s) on a second team.

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace trustalloc::bench {

/// The largest DDS domain id Fast DDS's port mapping allows.
constexpr int kMaxDomain = 232;

/// What `bench scale` measures.
struct ScaleOptions {
  std::vector<int> agents = {10, 20, 50, 100};  ///< team sizes, one at a time
  int tasks = 300;                              ///< tasks of the lockstep run
  int pipelined_tasks = 1000;                   ///< tasks of the pipelined run; 0: none
  double idle_seconds = 5;                      ///< the assembled team watched without a task
  std::string negotiation = "on";               ///< on | off
  std::string beliefs = "replicated";  ///< team.beliefs of the lockstep run: replicated | published
  bool discovery_server = false;       ///< each team through a Fast DDS Discovery Server of its own
  int domain = 160;                    ///< the first DDS domain id; each size uses two
  /// Called with (sizes measured, sizes) before each size and at the end; may be empty.
  std::function<void(int done, int total)> progress;
};

/// The last DDS domain id the run uses (more than kMaxDomain: it cannot run).
int last_domain(const ScaleOptions& options);

/// Runs the bench in a temporary directory, removed afterwards unless TRUSTALLOC_BENCH_KEEP is
/// set. SIGINT and SIGTERM stop it (an exception) with every process it started; a phase that
/// fails otherwise is reported in its "error". One row per size under "sizes".
nlohmann::ordered_json run_scale(const ScaleOptions& options);

/// CPU per task against team size on log–log axes (SVG), from the result of run_scale.
std::string scale_plot_svg(const nlohmann::ordered_json& result);

/// The result as the table `bench scale` prints.
std::string scale_table(const nlohmann::ordered_json& result);

}  // namespace trustalloc::bench
