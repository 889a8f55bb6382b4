#pragma once
/// The ros-bridge process: the team's bus on one side (a task source `logic.source()`, a reader
/// of assignments, results and coordinator status), ROS 2's topics on the other
/// (dds/ros_bridge.hpp, docs/interop.md "ROS 2").
///
/// Usage (services/ros_bridge/main.cpp):
///   service::EventLoop loop;
///   dds::BridgeLogic logic(scenario, source);
///   dds::Bus bus(scenario, config.bus("ros-bridge"), on_reject);
///   dds::RosBridge ros({.domain = ros_domain, .qos_file = config.qos});
///   service::run_ros_bridge(bus, ros, logic, loop, *log);

#include "trustalloc/dds/bus.hpp"
#include "trustalloc/dds/ros_bridge.hpp"
#include "trustalloc/service/runtime.hpp"

#include <spdlog/logger.h>

namespace trustalloc::service {

/// Runs until a stop is asked: every ROS 2 request through `logic` (the admitted ones to the team,
/// each refused one on rt/trustalloc/rejections and in the log with its sender; a sample that
/// does not decode dropped, counted and logged with its sender), every decision, result and
/// coordinator status of the team to ROS 2. State on `loop`'s thread; the loop must outlive
/// `bus` and `ros`, whose handlers post to it (declare it first). The process's exit
/// code: 1 when a job failed.
int run_ros_bridge(dds::Bus& bus, dds::RosBridge& ros, dds::BridgeLogic& logic, EventLoop& loop,
                   spdlog::logger& log);

}  // namespace trustalloc::service
