#include "trustalloc/launch/runtime.hpp"

#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>

namespace trustalloc::launch {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  // A service that cannot start (say its DDS Security credentials are bad: the bus names the
  // file) exits with the reason on one line and status 1, instead of an abort and a core dump.
  std::set_terminate([] {
    if (auto e = std::current_exception()) {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        std::fprintf(stderr, "fatal: %s\n", x.what());
      } catch (...) {
        std::fprintf(stderr, "fatal: an unknown exception\n");
      }
      std::fflush(stderr);
      std::_Exit(1);
    }
    std::abort();
  });
}

bool stop_requested() {
  return g_stop.load();
}
void request_stop() {
  g_stop.store(true);
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& name) {
  if (auto existing = spdlog::get(name)) return existing;
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("%H:%M:%S.%f %n %^%l%$ %v");
  spdlog::cfg::load_env_levels();
  return logger;
}

}  // namespace trustalloc::launch
