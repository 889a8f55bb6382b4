#pragma once
/// What a process killed with SIGKILL leaves in /dev/shm: Fast DDS's shared-memory transport
/// files and data-sharing segments. Used by `trustalloc team run` after a fault and by the tests.

#include <sys/types.h>

#include <string>
#include <vector>

namespace trustalloc::launch {

/// The Fast DDS files in /dev/shm (names) of the process `pid` and of DDS domain `domain`: the
/// shared-memory ports of the domain (also its other participants': the ports are shared) and
/// the data-sharing segments of `pid` (named by its GUID prefix, whose bytes 4–5 are its pid,
/// little-endian). With the project's QoS (UDPv4 only, data sharing off) there are none.
std::vector<std::string> shared_memory_files_of(pid_t pid, int domain);

/// Removes the Fast DDS files of the dead process `pid`: shared_memory_files_of(pid, domain)
/// (every other participant of that domain must have closed) and global segments whose lock
/// file no live process holds.
void remove_shared_memory_of(pid_t pid, int domain);

}  // namespace trustalloc::launch
