#pragma once
// Rays against the twin's world without Bullet: the ground heightfield through a
// two-level maximum pyramid (a ray skips 16 x 16-cell blocks it passes above), the
// machines as oriented boxes, and the soil in each bed as its own small heightfield
// in the bed's frame. The surface runs through the heights at the cell centres, two
// triangles per square of four centres, as Bullet's heightfield does.

#include <cstdint>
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

/// A ball that holds part of what rays can hit.
struct Sphere {
  Vec3 centre;
  double radius = 0;
};

/// A box of the ground plane between two heights.
struct GroundRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double z0 = 0, z1 = 0;
};

/// What a caster's scene held at one instant (RayCaster::mark()), to tell later what
/// has changed since.
struct SceneMark {
  const terrain::Heightfield* ground = nullptr;
  std::uint64_t ground_serial = 0;
  std::vector<OrientedBox> boxes;
  std::vector<Frame> bed_frames;
  std::vector<std::uint64_t> bed_serials;
  std::vector<Sphere> bounds;  ///< per machine, then per bed
  double ground_min = 0, ground_max = 0;
};

/// Where a scene may differ from a mark. A ray whose path crosses none of these meets
/// the same things, and the caster returns for it the same distance, to the bit.
struct SceneChanges {
  /// How far every change is grown on each side, against rounding.
  static constexpr double kMargin = 1e-6;
  /// A machine some of whose boxes moved: its bound before and after, and the old and
  /// new place of each box that moved, grown by kMargin (a ray is tested against them
  /// only when it crosses one of the bounds).
  struct Moved {
    Sphere before, after;
    std::vector<OrientedBox> boxes;
  };
  std::vector<Moved> machines;
  std::vector<Sphere> volumes;     ///< old and new bound of each bed that changed
  std::vector<GroundRect> ground;  ///< ground whose heights or block bounds changed
  /// Whether the path from `o` along the unit `d` for `length` crosses a change. With
  /// `which`, only the changes of bounds() whose bit is set are tested (bit k for
  /// bounds()[k], bit 63 for it and every one past it): those whose balls the path
  /// comes near (a ray that meets a change meets its ball).
  [[nodiscard]] bool crosses(const Vec3& o, const Vec3& d, double length,
                             std::uint64_t which = ~std::uint64_t{0}) const;
  /// A ball around each change (each place of a moved box, each bed's old and new
  /// bound, each ground rectangle, in that order), for culling whole sets of rays at
  /// once.
  [[nodiscard]] std::vector<Sphere> bounds() const;
  [[nodiscard]] bool empty() const { return machines.empty() && volumes.empty() && ground.empty(); }
};

class RayCaster {
 public:
  explicit RayCaster(const SceneView& scene);

  /// Takes the scene as it stands now. The ground's block bounds are rebuilt only where
  /// its heights changed since the last view of the same ground (Heightfield serials).
  void update(const SceneView& scene);

  [[nodiscard]] SceneMark mark() const;
  /// What changed since `mark`; std::nullopt when anything may have (another ground, a
  /// ground whose history does not reach the mark, another set of machines or beds).
  [[nodiscard]] std::optional<SceneChanges> changes_since(const SceneMark& mark) const;

  /// Distance along the unit direction `dir` to the first hit within `range`.
  [[nodiscard]] std::optional<double> cast(const Vec3& origin, const Vec3& dir, double range) const;

 private:
  [[nodiscard]] std::optional<double> cast_ground(const Vec3& o, const Vec3& d, double t0,
                                                  double t1) const;
  [[nodiscard]] std::optional<double> cast_bed(const BedSurface& bed, const Vec3& o, const Vec3& d,
                                               double range) const;
  void build_bounds();
  /// Recomputes the chunk and block bounds over `cells` of the ground (all of it when
  /// empty is not enough: see update()), and the ground's maximum.
  void build_blocks(const terrain::CellWindow& cells);
  /// The ground plane under the blocks whose bounds read any of `cells`.
  [[nodiscard]] GroundRect blocks_over(const terrain::CellWindow& cells) const;

  // A sphere around each machine's boxes (and its bed): most rays miss every machine.
  struct Bound {
    Vec3 centre;
    double radius = 0;
    std::vector<std::size_t> boxes;
    std::vector<std::size_t> beds;
  };

  SceneView scene_;
  std::vector<Bound> bounds_;
  std::uint64_t ground_serial_ = 0;  ///< of the heights the blocks were built from
  int chunks_x_ = 0, chunks_y_ = 0;
  std::vector<double> chunk_max_, chunk_min_;  // per kBlock x kBlock cells
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<double> block_max_;  // max height per block of kBlock x kBlock squares
  std::vector<double> block_min_;  // and min: where they meet, the block is flat
  double ground_max_ = 0, ground_min_ = 0;
};

}  // namespace tandem::twin
