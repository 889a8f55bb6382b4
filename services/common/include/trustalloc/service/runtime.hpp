#pragma once
/// Process plumbing shared by the services: signals, logging, one event thread.

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace trustalloc::service {

/// Installs SIGINT/SIGTERM handlers that only set a flag, so that the main thread can delete
/// every DDS entity before exiting (a process killed mid-way leaves files in /dev/shm).
void install_stop_handlers();
/// True once SIGINT or SIGTERM arrived (or request_stop was called).
bool stop_requested();
/// Asks the process to stop, as a signal would.
void request_stop();

/// A named stderr logger; levels from SPDLOG_LEVEL (e.g. "coordinator=debug").
std::shared_ptr<spdlog::logger> make_logger(const std::string& name);

/// Seconds on a monotonic clock, as the core's `now` arguments.
double monotonic_seconds();

/// Serialises everything that touches a service's state: jobs posted from any thread, jobs run
/// at once on the calling thread (run_now, for the latency-critical DDS callbacks: no thread
/// hop), the periodic tick and the after-batch hook. State needs no other lock.
class EventLoop {
 public:
  /// Queues a job for the loop thread; callable from any thread.
  void post(std::function<void()> job);
  /// Runs `job` now on the calling thread, excluding every other job, then schedules the
  /// after-batch hook on the loop thread.
  void run_now(const std::function<void()>& job);
  /// Runs jobs and ticks until stop_requested() or quit(). `after_batch` (optional) runs after
  /// jobs, at most once per `min_gap`: the place to publish what a burst of inputs changed,
  /// once — at once when the service is idle, coalesced when it is busy.
  void run(std::chrono::milliseconds period, const std::function<void()>& tick,
           const std::function<void()>& after_batch = {},
           std::chrono::microseconds min_gap = std::chrono::microseconds(0));
  /// Makes run() return after the current job.
  void quit();

 private:
  std::mutex mutex_;  // guards the queue and flags
  std::mutex state_;  // held while any job, tick or hook runs
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  bool quit_ = false;
  bool after_due_ = false;
};

}  // namespace trustalloc::service
