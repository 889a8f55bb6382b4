#pragma once
/// The other side of process.hpp: how a process of a team stops and logs. SIGTERM (stop_all's
/// first signal) or SIGINT only sets a flag, so that the process deletes every DDS entity before
/// it exits (a process killed mid-way leaves files in /dev/shm); it logs to stderr, the log file
/// spawn gave it. The services, the benches and `trustalloc rogue` run this way.

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace trustalloc::launch {

/// Installs SIGINT/SIGTERM handlers that only set a flag, so that the main thread can delete
/// every DDS entity before exiting (a process killed mid-way leaves files in /dev/shm).
void install_stop_handlers();
/// True once SIGINT or SIGTERM arrived (or request_stop was called).
bool stop_requested();
/// Asks the process to stop, as a signal would.
void request_stop();

/// A named stderr logger; levels from SPDLOG_LEVEL (e.g. "coordinator=debug").
std::shared_ptr<spdlog::logger> make_logger(const std::string& name);

}  // namespace trustalloc::launch
