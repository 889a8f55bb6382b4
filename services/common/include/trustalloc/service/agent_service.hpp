#pragma once
/// The trust-agent process around a node::AgentNode: its Fast DDS port, the wiring of the bus's
/// inputs to the node on the event loop, and a person answering at a terminal or a script on
/// stdin. The rules of the process's life are the node's (libs/node); this is transport.
///
/// Usage (services/trust_agent/main.cpp):
///   dds::Bus bus(scenario, config.bus(id), agent_rejections(loop, node_ptr, log));
///   service::DdsAgentPort port(bus, scenario);
///   node::AgentNode node(scenario, self, incarnation, port, *log, options);
///   service::run_agent(bus, loop, node, scenario, self, *log);

#include "trustalloc/dds/bus.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/node/agent_node.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace trustalloc::service {

/// An agent node's port on the team's bus.
class DdsAgentPort : public node::AgentPort {
 public:
  DdsAgentPort(dds::Bus& bus, spdlog::logger& log) : bus_(bus), log_(log) {}
  void publish(const std::vector<Outcome>& outcomes) override { bus_.publish(outcomes); }
  void publish(const BeliefUpdate& update) override { bus_.publish(update); }
  void publish(const Preference& preference) override { bus_.publish(preference); }
  void publish(const negotiation::Reply& reply) override { bus_.publish(reply); }
  void publish(const AgentStatus& status) override { bus_.publish(status); }
  void assert_liveliness() override { bus_.assert_liveliness(); }
  bool coordinator_ready(double now) override;
  std::string waiting_for() const override;

 private:
  dds::Bus& bus_;
  spdlog::logger& log_;
  dds::HandshakeWatch handshakes_;  // DDS Security: a stalled handshake, while the team assembles
};

/// The node's options from the process's settings: its state database, the team's liveliness
/// scale, the shift's time scale on the steady clock (`execute`, a person's, is the caller's).
node::AgentOptions agent_options(const ServiceConfig& config, const Scenario& scenario);

/// The bus's rejection handler for an agent: counted and logged by `node` on the event loop
/// (`node` is set before the loop runs, after the bus exists).
dds::RejectionHandler agent_rejections(EventLoop& loop, node::AgentNode* const& node);

/// Subscribes the agent's inputs (each handed to `node` on `loop`, or on the DDS thread when the
/// loop is idle) and runs the loop until a stop is requested. `receipt`, when set, is told on the
/// DDS thread of each decision that names this agent (for `--receipts`).
void run_agent(dds::Bus& bus, EventLoop& loop, node::AgentNode& node, const Scenario& scenario,
               AgentIndex self, spdlog::logger& log,
               std::function<void(const Assignment&)> receipt = {});

/// How a person reports a task: asked at the terminal, or one line per task read from stdin
/// (s/f, success/failure, 1/0, over a shift optionally with the minutes it took: "s 1.5"; r to
/// refuse), and how loaded they are, on a line of its own at any
/// point ("load N", N from 1 rested to 9 exhausted; at the terminal they are asked once the
/// scenario's self-report period has passed). On its own thread, so the team never waits on a
/// prompt for anything but that person's task; the answer goes back to the node on the loop.
/// The prompt names the scenario's dimensions and, for a task of its list, what the task is.
class PersonAnswers {
 public:
  PersonAnswers(EventLoop& loop, node::AgentNode*& node, const Scenario& scenario, std::string self,
                bool prompt);
  ~PersonAnswers();  ///< leaves the thread behind if it sits in getline (it checks the stop flag)
  /// node::AgentOptions::execute; `ask_report`: ask how loaded they are first (the terminal).
  void ask(const Assignment& task, bool ask_report = false);

 private:
  // Shared with the thread, which may outlive this object while it sits in getline.
  struct Queue {
    std::deque<std::pair<Assignment, bool>> tasks;  // with ask_report
    std::mutex mutex;
    std::condition_variable ready;
  };
  std::shared_ptr<Queue> queue_ = std::make_shared<Queue>();
  std::thread thread_;
};

/// When each of an agent's decisions arrived (monotonic seconds, on the DDS thread), written as
/// `TASK SECONDS` lines at exit: `--receipts`, for `trustalloc bench e2e`.
class Receipts {
 public:
  Receipts(std::string file, AgentIndex self) : file_(std::move(file)), self_(self) {}
  void note(const Assignment& a);
  void write(spdlog::logger& log) const;  ///< nothing without a file
  bool enabled() const { return !file_.empty(); }

 private:
  std::string file_;
  AgentIndex self_;
  mutable std::mutex mutex_;
  std::vector<std::pair<std::uint64_t, double>> arrivals_;
};

}  // namespace trustalloc::service
