#pragma once
// Where each link of a URDF chain is, for a base pose and joint values: the child's
// frame is its joint's origin (xyz, then roll-pitch-yaw) in the parent's, turned about
// the joint's axis by its value, as URDF defines it.

#include <map>
#include <string>

#include "render/camera.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::render {

/// Each link's frame in the site frame (column-major), the root at (x, y, z) turned by
/// `yaw` about z, then tilted by the ground: `pitch` raises the front, `roll` the left
/// side. Joints missing from `joints` are at 0.
[[nodiscard]] std::map<std::string, Mat4> link_poses(const twin::Chain& chain, double x, double y,
                                                     double z, double yaw,
                                                     const std::map<std::string, double>& joints,
                                                     double pitch = 0, double roll = 0);

/// The point `p` of a frame, in the frame's parent.
[[nodiscard]] Vec3d apply(const Mat4& m, Vec3d p);

}  // namespace tandem::render
