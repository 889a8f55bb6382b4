// service::EventLoop::run_or_post: a lone input runs on the caller's thread when the loop is
// idle, and is posted otherwise (never waits for the loop, never runs inside the loop's work).
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/runtime.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace trustalloc::service {
namespace {

using namespace std::chrono_literals;

// A loop on its own thread that records, in order, what ran where.
struct RunningLoop {
  EventLoop loop;
  std::mutex mutex;
  std::vector<std::pair<std::string, std::thread::id>> ran;  // job name or "after", and where
  EventLoop::Hooks hooks;
  std::thread thread;

  // With a gap, a coalesced hook is recorded too ("coalesced").
  explicit RunningLoop(std::optional<std::chrono::microseconds> coalesce_gap = std::nullopt) {
    hooks.tick_period = 5ms;
    hooks.after_jobs = [this] { note("after"); };
    if (coalesce_gap) {
      hooks.coalesce_gap = *coalesce_gap;
      hooks.coalesced = [this] { note("coalesced"); };
    }
    thread = std::thread([this] { loop.run(hooks); });
    // Started once a posted job has run (run() has its hooks by then).
    std::promise<void> started;
    loop.post([&] { started.set_value(); });
    started.get_future().wait();
    wait_for("after");  // the hooks of that first batch
    if (coalesce_gap) wait_for("coalesced");
    std::lock_guard<std::mutex> l(mutex);
    ran.clear();
  }
  ~RunningLoop() {
    loop.quit();
    thread.join();
  }
  void note(const std::string& what) {
    std::lock_guard<std::mutex> l(mutex);
    ran.emplace_back(what, std::this_thread::get_id());
  }
  std::function<void()> job(const std::string& name) {
    return [this, name] { note(name); };
  }
  void wait_for(const std::string& what, std::size_t count = 1) {
    for (int i = 0; i < 2000; ++i) {
      {
        std::lock_guard<std::mutex> l(mutex);
        std::size_t n = 0;
        for (const auto& r : ran) n += r.first == what;
        if (n >= count) return;
      }
      std::this_thread::sleep_for(1ms);
    }
    FAIL() << "'" << what << "' never ran";
  }
};

TEST(EventLoop, AJobForAnIdleLoopRunsOnTheCallersThreadFollowedByTheAfterJobsHook) {
  RunningLoop l;
  EXPECT_TRUE(l.loop.run_or_post(l.job("task")));
  std::lock_guard<std::mutex> lock(l.mutex);
  ASSERT_EQ(l.ran.size(), 2u);
  EXPECT_EQ(l.ran[0].first, "task");
  EXPECT_EQ(l.ran[0].second, std::this_thread::get_id());
  EXPECT_EQ(l.ran[1].first, "after");
  EXPECT_EQ(l.ran[1].second, std::this_thread::get_id());
}

// The state snapshot of a lone input goes out on the caller's thread too (an agent answering a
// result wakes no second thread); within the gap of the previous one it waits for the loop.
TEST(EventLoop, TheCoalescedHookRunsInPlaceWhenItsGapAllowsAndOnTheLoopThreadOtherwise) {
  RunningLoop l(500ms);
  std::this_thread::sleep_for(550ms);  // the gap since the first batch's snapshot
  const auto caller = std::this_thread::get_id();
  EXPECT_TRUE(l.loop.run_or_post(l.job("first")));
  EXPECT_TRUE(l.loop.run_or_post(l.job("second")));  // within 500 ms of the first's snapshot
  l.wait_for("coalesced", 2);
  std::lock_guard<std::mutex> lock(l.mutex);
  ASSERT_EQ(l.ran.size(), 6u);
  const std::vector<std::string> order = {"first",  "after", "coalesced",
                                          "second", "after", "coalesced"};
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(l.ran[i].first, order[i]) << i;
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(l.ran[i].second, caller) << l.ran[i].first;
  EXPECT_NE(l.ran[5].second, caller) << "the second snapshot waited out its gap on the loop thread";
}

// A coordinator ticks rarely while idle and often while something is timed: a job (posted, or
// run on the caller's thread) that shortens the period brings the next tick forward.
TEST(EventLoop, AJobThatShortensTheTickPeriodBringsTheNextTickForward) {
  for (const bool in_place : {false, true}) {
    EventLoop loop;
    EventLoop::Hooks hooks;
    hooks.tick_period = std::chrono::milliseconds(60000);
    std::atomic<int> ticks{0};
    hooks.tick = [&] { ++ticks; };
    std::thread thread([&] { loop.run(hooks); });
    std::promise<void> started;
    loop.post([&] { started.set_value(); });
    started.get_future().wait();
    std::this_thread::sleep_for(20ms);  // the loop asleep until its next tick, a minute away
    auto shorten = [&] { hooks.tick_period = 5ms; };
    if (in_place) {
      EXPECT_TRUE(loop.run_or_post(shorten));
    } else {
      loop.post(shorten);
    }
    for (int i = 0; i < 2000 && ticks.load() == 0; ++i) std::this_thread::sleep_for(1ms);
    EXPECT_GT(ticks.load(), 0) << (in_place ? "run in place" : "posted");
    loop.quit();
    thread.join();
  }
}

TEST(EventLoop, AJobForABusyLoopIsPostedAndRunsAfterWhatWasBeforeIt) {
  RunningLoop l;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> busy{false};
  l.loop.post([&] {
    busy = true;
    released.wait();
    l.note("slow");
  });
  while (!busy) std::this_thread::sleep_for(1ms);
  const auto caller = std::this_thread::get_id();
  EXPECT_FALSE(l.loop.run_or_post(l.job("task")));  // returns at once: never waits for the loop
  release.set_value();
  l.wait_for("task");
  std::lock_guard<std::mutex> lock(l.mutex);
  ASSERT_GE(l.ran.size(), 3u);
  EXPECT_EQ(l.ran[0].first, "slow");
  EXPECT_EQ(l.ran[1].first, "after");
  EXPECT_EQ(l.ran[2].first, "task");
  EXPECT_NE(l.ran[2].second, caller) << "posted: the loop thread ran it";
}

TEST(EventLoop, FromInsideTheLoopsWorkAJobIsPostedNotRunInPlace) {
  RunningLoop l;
  std::atomic<int> inline_runs{0};
  l.loop.post([&] {
    // As a publish that Fast DDS delivers in-process to a reader of this very process would.
    inline_runs += l.loop.run_or_post(l.job("nested"));
    l.note("outer");
  });
  l.wait_for("nested");
  EXPECT_EQ(inline_runs, 0);
  std::lock_guard<std::mutex> lock(l.mutex);
  ASSERT_GE(l.ran.size(), 3u);
  EXPECT_EQ(l.ran[0].first, "outer");
  EXPECT_EQ(l.ran[1].first, "after");
  EXPECT_EQ(l.ran[2].first, "nested");
}

TEST(EventLoop, BeforeTheLoopRunsAJobIsPosted) {
  EventLoop loop;
  bool ran = false;
  EXPECT_FALSE(loop.run_or_post([&] { ran = true; }));
  EXPECT_FALSE(ran);
  EventLoop::Hooks hooks;
  hooks.tick_period = 1ms;
  hooks.after_jobs = [&] { loop.quit(); };
  loop.run(hooks);  // runs the posted job, then quits
  EXPECT_TRUE(ran);
}

}  // namespace
}  // namespace trustalloc::service

namespace trustalloc::service {
namespace {

// A job that throws (on the loop thread or on the DDS thread that ran it in place) ends the loop
// with what failed: the main can then delete its DDS entities and exit with failure.
TEST(EventLoop, AJobThatThrowsEndsTheLoopWithWhatFailedAndNothingReachesTheCaller) {
  EventLoop loop;
  EventLoop::Hooks hooks;
  hooks.tick_period = 5ms;
  std::atomic<bool> after_ran{false};
  hooks.after_jobs = [&] { after_ran = true; };
  std::thread thread([&] { loop.run(hooks); });
  // Wait until it runs, then throw from an inline job, as a DDS listener thread would run it.
  std::promise<void> started;
  loop.post([&] { started.set_value(); });
  started.get_future().wait();
  while (!after_ran) std::this_thread::sleep_for(1ms);
  bool ran_here = false;
  for (int i = 0; i < 1000 && !ran_here; ++i) {
    ran_here = loop.run_or_post([] { throw std::runtime_error("database is locked"); });
    if (!ran_here) std::this_thread::sleep_for(1ms);
  }
  thread.join();  // run() returned by itself
  EXPECT_TRUE(ran_here);
  EXPECT_EQ(loop.failure(), "an input: database is locked");
  EXPECT_FALSE(launch::stop_requested())
      << "the loop ends; the process-wide stop flag is the signals'";
}

TEST(EventLoop, AHookThatThrowsEndsTheLoopToo) {
  EventLoop loop;
  EventLoop::Hooks hooks;
  hooks.tick_period = 1ms;
  hooks.tick = [] { throw std::invalid_argument("no agent 7"); };
  loop.run(hooks);  // returns
  EXPECT_EQ(loop.failure(), "the periodic tick: no agent 7");
}

}  // namespace
}  // namespace trustalloc::service

namespace trustalloc::service {
namespace {

// A process whose teardown hangs (as Fast DDS 2.9's can, deleting a writer) still exits, with
// the code it meant to exit with.
TEST(Teardown, AProcessThatHangsAfterItsWorkExitsWithItsCodeAnyway) {
  const auto started = std::chrono::steady_clock::now();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    exit_if_teardown_hangs(0.2, 7, "test");
    std::this_thread::sleep_for(std::chrono::seconds(30));  // the hang
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(10));
}

}  // namespace
}  // namespace trustalloc::service
