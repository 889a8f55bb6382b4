#pragma once
/// A private network for one `team run --hosts N`: N Linux network namespaces ("hosts"), each
/// with an eth0 on a private subnet (10.77.0.0/24), all plugged into one Linux bridge that lives
/// in its own "switch" namespace. Nothing is created in the root namespace, so several labs run
/// side by side as long as their name prefixes differ. Needs root (CAP_SYS_ADMIN, CAP_NET_ADMIN)
/// and `ip` (iproute2).
///
/// Usage:
///   NetworkLab lab("ta7-", 3);        // ta7-h0, ta7-h1, ta7-h2 and ta7-sw
///   spawn(..., lab.exec_prefix(1) + {binary, args...});
///   lab.cut(1); ...; lab.restore(1);
///   // the destructor deletes every namespace (and with them the veths and the bridge)

#include <string>
#include <vector>

namespace trustalloc::launch {

/// Runs `args` (args[0] looked up in PATH) and waits; throws std::runtime_error naming the
/// command and quoting its stderr when it cannot start or exits non-zero. No shell is involved.
void run_checked(const std::vector<std::string>& args);

class NetworkLab {
 public:
  /// Creates `hosts` host namespaces `<prefix>h<i>` and the switch `<prefix>sw`. Throws
  /// std::runtime_error (with the failing `ip` command and its stderr) after removing whatever
  /// it had created.
  NetworkLab(std::string prefix, int hosts);
  /// Removes every namespace it created. Processes still running inside keep theirs alive
  /// (without a name) until they exit: stop them first.
  ~NetworkLab();
  NetworkLab(const NetworkLab&) = delete;
  NetworkLab& operator=(const NetworkLab&) = delete;

  int hosts() const { return static_cast<int>(hosts_.size()); }  ///< N
  const std::string& name(int host) const;                       ///< e.g. "ta7-h1"
  std::string address(int host) const;                           ///< e.g. "10.77.0.2"
  /// {"ip", "netns", "exec", name(host)}: put before a command to run it on that host.
  std::vector<std::string> exec_prefix(int host) const;
  /// Takes the host's link down (its veth end on the bridge): the host is cut off from every
  /// other host until restore(). Its own loopback still works.
  void cut(int host);
  /// Brings the host's link back up.
  void restore(int host);

 private:
  // Deletes the namespaces named so far, also when the constructor throws half-way.
  struct Created {
    std::vector<std::string> names;
    ~Created();
  };
  void check(int host) const;

  std::string switch_;
  std::vector<std::string> hosts_;
  Created created_;
};

}  // namespace trustalloc::launch
