#pragma once
/// Process plumbing shared by the services: the teardown-hang exit, the clock, one event thread.
/// Stopping on a signal and logging are launch/runtime.hpp's (the benches and `trustalloc rogue`
/// use them too).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace trustalloc::service {

/// Once a service's work is done: if the process has not exited `seconds` later, says so on
/// stderr and exits with `code` at once. Fast DDS 2.9 can hang deleting a writer whose periodic
/// heartbeat fires meanwhile: the heartbeat walks a history whose changes the writer's deinit()
/// is releasing and never ends (seen: a coordinator's event thread in
/// StatefulWriter::add_gaps_for_holes_in_history_, its main thread in
/// RTPSWriter::release_change, a core at 100 % for minutes after the summary was written).
void exit_if_teardown_hangs(double seconds, int code, const std::string& who);

/// Seconds on a monotonic clock, as the core's `now` arguments.
double monotonic_seconds();

/// Runs everything that touches a service's state on one thread: jobs posted from any thread,
/// the periodic tick and the after-batch hook. State needs no lock. DDS callbacks only post:
/// a middleware thread that blocked on service state while holding its reader's lock would
/// deadlock against a publish that delivers to that reader in-process.
class EventLoop {
 public:
  /// Queues a job for the loop thread; callable from any thread.
  void post(std::function<void()> job);
  /// Runs `job` at once on the calling thread when the loop is idle (run() started, no job
  /// running, none queued), followed by the after-jobs hook and, when its gap allows, the
  /// coalesced hook, exactly as the loop thread would have run them; otherwise posts it. It saves
  /// waking the loop thread for an input that arrives alone and is on the latency path (a task
  /// request at the coordinator). It never waits for the loop — a DDS callback must not block on
  /// service state (above) — and from a thread already running the loop's work (an in-process
  /// delivery during a publish) it posts. Returns true when the job ran here.
  bool run_or_post(std::function<void()> job);
  /// What the loop calls besides the jobs.
  struct Hooks {
    /// The tick runs at least this often. The hooks may change it; a shorter period applies
    /// from the next job or tick on.
    std::chrono::milliseconds tick_period{50};
    std::function<void()> tick;  ///< timers, periodic status
    /// After every batch of jobs: publish what the batch decided, in one go.
    std::function<void()> after_jobs;
    /// After jobs, at most once per coalesce_gap: state snapshots — at once when the service
    /// is idle, coalesced when it is busy.
    std::function<void()> coalesced;
    std::chrono::microseconds coalesce_gap{0};  ///< see coalesced
  };
  /// Runs jobs and hooks until launch::stop_requested() or quit(). A job or hook that throws (a
  /// database that cannot be written, a bug in core) is logged with what it was and ends run()
  /// as quit() would: the main then deletes its DDS entities and exits with failure(). Nothing
  /// thrown reaches a DDS thread that ran a job through run_or_post.
  void run(const Hooks& hooks);
  /// Makes run() return after the current job.
  void quit();
  /// What failed, when a job or hook threw (the first one); empty otherwise.
  std::string failure() const;

 private:
  // Runs a batch of jobs (and `extra` after them), then the after-jobs hook; state_ held.
  void run_batch(std::deque<std::function<void()>>& batch, std::function<void()>* extra);
  // The coalesced hook, when one is pending and its gap has passed; state_ held.
  void coalesce_if_due(std::chrono::steady_clock::time_point now);
  // Runs `f`; what it throws is logged as from `what`, kept in failure_, and ends the loop.
  void guarded(const char* what, const std::function<void()>& f);

  std::mutex mutex_;  // guards the queue, the quit flag and poked_; never held while a job runs
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  bool quit_ = false;
  bool poked_ = false;  // a job ran inline and left the coalesced hook pending
  // Held while jobs or hooks run (by the loop thread, or by run_or_post's caller).
  std::mutex state_;
  std::atomic<std::thread::id> owner_{};  // the thread holding state_, if any
  const Hooks* hooks_ = nullptr;          // while run() runs; guarded by state_
  bool coalesced_pending_ = false;        // guarded by state_
  mutable std::mutex failure_mutex_;
  std::string failure_;                                     // guarded by failure_mutex_
  std::chrono::steady_clock::time_point last_coalesced_{};  // guarded by state_
};

}  // namespace trustalloc::service
