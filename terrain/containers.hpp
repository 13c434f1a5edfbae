#pragma once
// Things that hold soil apart from the ground: a bucket (a volume up to its heaped
// capacity) and a truck bed (its own small heightfield, bounded by walls). Every
// operation returns the volume it moved so that the caller can put it somewhere:
// soil is never created or lost here.

#include <vector>

#include "terrain/heightfield.hpp"

namespace tandem::terrain {

class Bucket {
 public:
  explicit Bucket(double heaped_capacity_m3);

  [[nodiscard]] double capacity() const { return capacity_; }
  [[nodiscard]] double volume() const { return volume_; }
  /// Takes what fits of `offered` m³ and returns how much it took.
  double fill(double offered);
  /// Gives up everything it holds; returns that volume.
  double empty();
  /// Gives up what it holds beyond `keep` m³ (the bucket tilting open); returns that.
  double take_above(double keep);

 private:
  double capacity_;
  double volume_ = 0;
};

/// A bed of length x width (bed frame: x forward, y left, origin at the bed centre)
/// with walls `wall_height` above its floor.
class Bed {
 public:
  Bed(double length, double width, double wall_height, double cell_size = 0.1,
      double repose_rad = 0.61);

  /// Soil that went over a wall: the rim cell it left from (bed frame) and how much.
  struct Overflow {
    double x = 0, y = 0, m3 = 0;
  };
  /// Drops `volume` around (x, y) in the bed frame. It settles at the angle of repose;
  /// what would stand above the walls at the rim falls over them, and what lands off
  /// the bed falls beside it. Returns the volume that did not stay in the bed; `over`,
  /// when given, gets where along the walls it went over (one entry per rim cell), so
  /// that it lands along the side it overflowed and not in one heap.
  double receive(double x, double y, double radius, double volume,
                 std::vector<Overflow>* over = nullptr);
  /// Tips everything out (the vessel raised past the angle of repose); returns it.
  double pour_all();
  /// Pours `volume` m³ (at most what it holds) off the surface, evenly thinned;
  /// returns the volume that left, exactly what the bed lost.
  double pour(double volume);

  /// A bucket edge from a to b (bed frame, z above the floor; the floor stops it):
  /// every cell it passes above is cut down to it, taking at most `max_volume` (the
  /// top of what it passes under, as Heightfield::cut). Returns the volume cut.
  double cut(double ax, double ay, double az, double bx, double by, double bz, double half_width,
             double max_volume = std::numeric_limits<double>::infinity());
  /// Height of the soil above the floor at (x, y) in the bed frame (0 off the bed).
  [[nodiscard]] double height_at(double x, double y) const { return surface_.height_at(x, y, 0); }

  /// The surface's volume as of its last edit: a carrier asks every physics step.
  [[nodiscard]] double volume() const { return volume_; }
  [[nodiscard]] const Heightfield& surface() const { return surface_; }
  [[nodiscard]] double wall_height() const { return wall_; }

 private:
  /// Cuts the rim down to the walls' height; what it took, per cell (row-major), is added
  /// to `per_cell` when given.
  double spill_over_walls(std::vector<double>* per_cell);

  double length_, width_, wall_, repose_;
  Heightfield surface_;
  double volume_ = 0;  ///< surface_.volume(), recomputed after every edit
};

}  // namespace tandem::terrain
