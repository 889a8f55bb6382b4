#pragma once
/// The `faults:` of a scenario carried out by `trustalloc team run`, on schedule, and their
/// effect measured from the coordinator's summary afterwards.
///
/// Times: `at` counts from time 0 = the moment `team run` has started every process of the team
/// (std::chrono::steady_clock, i.e. CLOCK_MONOTONIC, the clock the services stamp with).

#include "trustalloc/config/deployment.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/report/team_summary.hpp"

#include <nlohmann/json.hpp>

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace trustalloc::launch {

/// Seconds on CLOCK_MONOTONIC (steady_clock since its epoch), as the services' timestamps.
double monotonic_now();

/// What `FaultPlan` does to the team; `team run` provides each.
struct FaultActions {
  /// SIGKILLs the agent's process and reaps it; returns its pid, or -1 when it was not running.
  std::function<pid_t(const std::string& agent)> kill_agent;
  /// Starts the agent again with the arguments it had.
  std::function<void(const std::string& agent)> restart_agent;
  /// SIGKILLs the primary coordinator and reaps it; its pid, or -1 when it was not running.
  std::function<pid_t()> kill_coordinator;
  std::function<void(int host)> cut;                     ///< takes the host's link down
  std::function<void(int host)> restore;                 ///< brings it back
  std::function<int(const std::string& agent)> host_of;  ///< the host an agent runs on
};

/// One fault as it happened (absolute CLOCK_MONOTONIC seconds).
struct FaultRecord {
  FaultSpec spec;
  int host = -1;                      ///< cut: the host cut off
  std::optional<double> injected_at;  ///< when it was done
  std::optional<double> ended_at;     ///< kill: the restart; cut: the restore
  pid_t pid = -1;                     ///< kill: the pid killed
  std::string note;                   ///< why something did not happen
};

/// The schedule of a run's faults.
class FaultPlan {
 public:
  /// `zero`: time 0 of the schedule (monotonic seconds).
  FaultPlan(const std::vector<FaultSpec>& faults, double zero, FaultActions actions);
  /// Carries out everything due by `now`. Exceptions from the actions propagate.
  void tick(double now);
  /// The run is over: links still cut are restored, what never happened is noted; nothing is
  /// injected or restarted any more.
  void finish();
  /// Every pid killed (their /dev/shm files are removed once the whole team has stopped).
  std::vector<pid_t> killed() const;
  const std::vector<FaultRecord>& records() const { return records_; }
  double zero() const { return zero_; }

 private:
  FaultActions actions_;
  double zero_;
  std::vector<FaultRecord> records_;
  std::vector<int> cuts_per_host_;
};

/// `faults_injected`: each fault with kind, target, at_s, injected_at_s, restarted_at_s /
/// restored_at_s (seconds from time 0) and its effect read from the coordinator's `summary`:
/// for an agent kill, `detected_after_s` (its `faults[]` loss minus the kill) and the tasks
/// `reallocated`; for a coordinator kill, `failover_after_s` (take-over minus the kill); for a
/// cut, what the coordinator saw of every agent on that host. The summary's times are converted
/// with its `started_at_monotonic_s`.
nlohmann::ordered_json faults_injected(const FaultPlan& plan, const report::TeamSummary& summary,
                                       const std::vector<std::pair<std::string, int>>& placement);

/// One line per injected fault, for people.
std::string faults_table(const nlohmann::ordered_json& faults_injected);

}  // namespace trustalloc::launch
