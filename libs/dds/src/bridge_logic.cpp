#include "convert.hpp"
#include "trustalloc/dds/ros_bridge.hpp"

#include <algorithm>
#include <stdexcept>

namespace trustalloc::dds {

BridgeLogic::BridgeLogic(const Scenario& team, std::string source)
    : team_(team), source_(std::move(source)) {
  const auto& sources = team.task_sources;
  if (std::find(sources.begin(), sources.end(), source_) == sources.end()) {
    throw std::invalid_argument("the scenario does not declare the source '" + source_ +
                                "' (its `sources:`): the coordinator would reject every request");
  }
  status_.dimensions = static_cast<std::uint32_t>(team.dimensions);
  for (const auto& agent : team.agents) status_.agents.push_back(agent.id);
}

std::variant<TaskRequest, ros2::Rejection> BridgeLogic::admit(const ros2::TaskRequest& in) {
  auto refuse = [&](Rejection why) {
    ++status_.requests_rejected;
    return ros2::Rejection{in.task_id, in.client_id, rejection_key(why)};
  };
  if (in.client_id.empty()) return refuse(Rejection::UnknownSource);
  if (clients_.count(in.task_id)) return refuse(Rejection::Duplicate);
  // The team's own validation: the request as the coordinator will read it.
  msg::TaskRequest sample;
  sample.task_id(in.task_id);
  sample.source_id(source_);
  sample.requirements(in.requirements);
  sample.arrival(in.arrival);
  const Checked<TaskRequest> checked = Converter(team_).from_idl(sample);
  if (const auto* why = std::get_if<Rejection>(&checked)) return refuse(*why);
  clients_.emplace(in.task_id, Client{in.client_id});
  ++status_.requests_bridged;
  return std::get<TaskRequest>(checked);
}

void BridgeLogic::undecodable() {
  ++status_.requests_rejected;
}

std::string BridgeLogic::client_of(std::uint64_t task_id) const {
  const auto it = clients_.find(task_id);
  return it == clients_.end() ? std::string() : it->second.id;
}

ros2::Assignment BridgeLogic::to_ros(const Assignment& in) const {
  ros2::Assignment out;
  out.task_id = in.task_id;
  out.client_id = client_of(in.task_id);
  out.assignee = team_.agents.at(in.assignee).id;
  out.requirements.assign(in.requirements.data(), in.requirements.data() + in.requirements.size());
  out.agreed = in.agreed;
  out.sequence_number = in.sequence_number;
  out.arrival = in.arrival;
  return out;
}

ros2::Result BridgeLogic::to_ros(const TaskResult& in) {
  ros2::Result out;
  out.task_id = in.decision.task_id;
  const auto client = clients_.find(out.task_id);
  if (client != clients_.end()) {
    out.client_id = client->second.id;
    if (!client->second.finished) {
      client->second.finished = true;
      finished_.push_back(out.task_id);
      if (finished_.size() > kFinishedKept) {
        clients_.erase(finished_.front());
        finished_.pop_front();
      }
    }
  }
  out.assignee = team_.agents.at(in.decision.assignee).id;
  out.success = in.success;
  out.missed = in.missed;
  out.agreed = in.decision.agreed;
  out.sequence_number = in.decision.sequence_number;
  return out;
}

ros2::Status BridgeLogic::to_ros(const CoordinatorStatus& in) {
  status_.coordinator_id = in.coordinator_id;
  status_.tasks_published = in.tasks_published;
  status_.tasks_completed = in.tasks_completed;
  status_.tasks_pending = in.tasks_pending;
  status_.finished = in.finished;
  return status_;
}

}  // namespace trustalloc::dds
