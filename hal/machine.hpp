#pragma once
// The hardware abstraction: one interface for a machine, implemented by the digital
// twin and by the CAN drivers, so that the same executor drives either.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace tandem::hal {

/// Excavator joint targets, radians (conventions in assets/sites/README.md).
struct JointTargets {
  double swing = 0;
  double boom = 0;
  double arm = 0;
  double bucket = 0;
};

struct Pose3 {
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

/// Move the excavator's joints to targets.
struct ChangePose {
  JointTargets targets;
};
/// Dig with the bucket tip starting at (x, y, z), bucket at theta_w to the horizontal,
/// dragging stroke_m toward the machine (0: the machine's own dig stroke) and ending
/// the drag at theta_end_w (unset: curled as far as the joint allows). With search_m > 0
/// the machine digs where the soil stands highest within that distance of (x, y).
struct Excavate {
  double x = 0, y = 0, z = 0, theta_w = 0, stroke_m = 0;
  std::optional<double> theta_end_w;
  double search_m = 0;
};
/// Open the bucket to `bucket_angle` (rad), dropping what it holds.
struct ReleaseBucket {
  double bucket_angle = 0;
};
/// Drive along waypoints in the site frame.
struct FollowWaypoints {
  std::vector<Pose3> waypoints;
};
/// Turn a carrier's upper structure to `angle` (rad, relative to the tracks).
struct Swing {
  double angle = 0;
};
/// Tilt a carrier's dump vessel to `angle` (rad, 0 = down).
struct SetVesselAngle {
  double angle = 0;
};
/// Stop all motion now.
struct Stop {};

using CommandBody =
    std::variant<ChangePose, Excavate, ReleaseBucket, FollowWaypoints, Swing, SetVesselAngle, Stop>;

struct Command {
  CommandBody body;
  /// Only check that the command can be carried out (ROS2-TMS "..._plan" subtasks):
  /// reachability, limits, path on the site. Nothing moves.
  bool plan_only = false;
};

/// "change_pose", "excavate", ... for messages and traces.
[[nodiscard]] std::string_view command_name(const CommandBody& body);

/// What became of a command. kRejected: the machine refused it (with its reason); kTimedOut:
/// no status came within the controller's bound; kLinkLost: the link to the machine went
/// silent while it ran (the machine stops itself; what it did since is unknown).
enum class CommandState {
  kRunning,
  kSucceeded,
  kFailed,
  kCancelled,
  kRejected,
  kTimedOut,
  kLinkLost
};

/// Whether a command has ended, one way or another.
[[nodiscard]] constexpr bool finished(CommandState state) {
  return state != CommandState::kRunning;
}

[[nodiscard]] std::string_view to_string(CommandState state);

struct CommandStatus {
  CommandState state = CommandState::kRunning;
  std::string reason;  ///< why it failed or was cancelled
};

using CommandId = std::uint64_t;

/// What a machine reports about itself; fields a type lacks stay at zero.
struct MachineState {
  double stamp_s = 0;                 ///< when the machine measured it, on the controller's clock
  bool valid = true;                  ///< false until a first report, or once the link is lost
  std::vector<std::uint16_t> faults;  ///< the machine's active fault codes
  double x = 0, y = 0, yaw = 0;
  JointTargets joints;
  double vessel_angle = 0;
  double swing_angle = 0;
  double bucket_soil_m3 = 0;
  double bed_soil_m3 = 0;
};

class Machine {
 public:
  virtual ~Machine() = default;
  /// ROS2-TMS model_name this machine answers to (`zx200`, `mst110cr_2`).
  [[nodiscard]] virtual const std::string& model_name() const = 0;
  /// Starts a command; a machine runs one command at a time, so a new command
  /// cancels the one before it.
  [[nodiscard]] virtual CommandId send(const Command& command) = 0;
  [[nodiscard]] virtual CommandStatus status(CommandId id) const = 0;
  virtual void cancel(CommandId id) = 0;
  [[nodiscard]] virtual MachineState state() const = 0;
};

}  // namespace tandem::hal
