// ros-bridge — lets ROS 2 nodes use a team: republishes its assignments, results and status on
// ROS 2 topics (rt/trustalloc/..., trustalloc_msgs::msg::dds_::..._ types, ROS 2's default QoS)
// and feeds the requests of rt/trustalloc/task_requests, validated, to the team as one declared
// task source. The rules are dds::BridgeLogic, the ROS 2 side dds::RosBridge (libs/dds); the
// process's work is service::run_ros_bridge (services/common). docs/interop.md, "ROS 2".
#include "trustalloc/dds/ros_bridge.hpp"
#include "trustalloc/launch/runtime.hpp"
#include "trustalloc/service/ros_bridge_service.hpp"
#include "trustalloc/service/runtime.hpp"
#include "trustalloc/service/service_config.hpp"

#include <memory>
#include <stdexcept>

using namespace trustalloc;

int main(int argc, char** argv) {
  CLI::App app{"ros-bridge: a team's tasks, decisions, results and status on ROS 2 topics"};
  service::ConfigFlags flags(app);
  std::string source = "ros-bridge";
  app.add_option("--source", source,
                 "The source id of the bridged requests (declared in the "
                 "scenario's `sources`)")
      ->capture_default_str();
  int ros_domain = -1;
  app.add_option("--ros-domain", ros_domain, "The ROS 2 side's domain (default: the team's)");
  auto log = launch::make_logger("ros-bridge");
  auto startup = service::start(app, argc, argv, flags, *log);
  if (startup.exit_code) return *startup.exit_code;
  const service::ServiceConfig config = startup.config;
  const Scenario scenario = std::move(startup.scenario);
  std::unique_ptr<dds::BridgeLogic> logic;
  try {
    logic = std::make_unique<dds::BridgeLogic>(scenario, source);
  } catch (const std::invalid_argument& e) {
    log->error("{}: sources: {}", config.scenario, e.what());
    return 2;
  }
  launch::install_stop_handlers();

  service::EventLoop loop;  // before the bus and the bridge, whose handlers post to it
  dds::Bus bus(scenario, config.bus("ros-bridge"),
               [&](Rejection r, dds::Topic t, const std::string& sender) {
                 log->warn("dropped a sample on {} from {}: {}", dds::topic_name(t), sender,
                           rejection_key(r));
               });
  dds::RosBridgeOptions ros_options;
  ros_options.domain = ros_domain >= 0 ? ros_domain : config.domain;
  ros_options.qos_file = config.qos;
  ros_options.transport = config.transport;
  dds::RosBridge ros(ros_options);
  log->info("team on domain {}, ROS 2 on domain {}", config.domain, ros_options.domain);
  const int code = service::run_ros_bridge(bus, ros, *logic, loop, *log);
  service::exit_if_teardown_hangs(10.0, code, "ros-bridge");
  service::write_provenance(config, "ros-bridge", bus, *log);
  return code;
}
