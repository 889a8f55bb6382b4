// The ROS 2 bridge's rules (dds::BridgeLogic), without DDS: which ROS 2 requests reach the team
// and as what, by the coordinator's own validation; the team's messages as ROS 2 sees them.
#include "trustalloc/config/scenario_loader.hpp"
#include "trustalloc/dds/ros_bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

using namespace trustalloc;
using RosRequest = dds::ros2::TaskRequest;

namespace {

const Scenario& team() {  // sources: [ros-bridge]; alice, bob, arm, rover; 2 dimensions
  static const Scenario s =
      config::load_scenario(TRUSTALLOC_SOURCE_DIR "/config/scenarios/ros2.yaml");
  return s;
}

RosRequest request(std::uint64_t id, std::vector<double> requirements = {0.3, 0.6}) {
  return {"planner", id, std::move(requirements), 0.0};
}

// Why `logic` refused `r` ("" when it admitted it).
std::string refusal(dds::BridgeLogic& logic, const RosRequest& r) {
  auto out = logic.admit(r);
  if (const auto* refused = std::get_if<dds::ros2::Rejection>(&out)) {
    EXPECT_EQ(refused->task_id, r.task_id);
    EXPECT_EQ(refused->client_id, r.client_id);
    return refused->reason;
  }
  return "";
}

}  // namespace

TEST(BridgeLogic, RefusesASourceTheScenarioDoesNotDeclare) {
  try {
    dds::BridgeLogic logic(team(), "cyclone-client");
    FAIL() << "accepted an undeclared source";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'cyclone-client'"), std::string::npos) << e.what();
  }
}

TEST(BridgeLogic, PassesAValidRequestOnAsItsDeclaredSource) {
  dds::BridgeLogic logic(team(), "ros-bridge");
  RosRequest r = request(7, {0.25, 1.0});
  r.arrival = 3.5;
  auto out = logic.admit(r);
  ASSERT_TRUE(std::holds_alternative<trustalloc::TaskRequest>(out));
  const auto& task = std::get<trustalloc::TaskRequest>(out);
  EXPECT_EQ(task.task_id, 7u);
  EXPECT_EQ(task.source, "ros-bridge");
  ASSERT_EQ(task.requirements.size(), 2);
  EXPECT_EQ(task.requirements[0], 0.25);
  EXPECT_EQ(task.requirements[1], 1.0);
  EXPECT_EQ(task.arrival, 3.5);
  EXPECT_EQ(logic.client_of(7), "planner");
  EXPECT_EQ(logic.status().requests_bridged, 1u);
  EXPECT_EQ(logic.status().requests_rejected, 0u);
}

TEST(BridgeLogic, RefusesWhatTheCoordinatorWouldWithItsReason) {
  dds::BridgeLogic logic(team(), "ros-bridge");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(logic, request(1, {0.5})), "wrong_dimension");
  EXPECT_EQ(refusal(logic, request(2, {0.5, 0.5, 0.5})), "wrong_dimension");
  EXPECT_EQ(refusal(logic, request(3, {})), "wrong_dimension");
  EXPECT_EQ(refusal(logic, request(4, {nan, 0.5})), "not_finite");
  EXPECT_EQ(refusal(logic, request(5, {0.5, inf})), "not_finite");
  EXPECT_EQ(refusal(logic, request(6, {1.5, 0.5})), "out_of_range");
  EXPECT_EQ(refusal(logic, request(7, {0.5, -0.01})), "out_of_range");
  RosRequest early = request(8);
  early.arrival = -1;
  EXPECT_EQ(refusal(logic, early), "out_of_range");
  RosRequest anonymous = request(9);
  anonymous.client_id.clear();
  EXPECT_EQ(refusal(logic, anonymous), "unknown_source");
  // None of them was recorded: the same ids are admitted once valid.
  for (std::uint64_t id = 1; id <= 9; ++id) EXPECT_EQ(logic.client_of(id), "") << id;
  EXPECT_EQ(refusal(logic, request(1)), "");
  // A task id passed on before, whoever asks again.
  RosRequest again = request(1);
  again.client_id = "other";
  EXPECT_EQ(refusal(logic, again), "duplicate");
  EXPECT_EQ(logic.client_of(1), "planner");
  logic.undecodable();
  EXPECT_EQ(logic.status().requests_bridged, 1u);
  EXPECT_EQ(logic.status().requests_rejected, 11u);
}

TEST(BridgeLogic, NamesTheClientAndTheAssigneeInDecisionsAndResults) {
  dds::BridgeLogic logic(team(), "ros-bridge");
  ASSERT_EQ(refusal(logic, request(42)), "");
  Assignment a;
  a.task_id = 42;
  a.assignee = 2;  // arm
  a.requirements = Vector::Constant(2, 0.4);
  a.agreed = false;
  a.sequence_number = 5;
  a.arrival = 1.25;
  const auto ros_a = logic.to_ros(a);
  EXPECT_EQ(ros_a.task_id, 42u);
  EXPECT_EQ(ros_a.client_id, "planner");
  EXPECT_EQ(ros_a.assignee, "arm");
  EXPECT_EQ(ros_a.requirements, (std::vector<double>{0.4, 0.4}));
  EXPECT_FALSE(ros_a.agreed);
  EXPECT_EQ(ros_a.sequence_number, 5u);
  EXPECT_EQ(ros_a.arrival, 1.25);

  TaskResult r;
  r.decision = a;
  r.decision.assignee = 3;  // rover
  r.success = true;
  const auto ros_r = logic.to_ros(r);
  EXPECT_EQ(ros_r.client_id, "planner");
  EXPECT_EQ(ros_r.assignee, "rover");
  EXPECT_TRUE(ros_r.success);
  EXPECT_FALSE(ros_r.missed);
  EXPECT_EQ(ros_r.sequence_number, 5u);
  // Another source's task: no client.
  r.decision.task_id = 43;
  EXPECT_EQ(logic.to_ros(r).client_id, "");
}

// Over days the bridge keeps the clients of the tasks in flight and of the latest finished ones,
// not of every task it ever passed on.
TEST(BridgeLogic, ForgetsTheClientsOfAllButTheLatestFinishedTasks) {
  dds::BridgeLogic logic(team(), "ros-bridge");
  const std::uint64_t kept = dds::BridgeLogic::kFinishedKept, tasks = 3 * kept;
  TaskResult r;
  r.decision.assignee = 0;
  r.decision.requirements = Vector::Constant(2, 0.4);
  for (std::uint64_t id = 1; id <= tasks; ++id) {
    ASSERT_EQ(refusal(logic, request(id)), "") << id;
    r.decision.task_id = id;
    ASSERT_EQ(logic.to_ros(r).client_id, "planner") << id;
    ASSERT_EQ(logic.to_ros(r).client_id, "planner") << id;  // a result heard again
  }
  EXPECT_EQ(logic.client_of(tasks - kept), "");  // forgotten
  EXPECT_EQ(logic.client_of(tasks - kept + 1), "planner");
  EXPECT_EQ(refusal(logic, request(tasks)), "duplicate");  // a recent task sent again
  ASSERT_EQ(refusal(logic, request(tasks + 1)), "");       // one in flight: kept
  for (std::uint64_t id = 1; id <= kept; ++id) {
    r.decision.task_id = tasks + 1 + id;  // not the bridge's: nothing to keep
    EXPECT_EQ(logic.to_ros(r).client_id, "");
  }
  EXPECT_EQ(logic.client_of(tasks + 1), "planner");
}

TEST(BridgeLogic, StatusDescribesTheTeamAndItsProgress) {
  dds::BridgeLogic logic(team(), "ros-bridge");
  EXPECT_EQ(logic.status().coordinator_id, "");
  EXPECT_EQ(logic.status().dimensions, 2u);
  EXPECT_EQ(logic.status().agents, (std::vector<std::string>{"alice", "bob", "arm", "rover"}));
  ASSERT_EQ(refusal(logic, request(1)), "");
  ASSERT_EQ(refusal(logic, request(2, {2.0, 0.0})), "out_of_range");
  CoordinatorStatus s;
  s.coordinator_id = "coordinator";
  s.tasks_published = 9;
  s.tasks_completed = 4;
  s.tasks_pending = 5;
  s.finished = true;
  const auto out = logic.to_ros(s);
  EXPECT_EQ(out.coordinator_id, "coordinator");
  EXPECT_EQ(out.tasks_published, 9u);
  EXPECT_EQ(out.tasks_completed, 4u);
  EXPECT_EQ(out.tasks_pending, 5u);
  EXPECT_TRUE(out.finished);
  EXPECT_EQ(out.requests_bridged, 1u);
  EXPECT_EQ(out.requests_rejected, 1u);
  EXPECT_EQ(out.dimensions, 2u);
  EXPECT_EQ(logic.status().tasks_completed, 4u);  // remembered
}
