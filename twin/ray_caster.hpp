#pragma once
// Rays against the twin's world without Bullet: the ground heightfield through a
// two-level maximum pyramid (a ray skips 16 x 16-cell blocks it passes above), the
// machines as oriented boxes, and the soil in each bed as its own small heightfield
// in the bed's frame. The surface runs through the heights at the cell centres, two
// triangles per square of four centres, as Bullet's heightfield does.

#include <optional>
#include <vector>

#include "terrain/heightfield.hpp"
#include "twin/collision_scene.hpp"

namespace tandem::twin {

/// Soil in a bed: `frame` has its origin at the bed centre on the floor, x along the bed.
struct BedSurface {
  Frame frame;
  const terrain::Heightfield* soil = nullptr;
};

/// What rays can hit, as the world stands at one instant.
struct SceneView {
  const terrain::Heightfield* ground = nullptr;
  std::vector<OrientedBox> boxes;
  std::vector<BedSurface> beds;
};

/// Clips [t0, t1] to where the ray's (x, y) lies inside [x0, x1) x [y0, y1); false when
/// it never does.
[[nodiscard]] bool clip_xy(const Vec3& o, const Vec3& d, double x0, double x1, double y0, double y1,
                           double& t0, double& t1);

class RayCaster {
 public:
  explicit RayCaster(const SceneView& scene);

  /// Distance along the unit direction `dir` to the first hit within `range`.
  [[nodiscard]] std::optional<double> cast(const Vec3& origin, const Vec3& dir, double range) const;

 private:
  [[nodiscard]] std::optional<double> cast_ground(const Vec3& o, const Vec3& d, double t0,
                                                  double t1) const;
  [[nodiscard]] std::optional<double> cast_bed(const BedSurface& bed, const Vec3& o, const Vec3& d,
                                               double range) const;

  // A sphere around each machine's boxes (and its bed): most rays miss every machine.
  struct Bound {
    Vec3 centre;
    double radius = 0;
    std::vector<std::size_t> boxes;
    std::vector<std::size_t> beds;
  };

  SceneView scene_;
  std::vector<Bound> bounds_;
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<double> block_max_;  // max height per block of kBlock x kBlock cells
  std::vector<double> block_min_;  // and min: where they meet, the block is flat
  double ground_max_ = 0;
};

}  // namespace tandem::twin
