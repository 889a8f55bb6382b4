#include "trustalloc/service/coordinator_service.hpp"

#include <algorithm>
#include <map>

namespace trustalloc::service {

namespace {

// The writer of a topic the team can do without; when the middleware refuses it (DDS Security:
// credentials whose permissions predate the topic), says what the team does instead.
bool optional_writer(dds::Bus& bus, dds::Topic t, const char* without, spdlog::logger& log) {
  if (bus.try_advertise(t)) return true;
  log.warn(
      "{}. With DDS Security, credentials made before {} existed lack it: run `trustalloc "
      "security init` again",
      without, dds::topic_name(t));
  return false;
}

}  // namespace

DdsCoordinatorPort::DdsCoordinatorPort(dds::Bus& bus, const Scenario& scenario, spdlog::logger& log)
    : bus_(bus), log_(log) {
  for (auto t : {dds::Topic::Assignments, dds::Topic::CoordinatorStatus, dds::Topic::Results})
    bus_.advertise(t);
  // Only the ask protocol announces tasks; a writer nobody needs still asserts its liveliness to
  // every agent three times a second.
  announces_ = scenario.team.protocol == Protocol::Ask;
  if (announces_) bus_.advertise(dds::Topic::Announcements);
  // Direct delivery is an optimisation: without it the team runs on the broadcast alone.
  direct_ = optional_writer(
      bus_, dds::Topic::DirectAssignments,
      "direct delivery of decisions is off; decisions go on the broadcast only", log_);
  // The team's description is for clients outside the team (docs/interop.md).
  team_topic_ = optional_writer(
      bus_, dds::Topic::Team,
      "the team's description is not published; a client must read the scenario instead", log_);
  if (!scenario.team.negotiation.enabled) return;
  // As for direct delivery: the broadcast does it all.
  direct_calls_ =
      optional_writer(bus_, dds::Topic::DirectCalls,
                      "negotiation rounds go to every agent, not only the parties", log_);
  if (!direct_calls_) bus_.advertise(dds::Topic::NegotiationCalls);
  bus_.advertise(dds::Topic::NegotiationTranscripts);
}

void DdsCoordinatorPort::publish(const negotiation::Call& call) {
  // A round goes to its parties only: the agents counted as agreeing hear nothing of it.
  if (!direct_calls_) {
    bus_.publish(call);
    return;
  }
  for (AgentIndex party : call.parties) bus_.publish_direct(party, call);
}

void DdsCoordinatorPort::publish(const std::vector<TaskResult>& results) {
  bus_.publish(results);
  if (!announces_) return;
  for (const auto& r : results) bus_.unregister_announcement(r.decision.task_id);
}

void DdsCoordinatorPort::publish(const std::vector<Assignment>& decisions) {
  if (direct_ && decisions.size() == 1) {
    bus_.publish_direct(decisions.front().assignee, decisions);
  } else if (direct_) {  // a burst, or every decision in force after a take-over: per assignee
    std::map<AgentIndex, std::vector<Assignment>> to;
    for (const auto& d : decisions) to[d.assignee].push_back(d);
    for (const auto& [assignee, own] : to) bus_.publish_direct(assignee, own);
  }
  bus_.publish(decisions);
}

dds::RejectionHandler coordinator_rejections(EventLoop& loop, node::CoordinatorNode* const& node) {
  return [&loop, &node](Rejection r, dds::Topic t, const std::string& sender) {
    loop.post([&node, r, t, sender] {
      if (node)
        node->on_rejected(r, dds::topic_name(t), sender, t == dds::Topic::NegotiationReplies,
                          monotonic_seconds());
    });
  };
}

void run_coordinator(dds::Bus& bus, EventLoop& loop, node::CoordinatorNode& node,
                     const Scenario& scenario, bool standby, spdlog::logger& log) {
  bus.on_incompatible_qos([&log](dds::Topic, const std::string& what) { log.warn("{}", what); });
  // Each input is handled on the event thread, stamped when it runs.
  auto later = [&loop, &node](auto input) {
    return [&loop, &node, input](const auto& m) {
      loop.post([&node, input, m] { (node.*input)(m, monotonic_seconds()); });
    };
  };
  if (scenario.team.negotiation.enabled)
    bus.on_negotiation_reply(later(&node::CoordinatorNode::on_reply));
  // A task request is decided on the DDS thread that delivered it when the event thread is idle
  // (EventLoop::run_or_post): the decision goes out without waking another thread.
  bus.on_task_request([&](const TaskRequest& t) {
    const double heard_at = monotonic_seconds();
    loop.run_or_post([&, t, heard_at] {
      log.debug("task {} heard at {:.6f}, handled at {:.6f}", t.task_id, heard_at,
                monotonic_seconds());
      node.on_task(t, monotonic_seconds());
    });
  });
  bus.on_beliefs(later(&node::CoordinatorNode::on_beliefs));
  bus.on_preference(later(&node::CoordinatorNode::on_preference));
  bus.on_outcome(later(&node::CoordinatorNode::on_outcome));
  bus.on_agent_status(later(&node::CoordinatorNode::on_agent_status));
  if (standby) {
    bus.on_assignment(later(&node::CoordinatorNode::on_decision));
    bus.on_result(later(&node::CoordinatorNode::on_result));
    bus.on_coordinator_status([&](const CoordinatorStatus& s) {
      if (s.finished) loop.post([&node, s] { node.on_primary_status(s); });
    });
    bus.on_coordinator_lost([&](const std::string& writer) {
      loop.post([&node, writer] { node.on_primary_lost(writer, monotonic_seconds()); });
    });
  }
  bus.on_agent_lost([&](const std::string& writer, std::optional<AgentIndex> agent) {
    loop.post([&node, writer, agent] { node.on_agent_lost(writer, agent, monotonic_seconds()); });
  });
  // An agent renews its lease by assertions while its status is unchanged: back is when its
  // liveliness is, not only when a new status sample comes.
  bus.on_agent_back([&](const std::string&, std::optional<AgentIndex> agent) {
    loop.post([&node, agent] { node.on_agent_back(agent, monotonic_seconds()); });
  });
  // 20 ms while something is timed (a negotiation round's deadline); an idle coordinator of a
  // big team woke 50 times a second for nothing. Held results are due sooner.
  EventLoop::Hooks hooks;
  const auto period = [&] {
    const double due =
        std::min(node.timing() ? 0.020 : 0.250, node.next_results_in(monotonic_seconds()));
    hooks.tick_period = std::chrono::milliseconds(std::max(1, static_cast<int>(due * 1000)));
  };
  hooks.tick_period = std::chrono::milliseconds(20);
  hooks.after_jobs = [&] {
    node.after_inputs(monotonic_seconds());  // every decision of a burst of inputs in one sample
    period();
  };
  hooks.tick = [&] {
    node.tick(monotonic_seconds());
    period();
  };
  loop.run(hooks);
  // The loop is done: DDS threads only post from now on, and nothing runs the node but us.
  if (loop.failure().empty()) node.stop(monotonic_seconds());
}

}  // namespace trustalloc::service
