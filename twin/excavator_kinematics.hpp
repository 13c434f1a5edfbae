#pragma once
// Forward and inverse kinematics of a ZX200-class excavator in the site files'
// conventions (boom elevation, arm folded down from the boom, bucket turned down from
// the arm): the digging arm moves in a vertical plane turned by the swing.

#include <optional>
#include <string>

#include "hal/machine.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  [[nodiscard]] bool operator==(const Vec3&) const = default;
};

/// A point of the arm plane: `r` from the swing axis, `z` above the ground.
struct Planar {
  double r = 0, z = 0;
};

/// Where the tracks stand: centre on the ground, heading, and the tilt of the ground
/// they rest on (pitch raises the front, roll the left side; radians).
struct Base {
  double x = 0, y = 0, z = 0, yaw = 0;
  double pitch = 0, roll = 0;
};

/// The base's axes in the site frame: forward, left, up (yaw, then pitch, then roll).
void base_axes(const Base& base, Vec3 axes[3]);
/// A point of the base frame (x forward, y left, z up from the track centre) in the site
/// frame, and back.
[[nodiscard]] Vec3 base_to_site(const Base& base, const Vec3& local);
[[nodiscard]] Vec3 site_to_base(const Base& base, const Vec3& site);

[[nodiscard]] Planar arm_pin(const ExcavatorSpec& spec, const hal::JointTargets& q);
[[nodiscard]] Planar bucket_tip(const ExcavatorSpec& spec, const hal::JointTargets& q);
/// The pin-to-tip line's angle above horizontal (theta_w of position_with_angle).
[[nodiscard]] double bucket_angle(const hal::JointTargets& q);
/// A point of the arm plane in the site frame.
[[nodiscard]] Vec3 to_site(const Base& base, double swing, Planar p);

struct IkSolution {
  std::optional<hal::JointTargets> joints;
  std::string why;  ///< when there is none
};

/// Joints that put the bucket tip at site point `tip` with the bucket line at
/// `theta_w` (elbow up: the arm folded below the boom line, as an excavator digs),
/// within the joint limits. The swing is relative to the tracks, in (-pi, pi].
[[nodiscard]] IkSolution solve_tip(const ExcavatorSpec& spec, const Base& base, Vec3 tip,
                                   double theta_w);

/// The first joint outside its limits, as "boom_joint 1.300 above its upper limit 1.200".
[[nodiscard]] std::optional<std::string> limit_violation(const ExcavatorSpec& spec,
                                                         const hal::JointTargets& q);

}  // namespace tandem::twin
