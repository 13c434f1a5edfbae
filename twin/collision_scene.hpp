#pragma once
// The Bullet side of the twin, behind a header without Bullet: machine links as boxes
// from their URDF collision elements, the ground as a btHeightfieldTerrainShape that
// reads the terrain's heights in place, contact checks between parts, and ray casts.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "terrain/heightfield.hpp"
#include "twin/excavator_kinematics.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {

/// A box in the site frame: centre, unit axes (columns of its rotation), half sizes.
struct OrientedBox {
  Vec3 centre;
  Vec3 axis[3];
  double half[3] = {0, 0, 0};
  int machine = 0;
  [[nodiscard]] bool operator==(const OrientedBox&) const = default;
};

/// A rigid frame in the site frame: origin and unit axes.
struct Frame {
  Vec3 origin;
  Vec3 axis[3];
  [[nodiscard]] bool operator==(const Frame&) const = default;
};

struct JointValue {
  std::string joint;
  double value = 0;
};

class CollisionScene {
 public:
  /// The ground's heights are read in place; they must stay within [min_z, max_z].
  CollisionScene(const terrain::Heightfield& ground, double min_z, double max_z);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  /// Adds a machine's boxes; parts are named "<id>/<collision name or link>". Contacts
  /// between two parts of this machine are reported only for the link pairs in
  /// `self_pairs` (the bucket against the cab, say). Returns the machine's handle.
  int add_machine(const std::string& id, const Chain& chain,
                  const std::vector<std::pair<std::string, std::string>>& self_pairs);
  /// Places a machine's links for its base and joint values.
  void set_pose(int machine, const Base& base, const std::vector<JointValue>& joints);

  /// Part pairs that touch now, each sorted and the list sorted.
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> contacts();

  /// The ground after terrain edits: Bullet's ray accelerator keeps per-chunk min/max
  /// heights, rebuilt before the next ray cast.
  void ground_changed() { ground_stale_ = true; }
  /// After a restore the heights may live in another buffer.
  void rebind_ground(const terrain::Heightfield& ground);

  /// Every part's box as placed by the last set_pose, for ray casting without Bullet.
  [[nodiscard]] std::vector<OrientedBox> boxes() const;
  /// A link's frame as placed by the last set_pose.
  [[nodiscard]] Frame link_frame(int machine, const std::string& link) const;

  /// Distance along the segment to the first hit (ground or part), if any.
  [[nodiscard]] std::optional<double> ray_test(const Vec3& from, const Vec3& to);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool ground_stale_ = true;
  bool aabbs_stale_ = true;
};

}  // namespace tandem::twin
