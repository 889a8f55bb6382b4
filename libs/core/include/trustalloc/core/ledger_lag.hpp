#pragma once
/// When an agent should catch up on the coordinator's results because it fell behind the ledger.
///
/// The coordinator decides a task only once every agent's beliefs reflect every outcome its
/// ledger recorded (Coordination::ready), and waits `decision_timeout` otherwise. An agent that
/// never received one outcome (outcomes are VOLATILE: one published before the assignee's writer
/// matched this agent's reader is not delivered again) stays one behind for good, and the team
/// then waits `decision_timeout` before every decision. The missed outcome is in the results
/// stream: LedgerLag says when to read it. Behind means fewer outcomes processed than the
/// ledger's completed tasks, with no progress for `quiet` seconds (a busy agent that is merely
/// late keeps processing); at most once per `retry` seconds. Behind a second time, some peer's
/// outcomes never reach this agent at all (its writer never matched our reader): then the agent
/// should read the results for good (`for_good()`).
///
/// Usage, from the agent's event thread:
///   LedgerLag lag;
///   lag.on_ledger(status.tasks_completed);                     // each coordinator status
///   if (lag.check(now, agent.outcomes_processed())) catch_up();  // each tick

#include <algorithm>
#include <cstdint>
#include <optional>

namespace trustalloc {

class LedgerLag {
 public:
  explicit LedgerLag(double quiet = 0.5, double retry = 5.0) : quiet_(quiet), retry_(retry) {}

  /// The ledger's completed tasks, from the latest coordinator status.
  void on_ledger(std::uint64_t tasks_completed) { ledger_ = tasks_completed; }
  std::uint64_t ledger() const { return ledger_; }

  /// True when the agent should catch up now: `processed` outcomes at `now` (seconds,
  /// monotonic), behind the ledger for `quiet` with no progress meanwhile, and no catch-up for
  /// `retry`.
  bool check(double now, std::uint64_t processed) {
    if (!started_ || processed != processed_) {
      started_ = true;
      processed_ = processed;
      progress_at_ = now;
    }
    if (processed_ >= ledger_) {
      behind_ = false;
      return false;
    }
    if (!behind_) behind_ = true, behind_since_ = now;
    if (now - std::max(progress_at_, behind_since_) < quiet_) return false;
    if (caught_up_at_ && now - *caught_up_at_ < retry_) return false;
    caught_up_at_ = now;
    ++catch_ups_;
    return true;
  }
  /// True once check() said so twice: read the results from now on.
  bool for_good() const { return catch_ups_ >= 2; }

 private:
  double quiet_, retry_;
  std::uint64_t ledger_ = 0;
  bool started_ = false;
  std::uint64_t processed_ = 0;
  double progress_at_ = 0;
  bool behind_ = false;
  double behind_since_ = 0;  // when behind_: the first check that found it behind
  std::optional<double> caught_up_at_;
  int catch_ups_ = 0;
};

}  // namespace trustalloc
