#include "trustalloc/launch/shared_memory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace trustalloc::launch {

std::vector<std::string> shared_memory_files_of(pid_t pid, int domain) {
  namespace fs = std::filesystem;
  const int first_port = 7400 + 250 * domain, last_port = first_port + 250;
  char pid_bytes[8];
  std::snprintf(pid_bytes, sizeof pid_bytes, "%02x.%02x", pid & 0xff, (pid >> 8) & 0xff);
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = f.path().filename().string();
    bool ours = false;
    const auto at = name.find("fastrtps_port");
    if (at != std::string::npos) {
      const int port = std::atoi(name.c_str() + at + 13);
      ours = port >= first_port && port < last_port;
    } else if (name.rfind("fast_datasharing_", 0) == 0) {
      ours = name.compare(17 + 12, 5, pid_bytes) == 0;  // "01.0f.hh.hh." then the pid bytes
    }
    if (ours) files.push_back(name);
  }
  return files;
}

void remove_shared_memory_of(pid_t pid, int domain) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& name : shared_memory_files_of(pid, domain)) fs::remove("/dev/shm/" + name, ec);
  // Its global segment: `fastrtps_<id>` with a lock file `fastrtps_<id>_el` that a live owner
  // holds locked. A lock we can take is a dead owner's.
  for (const auto& f : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("fastrtps_", 0) != 0 || name.size() < 3 ||
        name.compare(name.size() - 3, 3, "_el") != 0)
      continue;
    const int fd = open(f.path().c_str(), O_RDWR);
    if (fd < 0) continue;
    const bool dead = flock(fd, LOCK_EX | LOCK_NB) == 0;
    close(fd);
    if (dead && name.rfind("fastrtps_port", 0) != 0) {
      fs::remove(f.path(), ec);
      fs::remove(f.path().string().substr(0, f.path().string().size() - 3), ec);
    }
  }
}

}  // namespace trustalloc::launch
