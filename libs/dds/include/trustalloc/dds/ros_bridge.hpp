#pragma once
/// The ROS 2 face of a team (docs/interop.md, "ROS 2"): ROS 2 names its topics `rt/<name>` and its
/// types `<package>::msg::dds_::<Message>_`, and has no keys and no ownership. The bridge process
/// (services/ros_bridge) joins the team as one declared task source and speaks ROS 2 on the
/// other side:
///
///   rt/trustalloc/task_requests  TaskRequest_   ROS 2 → bridge → team (validated, as `source`)
///   rt/trustalloc/assignments    Assignment_    team → ROS 2, each decision
///   rt/trustalloc/results        Result_        team → ROS 2, each task's final state
///   rt/trustalloc/rejections     Rejection_     the requests the bridge refused, and why
///   rt/trustalloc/status         Status_        the team's dimensions, members and progress
///
/// (types in idl/ros2/trustalloc_msgs.idl, module trustalloc_msgs::msg::dds_). The team's own
/// topics keep their QoS (the coordinator's EXCLUSIVE ownership, on which the standby depends);
/// the bridge's ROS 2 endpoints have ROS 2's default QoS.
///
/// Two parts: BridgeLogic, the mapping and the validation, without DDS (tests/unit); RosBridge,
/// the ROS 2 side's participant. Nothing here exposes Fast DDS or generated types.
///
/// Usage (services/common/src/ros_bridge_service.cpp):
///   dds::BridgeLogic logic(scenario, "ros-bridge");
///   dds::RosBridge ros({.domain = 7});
///   ros.on_request([&](const ros2::TaskRequest& r, const std::string& sender) {
///     auto admitted = logic.admit(r);   // a TaskRequest for the team's bus, or a ros2::Rejection
///   });

#include "trustalloc/core/messages.hpp"
#include "trustalloc/core/scenario.hpp"
#include "trustalloc/dds/bus.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace trustalloc::dds {

/// The ROS 2 messages as plain values (their IDL: idl/ros2/trustalloc_msgs.idl).
namespace ros2 {

struct TaskRequest {
  std::string client_id;
  std::uint64_t task_id = 0;
  std::vector<double> requirements;
  double arrival = 0;
};

struct Assignment {
  std::uint64_t task_id = 0;
  std::string client_id;  ///< empty: a task of another source
  std::string assignee;
  std::vector<double> requirements;
  bool agreed = false;
  std::uint64_t sequence_number = 0;
  double arrival = 0;
};

struct Result {
  std::uint64_t task_id = 0;
  std::string client_id;  ///< empty: a task of another source
  std::string assignee;
  bool success = false;
  bool missed = false;
  bool agreed = false;
  std::uint64_t sequence_number = 0;
};

struct Rejection {
  std::uint64_t task_id = 0;
  std::string client_id;
  std::string reason;  ///< rejection_key(): "wrong_dimension", "duplicate", ...
};

struct Status {
  std::string coordinator_id;  ///< empty until a coordinator's status was heard
  std::uint32_t dimensions = 0;
  std::vector<std::string> agents;
  std::uint64_t tasks_published = 0;
  std::uint64_t tasks_completed = 0;
  std::uint64_t tasks_pending = 0;
  bool finished = false;
  std::uint64_t requests_bridged = 0;
  std::uint64_t requests_rejected = 0;
};

/// The ROS 2 topics, DDS names ("rt/" + the ROS 2 name without its leading slash).
inline constexpr const char* kTaskRequests = "rt/trustalloc/task_requests";
inline constexpr const char* kAssignments = "rt/trustalloc/assignments";
inline constexpr const char* kResults = "rt/trustalloc/results";
inline constexpr const char* kRejections = "rt/trustalloc/rejections";
inline constexpr const char* kStatus = "rt/trustalloc/status";

}  // namespace ros2

/// The bridge's rules, without DDS: which ROS 2 requests go to the team and as what, and the
/// team's messages as ROS 2 sees them. One thread (the bridge's event loop).
class BridgeLogic {
 public:
  /// `source`: the source_id every bridged request carries. Throws std::invalid_argument when the
  /// scenario does not declare it (`sources:`): the coordinator would reject every request.
  BridgeLogic(const Scenario& team, std::string source);

  /// A ROS 2 request: the team's request (source_id `source`), validated exactly as the
  /// coordinator validates a request (dimension, finiteness, range), or why it is refused. Also
  /// refused: an empty client id (unknown_source) and a task id this bridge passed on before
  /// (duplicate). Records the client of every admitted task.
  std::variant<TaskRequest, ros2::Rejection> admit(const ros2::TaskRequest& in);
  /// A sample on rt/trustalloc/task_requests that did not decode: counted as refused.
  void undecodable();

  ros2::Assignment to_ros(const Assignment& in) const;
  /// A task's final state. Its client is kept for the `kFinishedKept` latest finished tasks
  /// (a result heard again still names it, a request sent again is still a duplicate), then
  /// forgotten: the bridge's memory is bounded by the tasks in flight, over days.
  ros2::Result to_ros(const TaskResult& in);
  static constexpr std::size_t kFinishedKept = 4096;
  /// The team's progress, with the bridge's own counts; remembered for status().
  ros2::Status to_ros(const CoordinatorStatus& in);
  /// The latest status (before any coordinator: the team's dimensions and members, no progress).
  const ros2::Status& status() const { return status_; }

  /// The client whose request became task `task_id` (empty: not one of the bridge's).
  std::string client_of(std::uint64_t task_id) const;
  const std::string& source() const { return source_; }

 private:
  const Scenario& team_;
  std::string source_;
  struct Client {
    std::string id;         // the ROS 2 client
    bool finished = false;  // its result went out
  };
  std::unordered_map<std::uint64_t, Client> clients_;  // by task id
  std::deque<std::uint64_t> finished_;                 // the finished clients_, oldest first
  ros2::Status status_;
};

/// How to build the ROS 2 side.
struct RosBridgeOptions {
  int domain = 0;        ///< the ROS 2 domain (ROS_DOMAIN_ID); the team's, usually
  std::string qos_file;  ///< the participant's profile (trustalloc.participant); empty: default
  Transport transport = Transport::Default;
  std::string participant_name = "trustalloc-ros2";
};

/// The ROS 2 side's participant: a reader of rt/trustalloc/task_requests, writers of the others,
/// each with ROS 2's default QoS (reliable, volatile, keep last, SHARED ownership, automatic
/// liveliness; results and status transient local, docs/interop.md).
class RosBridge {
 public:
  /// Joins `options.domain`. Throws std::runtime_error when an entity cannot be created.
  explicit RosBridge(const RosBridgeOptions& options);
  ~RosBridge();
  RosBridge(const RosBridge&) = delete;
  RosBridge& operator=(const RosBridge&) = delete;

  /// Subscribes to rt/trustalloc/task_requests: `request` runs on a middleware thread for every
  /// sample that decodes, `undecodable` for every one that does not; each with its writer's GUID.
  void on_request(std::function<void(const ros2::TaskRequest&, const std::string& sender)> request,
                  std::function<void(const std::string& sender)> undecodable);

  /// Publishes; false when the middleware refused the sample.
  bool publish(const ros2::Assignment& m);
  bool publish(const ros2::Result& m);     ///< @copydoc publish(const ros2::Assignment&)
  bool publish(const ros2::Rejection& m);  ///< @copydoc publish(const ros2::Assignment&)
  bool publish(const ros2::Status& m);     ///< @copydoc publish(const ros2::Assignment&)

  /// Waits (at most `seconds`) until every matched ROS 2 reader has acknowledged what was
  /// published: before the process leaves, so that the last results reach their subscribers.
  /// False when some were not acknowledged in time.
  bool flush(double seconds);

  /// ROS 2 writers matched with the request reader; ROS 2 readers matched with the writer of
  /// `topic` (one of the ros2::k* names; 0 for another).
  int matched_request_writers() const;
  int matched_readers(const std::string& topic) const;
  /// This participant's GUID prefix.
  std::string guid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trustalloc::dds
