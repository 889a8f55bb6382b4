#pragma once
/// What a process killed with SIGKILL leaves in /dev/shm: Fast DDS's shared-memory transport
/// files and data-sharing segments. Used by `trustalloc team run` after a fault and by the tests.

#include <sys/types.h>

namespace trustalloc::service {

/// Removes the Fast DDS files of the dead process `pid`: the shared-memory ports of DDS domain
/// `domain` (every other participant of that domain must have closed: the ports are shared),
/// its data-sharing segments (named by its GUID prefix, whose bytes 4–5 are its pid,
/// little-endian), and global segments whose lock file no live process holds.
void remove_shared_memory_of(pid_t pid, int domain);

}  // namespace trustalloc::service
