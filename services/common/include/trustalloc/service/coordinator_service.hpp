#pragma once
/// The coordinator process around a node::CoordinatorNode: its Fast DDS port (which decides
/// what goes on the broadcast and what to one agent alone) and the wiring of the bus's inputs to
/// the node on the event loop. The rules of the process's life are the node's (libs/node).

#include "trustalloc/dds/bus.hpp"
#include "trustalloc/dds/handshake_watch.hpp"
#include "trustalloc/node/coordinator_node.hpp"
#include "trustalloc/service/runtime.hpp"

#include <spdlog/logger.h>

namespace trustalloc::service {

/// A coordinator node's port on the team's bus. Advertises the coordinator's topics.
class DdsCoordinatorPort : public node::CoordinatorPort {
 public:
  DdsCoordinatorPort(dds::Bus& bus, const Scenario& scenario, spdlog::logger& log);
  void publish(const TaskAnnouncement& announcement) override { bus_.publish(announcement); }
  /// To each party alone (DirectCalls), or on the broadcast when the credentials lack that topic.
  void publish(const negotiation::Call& call) override;
  void publish(const negotiation::Transcript& transcript) override { bus_.publish(transcript); }
  /// Each decision first to its assignee alone (DirectAssignments: an agent of the predict
  /// protocol reads its decisions there only, and hears them after one send instead of behind
  /// every teammate's copy), then all of them on the broadcast, one sample, for the tools and
  /// the agents without direct delivery (docs/architecture.md, "Who reads what").
  void publish(const std::vector<Assignment>& decisions) override;
  /// Then, with the ask protocol, the tasks' announcements are unregistered: a final task is
  /// never announced again, and the agents' readers forget it (Bus::unregister_announcement).
  void publish(const std::vector<TaskResult>& results) override;
  void publish_team(const std::string& coordinator_id) override {
    if (team_topic_) bus_.publish_team(coordinator_id);
  }
  void publish(const CoordinatorStatus& status) override { bus_.publish(status); }
  void assert_liveliness() override { bus_.assert_liveliness(); }
  /// The agents' readers of their own decisions: with direct delivery the agents reached in
  /// their own partitions (a tool's reader of the broadcast, or a second reader in one agent's
  /// partition, does not count), else the broadcast's readers.
  int decision_readers() const override {
    return direct_ ? bus_.agents_reached(dds::Topic::DirectAssignments)
                   : bus_.matched_readers(dds::Topic::Assignments);
  }
  bool check_handshakes(double now) override { return handshakes_.check(bus_, now, log_); }
  bool handshakes_settled(double now) const override { return handshakes_.settled(bus_, now); }

 private:
  dds::Bus& bus_;
  spdlog::logger& log_;
  dds::HandshakeWatch handshakes_;
  bool direct_ = false;        // decisions also sent to their assignee alone
  bool direct_calls_ = false;  // negotiation rounds sent to each party alone
  bool team_topic_ = false;    // the team's description published (trustalloc/team)
  bool announces_ = false;     // the ask protocol: every task announced
};

/// The bus's rejection handler for a coordinator: handed to `node` on the event loop (`node` is
/// set before the loop runs, after the bus exists).
dds::RejectionHandler coordinator_rejections(EventLoop& loop, node::CoordinatorNode* const& node);

/// Subscribes the coordinator's inputs (each handed to `node` on `loop`; a task request on the
/// DDS thread when the loop is idle) and runs the loop until a stop is requested.
void run_coordinator(dds::Bus& bus, EventLoop& loop, node::CoordinatorNode& node,
                     const Scenario& scenario, bool standby, spdlog::logger& log);

}  // namespace trustalloc::service
