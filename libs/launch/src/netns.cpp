#include "trustalloc/launch/netns.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

extern char** environ;

namespace trustalloc::launch {
namespace {

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Runs `args`; returns its exit status (-1: could not start) and what it wrote on stderr.
int run(const std::vector<std::string>& args, std::string& err) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    err = std::strerror(errno);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (rc != 0) {
    close(pipe_fds[0]);
    err = std::strerror(rc);
    return -1;
  }
  char buffer[1024];
  ssize_t n;
  while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0) err.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

void run_checked(const std::vector<std::string>& args) {
  std::string err;
  const int status = run(args, err);
  if (status == -1) throw std::runtime_error("cannot run '" + joined(args) + "': " + err);
  if (status != 0) {
    throw std::runtime_error("'" + joined(args) + "' failed (exit " + std::to_string(status) + ")" +
                             (err.empty() ? "" : ": " + err));
  }
}

NetworkLab::Created::~Created() {
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    std::string err;
    if (run({"ip", "netns", "delete", *it}, err) != 0) {
      std::cerr << "team: could not remove network namespace " << *it << ": " << err << "\n";
    }
  }
}

NetworkLab::NetworkLab(std::string prefix, int hosts) : switch_(prefix + "sw") {
  if (hosts < 1 || hosts > 250) throw std::invalid_argument("a network lab has 1 to 250 hosts");
  auto in = [](const std::string& ns, std::vector<std::string> args) {
    args.insert(args.begin(), {"ip", "-n", ns});
    run_checked(args);
  };
  run_checked({"ip", "netns", "add", switch_});
  created_.names.push_back(switch_);
  // No multicast snooping: without an IGMP querier on the bridge, snooping would forward a
  // group only to ports it saw a report from, and discovery by multicast would be at its mercy.
  in(switch_, {"link", "add", "br0", "type", "bridge", "mcast_snooping", "0"});
  in(switch_, {"link", "set", "br0", "up"});
  in(switch_, {"link", "set", "lo", "up"});
  for (int i = 0; i < hosts; ++i) {
    const std::string host = prefix + "h" + std::to_string(i);
    run_checked({"ip", "netns", "add", host});
    created_.names.push_back(host);
    hosts_.push_back(host);
    const std::string port = "p" + std::to_string(i);
    // Both ends are created inside namespaces: nothing appears in the root namespace.
    in(host, {"link", "add", "eth0", "type", "veth", "peer", "name", port, "netns", switch_});
    in(switch_, {"link", "set", port, "master", "br0"});
    in(switch_, {"link", "set", port, "up"});
    in(host, {"link", "set", "lo", "up"});
    in(host, {"addr", "add", address(i) + "/24", "dev", "eth0"});
    in(host, {"link", "set", "eth0", "up"});
    // Fast DDS's default discovery multicasts to 239.255.0.1: send it out of eth0.
    in(host, {"route", "add", "224.0.0.0/4", "dev", "eth0"});
  }
}

NetworkLab::~NetworkLab() = default;  // created_ removes the namespaces

void NetworkLab::check(int host) const {
  if (host < 0 || host >= hosts())
    throw std::out_of_range("no host " + std::to_string(host) + " in this lab");
}

const std::string& NetworkLab::name(int host) const {
  check(host);
  return hosts_[static_cast<std::size_t>(host)];
}

std::string NetworkLab::address(int host) const {
  return "10.77.0." + std::to_string(host + 1);
}

std::vector<std::string> NetworkLab::exec_prefix(int host) const {
  return {"ip", "netns", "exec", name(host)};
}

// The bridge side of the host's veth goes down: the host's eth0 loses its carrier but keeps its
// addresses and routes (taking eth0 itself down would delete the multicast route).
void NetworkLab::cut(int host) {
  check(host);
  run_checked({"ip", "-n", switch_, "link", "set", "p" + std::to_string(host), "down"});
}

void NetworkLab::restore(int host) {
  check(host);
  run_checked({"ip", "-n", switch_, "link", "set", "p" + std::to_string(host), "up"});
}

}  // namespace trustalloc::launch
