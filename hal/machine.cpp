#include "hal/machine.hpp"

namespace tandem::hal {

std::string_view command_name(const CommandBody& body) {
  struct Visitor {
    std::string_view operator()(const ChangePose&) const { return "change_pose"; }
    std::string_view operator()(const Excavate&) const { return "excavate"; }
    std::string_view operator()(const ReleaseBucket&) const { return "release_bucket"; }
    std::string_view operator()(const FollowWaypoints&) const { return "follow_waypoints"; }
    std::string_view operator()(const Swing&) const { return "swing"; }
    std::string_view operator()(const SetVesselAngle&) const { return "set_vessel_angle"; }
    std::string_view operator()(const Stop&) const { return "stop"; }
  };
  return std::visit(Visitor{}, body);
}

std::string_view to_string(CommandState state) {
  switch (state) {
    case CommandState::kRunning:
      return "running";
    case CommandState::kSucceeded:
      return "succeeded";
    case CommandState::kFailed:
      return "failed";
    case CommandState::kCancelled:
      return "cancelled";
    case CommandState::kRejected:
      return "rejected";
    case CommandState::kTimedOut:
      return "timed out";
    case CommandState::kLinkLost:
      return "link lost";
  }
  return "?";
}

}  // namespace tandem::hal
