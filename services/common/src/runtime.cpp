#include "trustalloc/service/runtime.hpp"

#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <csignal>

namespace trustalloc::service {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

bool stop_requested() { return g_stop.load(); }
void request_stop() { g_stop.store(true); }

std::shared_ptr<spdlog::logger> make_logger(const std::string& name) {
  if (auto existing = spdlog::get(name)) return existing;
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("%H:%M:%S.%e %n %^%l%$ %v");
  spdlog::cfg::load_env_levels();
  return logger;
}

double monotonic_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void EventLoop::post(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  ready_.notify_one();
}

void EventLoop::quit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  ready_.notify_one();
}

void EventLoop::run_now(const std::function<void()>& job) {
  {
    std::lock_guard<std::mutex> state(state_);
    job();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    after_due_ = true;
  }
  ready_.notify_one();
}

void EventLoop::run(std::chrono::milliseconds period, const std::function<void()>& tick,
                    const std::function<void()>& after_batch, std::chrono::microseconds min_gap) {
  using clock = std::chrono::steady_clock;
  auto next_tick = clock::now() + period;
  auto last_after = clock::now() - min_gap;
  bool after_pending = false;
  while (!stop_requested()) {
    std::deque<std::function<void()>> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // A pending hook that must wait out its gap bounds the sleep.
      const auto wake = after_pending ? std::min(next_tick, last_after + min_gap) : next_tick;
      ready_.wait_until(lock, wake, [&] { return quit_ || after_due_ || !jobs_.empty(); });
      if (quit_) return;
      batch.swap(jobs_);
      after_pending = after_pending || after_due_ || !batch.empty();
      after_due_ = false;
    }
    std::lock_guard<std::mutex> state(state_);
    for (auto& job : batch) job();
    const auto now = clock::now();
    if (after_pending && now - last_after >= min_gap) {
      if (after_batch) after_batch();
      after_pending = false;
      last_after = now;
    }
    if (now >= next_tick) {
      tick();
      next_tick = clock::now() + period;
    }
  }
}

}  // namespace trustalloc::service
