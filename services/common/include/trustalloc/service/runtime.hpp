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

/// Runs every posted job on one thread, so that service state needs no locks: DDS callbacks
/// post, the loop executes. `tick` runs at least every `period`.
class EventLoop {
 public:
  /// Queues a job; callable from any thread.
  void post(std::function<void()> job);
  /// Runs jobs and ticks until stop_requested() or quit(). `after_batch` (optional) runs after
  /// each batch of jobs: the place to publish what a burst of inputs changed, once.
  void run(std::chrono::milliseconds period, const std::function<void()>& tick,
           const std::function<void()>& after_batch = {});
  /// Makes run() return after the current job.
  void quit();

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  bool quit_ = false;
};

}  // namespace trustalloc::service
