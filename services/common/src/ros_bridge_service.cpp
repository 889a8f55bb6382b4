#include "trustalloc/service/ros_bridge_service.hpp"

#include "trustalloc/service/runtime.hpp"

namespace trustalloc::service {

int run_ros_bridge(dds::Bus& bus, dds::RosBridge& ros, dds::BridgeLogic& logic, EventLoop& loop,
                   spdlog::logger& log) {
  namespace ros2 = dds::ros2;
  bus.on_incompatible_qos([&log](dds::Topic, const std::string& what) { log.warn("{}", what); });
  bus.advertise(dds::Topic::TaskRequests);
  ros.publish(logic.status());

  ros.on_request(
      [&](const ros2::TaskRequest& request, const std::string& sender) {
        loop.run_or_post([&, request, sender] {
          auto admitted = logic.admit(request);
          if (const auto* task = std::get_if<TaskRequest>(&admitted)) {
            if (!bus.publish(*task))
              log.error("task {} was refused by the middleware", task->task_id);
            return;
          }
          const auto& refused = std::get<ros2::Rejection>(admitted);
          log.warn("dropped a sample on {} from {} (client '{}', task {}): {}", ros2::kTaskRequests,
                   sender, refused.client_id, refused.task_id, refused.reason);
          ros.publish(refused);
          ros.publish(logic.status());
        });
      },
      [&](const std::string& sender) {
        loop.post([&, sender] {
          logic.undecodable();
          log.warn("dropped a sample on {} from {}: {}", ros2::kTaskRequests, sender,
                   rejection_key(Rejection::Undecodable));
          ros.publish(logic.status());
        });
      });
  bus.on_assignment(
      [&](const Assignment& a) { loop.run_or_post([&, a] { ros.publish(logic.to_ros(a)); }); });
  bus.on_result(
      [&](const TaskResult& r) { loop.run_or_post([&, r] { ros.publish(logic.to_ros(r)); }); });
  bus.on_coordinator_status([&](const CoordinatorStatus& s) {
    loop.run_or_post([&, s] { ros.publish(logic.to_ros(s)); });
  });
  log.info("bridging ROS 2 (rt/trustalloc/...) to the team as source '{}'", logic.source());
  loop.run({});
  // What the team said last (its final results) still reaches the ROS 2 subscribers.
  // A subscriber that has left without saying so (killed) is still matched: give up after 1 s.
  if (!ros.flush(1.0)) log.info("the last samples were not all acknowledged within 1 s");
  log.info("stopping: {} requests bridged, {} refused", logic.status().requests_bridged,
           logic.status().requests_rejected);
  return loop.failure().empty() ? 0 : 1;
}

}  // namespace trustalloc::service
