#pragma once
/// Child processes of a command (`team run`, the benches): started with posix_spawn, output to
/// a log file, stopped with SIGTERM and then SIGKILL.

#include <sys/types.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

namespace trustalloc::launch {

/// A started child.
struct Child {
  std::string name;  ///< for messages
  pid_t pid = -1;    ///< its process id
  int status = 0;    ///< waitpid status once exited
  bool exited = false;
  /// What stop_all asks it to stop with: fast-discovery-server cleans its shared-memory files
  /// in /dev/shm on SIGINT only (measured: SIGTERM leaves them).
  int stop_signal = SIGTERM;
};

/// The directory of the running executable (the other binaries sit beside it).
std::filesystem::path own_directory();

/// Starts `binary args...` with stdin from /dev/null and stdout+stderr into `log` (truncated,
/// or appended to when `append`). A binary without a '/' is looked up in PATH.
Child spawn(const std::string& name, const std::filesystem::path& binary,
            std::vector<std::string> args, const std::filesystem::path& log, bool append = false);

/// True once the child has exited (waits for it when `block`).
bool reap(Child& child, bool block);

/// CPU seconds (user + system) the child has used so far, from /proc/PID/stat; NaN once it
/// was reaped (or when the file cannot be read).
double cpu_seconds(const Child& child);

/// Resident memory of process `pid` in KiB (VmRSS in /proc/PID/status); -1 when it is gone.
long resident_kb(pid_t pid);

/// The processes whose parent is `parent` (from /proc), in no particular order.
std::vector<pid_t> children_of(pid_t parent);

/// A process's command name (/proc/PID/comm); empty when it is gone.
std::string command_of(pid_t pid);

/// SIGTERM to every child still running, 5 s of grace, then SIGKILL.
void stop_all(std::vector<Child>& children);

/// A team's processes: whoever still runs is stopped (stop_all) when it goes, also by an
/// exception.
struct Team {
  std::vector<Child> children;
  ~Team() { stop_all(children); }
};

}  // namespace trustalloc::launch
