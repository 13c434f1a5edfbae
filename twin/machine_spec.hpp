#pragma once
// What the twin knows about a machine model, read from its URDF file: the kinematic
// chain (joint frames, axes, limits), the collision boxes of each link, and the
// actuation and soil parameters that URDF has no element for, kept in a <tandem>
// element of the same file. No Bullet here: collision_scene.cpp turns boxes into shapes.

#include <array>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tandem::twin {

/// A URDF or machine-model problem, with the file (and joint or element) it concerns.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Velocity and acceleration bounds of one actuated axis (rad or m).
struct AxisLimits {
  double lower = -1e9, upper = 1e9;  ///< position; +-1e9 for continuous joints
  double max_velocity = 0;
  double max_acceleration = 0;
};

struct Box {
  std::array<double, 3> size{};    ///< full extents, metres
  std::array<double, 3> origin{};  ///< box centre in the link frame
  std::array<double, 3> rpy{};
};

/// One joint of the chain: the child link's frame is `origin` (xyz, rpy) in the
/// parent's, then turned about `axis` by the joint's value (revolute/continuous).
struct JointFrame {
  std::string name;
  std::string parent, child;
  bool fixed = false;
  std::array<double, 3> xyz{}, rpy{}, axis{0, 0, 1};
};

struct LinkGeometry {
  std::string name;
  std::vector<Box> boxes;
};

/// The chain of one machine, joints ordered parents first from the root link.
struct Chain {
  std::string root;
  std::vector<JointFrame> joints;
  std::vector<LinkGeometry> links;
};

struct TrackLimits {
  double max_speed = 0;         ///< m/s
  double max_acceleration = 0;  ///< m/s^2
  double max_yaw_rate = 0;      ///< rad/s
  double max_yaw_acceleration = 0;
  /// The tracks' footprint on the ground, centred on the base (m).
  double length_m = 0, width_m = 0;
  /// The steepest ground the tracks climb or descend (rise over run), and the highest
  /// step (m) they take.
  double max_grade = 0, max_step_m = 0;
  /// Whether the base rests on the ground and the limits above stop the tracks (the
  /// twin's TwinOptions::ground_contact); off, the base stays on the z = 0 datum.
  bool on_ground = false;
};

/// How the twin's controller digs with this machine (<tandem><dig>): the bucket line
/// angles (rad, bucket frame: 0 level, negative open), the tip's clearances and speeds.
struct DigParams {
  double open_angle = 0;      ///< the bucket as open as it holds nothing
  double hold_angle = 0;      ///< curled enough to hold its whole heap
  double drag_end_angle = 0;  ///< curled at the end of the drag
  double lifted_angle = 0;    ///< curled to carry
  double clearance_m = 0;     ///< tip above the highest ground it passes over
  double lift_height_m = 0;   ///< tip above the ground after the dig
  double min_radius_m = 0;    ///< closest the tip comes to the swing axis when digging
  double dig_speed = 0;       ///< m/s of the tip through soil
  double move_speed = 0;      ///< m/s of the tip in the air
  double full_share = 0;      ///< share of the capacity that ends the drag
};

struct ExcavatorSpec {
  std::filesystem::path file;
  Chain chain;
  // Planar geometry from the joint origins (site "conventions").
  double foot_forward = 0;  ///< boom foot ahead of the swing axis
  double foot_height = 0;   ///< boom foot above the ground
  double boom = 0, arm = 0, bucket = 0;
  AxisLimits swing, boom_joint, arm_joint, bucket_joint;
  TrackLimits tracks;
  double bucket_capacity_m3 = 0;  ///< heaped
  double bucket_width_m = 0;
  double dig_stroke_m = 0;  ///< length of the drag stroke of excavate
  DigParams dig;
};

struct CarrierSpec {
  std::filesystem::path file;
  Chain chain;
  AxisLimits swing, vessel;
  TrackLimits tracks;
  double bed_length_m = 0, bed_width_m = 0, bed_wall_m = 0;
  double bed_floor_height_m = 0;    ///< above the ground with the vessel down
  double bed_centre_forward_m = 0;  ///< bed centre ahead of the swing axis (negative: behind)
  double payload_kg = 0;
  /// Top track speed with the payload aboard (<tracks loaded_max_speed>), m/s; 0: the
  /// same as empty. Between the two it goes with the load's share of the payload.
  double loaded_max_speed = 0;
};

/// Loads a ZX200-class excavator: joints swing_joint, boom_joint, arm_joint,
/// bucket_joint and a fixed joint to a bucket_tip link. Throws ModelError naming the
/// file and the joint or attribute that is wrong.
[[nodiscard]] ExcavatorSpec load_excavator(const std::filesystem::path& urdf);
/// Loads an MST110CR-class carrier: swing_joint and vessel_joint.
[[nodiscard]] CarrierSpec load_carrier(const std::filesystem::path& urdf);

}  // namespace tandem::twin
