#include "trustalloc/service/runtime.hpp"

#include "trustalloc/launch/runtime.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>

namespace trustalloc::service {

void exit_if_teardown_hangs(double seconds, int code, const std::string& who) {
  std::thread([seconds, code, who] {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::fprintf(
        stderr, "%s: still deleting its DDS entities after %.0f s (a Fast DDS 2.9 hang); exiting\n",
        who.c_str(), seconds);
    std::fflush(stderr);
    std::_Exit(code);
  }).detach();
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

bool EventLoop::run_or_post(std::function<void()> job) {
  if (owner_.load() == std::this_thread::get_id()) {  // inside the loop's work already
    post(std::move(job));
    return false;
  }
  std::unique_lock<std::mutex> state(state_, std::try_to_lock);
  if (!state.owns_lock() || !hooks_) {
    state = {};
    post(std::move(job));
    return false;
  }
  std::deque<std::function<void()>> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (quit_) return false;  // as a post would: never run
    batch.swap(jobs_);        // what was queued first runs first
  }
  owner_.store(std::this_thread::get_id());
  const auto period = hooks_->tick_period;
  run_batch(batch, &job);
  // The coalesced hook too, when its gap allows: the loop thread is not woken at all.
  coalesce_if_due(std::chrono::steady_clock::now());
  owner_.store(std::thread::id{});
  const bool poke = (coalesced_pending_ && hooks_->coalesced) || hooks_->tick_period < period;
  state.unlock();
  // The loop thread runs the coalesced hook when its gap allows, and times its next tick by a
  // period the job shortened.
  if (poke) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      poked_ = true;
    }
    ready_.notify_one();
  }
  return true;
}

void EventLoop::guarded(const char* what, const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(failure_mutex_);
      if (failure_.empty()) failure_ = std::string(what) + ": " + e.what();
    }
    spdlog::error("{} failed: {}; stopping", what, e.what());
    // quit() takes mutex_, never held while a job runs.
    quit();
  }
}

void EventLoop::coalesce_if_due(std::chrono::steady_clock::time_point now) {
  if (!coalesced_pending_ || now - last_coalesced_ < hooks_->coalesce_gap) return;
  if (hooks_->coalesced) guarded("publishing the state", hooks_->coalesced);
  coalesced_pending_ = false;
  last_coalesced_ = now;
}

std::string EventLoop::failure() const {
  std::lock_guard<std::mutex> lock(failure_mutex_);
  return failure_;
}

void EventLoop::run_batch(std::deque<std::function<void()>>& batch, std::function<void()>* extra) {
  for (auto& job : batch) guarded("an input", job);
  if (extra) guarded("an input", *extra);
  if (!batch.empty() || extra) {
    if (hooks_->after_jobs) guarded("publishing what the inputs decided", hooks_->after_jobs);
    coalesced_pending_ = true;
  }
}

void EventLoop::run(const Hooks& hooks) {
  using clock = std::chrono::steady_clock;
  {
    std::lock_guard<std::mutex> state(state_);
    hooks_ = &hooks;
    coalesced_pending_ = false;
    last_coalesced_ = clock::now() - hooks.coalesce_gap;
  }
  auto next_tick = clock::now() + hooks.tick_period;
  bool coalesced_pending = false;  // copies of coalesced_pending_ and last_coalesced_ for the wait
  auto last_coalesced = clock::now() - hooks.coalesce_gap;
  while (!launch::stop_requested()) {
    std::deque<std::function<void()>> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // A pending coalesced hook that must wait out its gap bounds the sleep.
      const auto wake =
          coalesced_pending ? std::min(next_tick, last_coalesced + hooks.coalesce_gap) : next_tick;
      ready_.wait_until(lock, wake, [&] { return quit_ || poked_ || !jobs_.empty(); });
      if (quit_) break;
      poked_ = false;
      batch.swap(jobs_);
    }
    std::lock_guard<std::mutex> state(state_);
    owner_.store(std::this_thread::get_id());
    run_batch(batch, nullptr);
    const auto now = clock::now();
    next_tick = std::min(next_tick, now + hooks.tick_period);  // a period the batch shortened
    coalesce_if_due(now);
    if (now >= next_tick) {
      if (hooks.tick) guarded("the periodic tick", hooks.tick);
      next_tick = clock::now() + hooks.tick_period;
    }
    owner_.store(std::thread::id{});
    coalesced_pending = coalesced_pending_;
    last_coalesced = last_coalesced_;
  }
  std::lock_guard<std::mutex> state(state_);
  hooks_ = nullptr;
}

}  // namespace trustalloc::service
