#include "executor/nodes/machine_action_node.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "executor/services.hpp"
#include "site/site.hpp"

namespace tandem::executor {
namespace {

bool is_reference(const std::string& text) { return !text.empty() && text.front() == '{'; }

// The command a record asks for, or why the record does not fit the command.
std::variant<hal::CommandBody, std::string> build_command(std::string_view command,
                                                          const site::Record& record) {
  const site::RecordValue& v = record.value;
  const std::string schema(site::record_schema_name(v));
  if (command == "change_pose") {
    if (const auto* p = std::get_if<site::JointPose>(&v)) {
      return hal::ChangePose{{p->swing_joint, p->boom_joint, p->arm_joint, p->bucket_joint}};
    }
  } else if (command == "excavate") {
    if (const auto* p = std::get_if<site::PositionWithAngle>(&v)) {
      return hal::Excavate{p->x, p->y, p->z, p->theta_w, p->stroke_m, p->theta_end_w, p->search_m};
    }
  } else if (command == "release_bucket") {
    if (const auto* a = std::get_if<site::TargetAngle>(&v))
      return hal::ReleaseBucket{a->target_angle};
    if (const auto* p = std::get_if<site::JointPose>(&v))
      return hal::ReleaseBucket{p->bucket_joint};
  } else if (command == "follow_waypoints") {
    if (const auto* w = std::get_if<site::Waypoints>(&v)) {
      hal::FollowWaypoints f;
      for (std::size_t i = 0; i < w->size(); ++i) {
        f.waypoints.push_back({w->x[i], w->y[i], w->z[i], w->qx[i], w->qy[i], w->qz[i], w->qw[i]});
      }
      return f;
    }
  } else if (command == "swing") {
    if (const auto* a = std::get_if<site::TargetAngle>(&v)) return hal::Swing{a->target_angle};
  } else if (command == "set_vessel_angle") {
    if (const auto* a = std::get_if<site::TargetAngle>(&v))
      return hal::SetVesselAngle{a->target_angle};
  } else if (command == "stop") {
    return hal::Stop{};
  }
  return "record '" + record.record_name + "' is a " + schema + ", which " + std::string(command) +
         " cannot use";
}

}  // namespace

const std::vector<SubtaskSpec>& ros2tms_subtasks() {
  static const std::vector<SubtaskSpec> kSubtasks = {
      {"subtask_zx200_change_pose", "change_pose", false},
      {"subtask_zx200_change_pose_plan", "change_pose", true},
      {"subtask_zx200_excavate_simple", "excavate", false},
      {"subtask_zx200_excavate_simple_plan", "excavate", true},
      {"subtask_zx200_release_simple", "release_bucket", false},
      {"subtask_zx200_follow_waypoints", "follow_waypoints", false},
      {"st_zx200_follow_waypoints", "follow_waypoints", false},
      {"st_mst110cr_follow_waypoints", "follow_waypoints", false},
      {"st_mst110cr_swing", "swing", false},
      {"st_mst110cr_release_soil", "set_vessel_angle", false},
  };
  return kSubtasks;
}

const SubtaskSpec* find_subtask(std::string_view name) {
  for (const SubtaskSpec& s : ros2tms_subtasks()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

MachineActionNode::MachineActionNode(NodeConfig config, bool ros2tms)
    : TreeNode(std::move(config)), ros2tms_(ros2tms) {
  // Literal subtask and command names are checked when the tree loads.
  const auto& ports = this->config().ports;
  if (ros2tms_) {
    auto it = ports.find("subtask_name");
    if (it != ports.end() && !is_reference(it->second) && find_subtask(it->second) == nullptr) {
      throw std::invalid_argument("unknown subtask_name '" + it->second + "'");
    }
  } else {
    static const std::string_view kCommands[] = {
        "change_pose",      "excavate", "release_bucket", "follow_waypoints", "swing",
        "set_vessel_angle", "stop"};
    auto it = ports.find("command");
    if (it != ports.end() && !is_reference(it->second) &&
        std::find(std::begin(kCommands), std::end(kCommands), it->second) == std::end(kCommands)) {
      throw std::invalid_argument("unknown command '" + it->second + "'");
    }
  }
}

void MachineActionNode::log(const std::string& event) const {
  if (context().services == nullptr) return;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%.3f", now());
  context().services->log.push_back(std::string(stamp) + " " + path() + ": " + event);
}

NodeStatus MachineActionNode::start() {
  ExecutorServices* s = context().services;
  if (s == nullptr || s->site == nullptr) fail("no site database is connected to this tree");
  const std::string model = input_string("model_name");
  const std::string record_name = input_string("record_name");
  std::string command;
  bool plan_only = false;
  if (ros2tms_) {
    const std::string subtask = input_string("subtask_name");
    const SubtaskSpec* spec = find_subtask(subtask);
    if (spec == nullptr) fail("unknown subtask_name '" + subtask + "'");
    command = spec->command;
    plan_only = spec->plan_only;
  } else {
    command = input_string("command");
    plan_only = input_bool("plan_only");
  }
  auto machine = s->machines.find(model);
  if (machine == s->machines.end() || machine->second == nullptr) {
    fail("no machine with model_name '" + model + "' is connected");
  }
  const site::Record* record = s->site->find_record(model, record_name);
  if (record == nullptr) {
    log("record (" + model + ", " + record_name + ") not found in the site database");
    return NodeStatus::kFailure;
  }
  auto body = build_command(command, *record);
  if (auto* why = std::get_if<std::string>(&body)) {
    log(*why);
    return NodeStatus::kFailure;
  }
  machine_ = machine->second;
  command_ = machine_->send({std::get<hal::CommandBody>(body), plan_only});
  return NodeStatus::kRunning;
}

NodeStatus MachineActionNode::tick() {
  if (!command_) {
    const NodeStatus started = start();
    if (started != NodeStatus::kRunning) return started;
  }
  const hal::CommandStatus st = machine_->status(*command_);
  switch (st.state) {
    case hal::CommandState::kRunning:
      return NodeStatus::kRunning;
    case hal::CommandState::kSucceeded:
      command_.reset();
      return NodeStatus::kSuccess;
    case hal::CommandState::kFailed:
    case hal::CommandState::kCancelled:
    case hal::CommandState::kRejected:
    case hal::CommandState::kTimedOut:
    case hal::CommandState::kLinkLost:
      log("command " + std::string(hal::to_string(st.state)) + ": " + st.reason);
      command_.reset();
      return NodeStatus::kFailure;
  }
  return NodeStatus::kFailure;
}

void MachineActionNode::halt() {
  if (command_ && machine_ != nullptr) {
    machine_->cancel(*command_);
    log("halted: command cancelled");
  }
  command_.reset();
}

}  // namespace tandem::executor
