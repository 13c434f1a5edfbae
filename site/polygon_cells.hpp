#pragma once
// A polygon's bounds, and point_in_polygon over a grid, answered per cell where it can be: a cell
// that no edge of the polygon comes near is inside or outside as a whole, and only the cells an
// edge crosses test their points one by one. Sensing tests every return of a cloud against a
// place's zone; most lie far from its edges.

#include <cstdint>
#include <vector>

#include "site/site.hpp"

namespace tandem::site {

/// A polygon's bounding box: lowest and highest corners (lo > hi for no vertex).
struct PolygonBounds {
  Point2 lo{1e300, 1e300}, hi{-1e300, -1e300};
};
[[nodiscard]] PolygonBounds polygon_bounds(const std::vector<Point2>& polygon);

class PolygonCells {
 public:
  /// Cells `cell` m wide, (0, 0) with its low corner at (x0, y0), nx by ny. `polygon`
  /// is kept by reference: it must outlive this.
  PolygonCells(const std::vector<Point2>& polygon, double x0, double y0, double cell, int nx,
               int ny);
  /// Cells `cell` m wide over the polygon's own bounds.
  [[nodiscard]] static PolygonCells covering(const std::vector<Point2>& polygon, double cell);

  enum class Cover : std::uint8_t { kOutside, kInside, kCrossed };
  /// Whether cell (i, j) lies wholly outside, wholly inside, or an edge comes within
  /// kNear of it.
  [[nodiscard]] Cover cover(int i, int j) const {
    return covers_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
                   static_cast<std::size_t>(i)];
  }
  /// point_in_polygon(polygon, p), to the bit: false off the polygon's bounds, from
  /// its cell's cover where no edge comes near the cell, else by the test itself.
  [[nodiscard]] bool contains(Point2 p) const;

  /// How near an edge may come before a cell counts as crossed: far above the rounding
  /// of a site's coordinates, so that every point of an uncrossed cell is decided by
  /// the even-odd test as its cell's centre is.
  static constexpr double kNear = 1e-6;

 private:
  const std::vector<Point2>& polygon_;
  PolygonBounds bounds_;
  double x0_, y0_, cell_;
  int nx_, ny_;
  std::vector<Cover> covers_;
};

}  // namespace tandem::site
