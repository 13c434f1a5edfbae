#include "site/polygon_cells.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::site {

PolygonBounds polygon_bounds(const std::vector<Point2>& polygon) {
  PolygonBounds b;
  for (const Point2& p : polygon) {
    b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y)};
    b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y)};
  }
  return b;
}

PolygonCells::PolygonCells(const std::vector<Point2>& polygon, double x0, double y0, double cell,
                           int nx, int ny)
    : polygon_(polygon),
      bounds_(polygon_bounds(polygon)),
      x0_(x0),
      y0_(y0),
      cell_(cell),
      nx_(std::max(0, nx)),
      ny_(std::max(0, ny)),
      covers_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), Cover::kCrossed) {
  // An edge can cross a cell only where its bounding box meets the cell's: cells
  // outside every edge's box are decided by their centre.
  struct Span {
    double x0, y0, x1, y1;
  };
  std::vector<Span> edges;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2 &a = polygon[i], &b = polygon[j];
    edges.push_back({std::min(a.x, b.x) - kNear, std::min(a.y, b.y) - kNear,
                     std::max(a.x, b.x) + kNear, std::max(a.y, b.y) + kNear});
  }
  std::vector<double> crossings;
  for (int j = 0; j < ny_; ++j) {
    const double cy0 = y0 + j * cell, cy1 = cy0 + cell, y = cy0 + cell / 2;
    // Where the edges cross the row of centres, as point_in_polygon computes them: a
    // centre is inside when an odd number lie to its right.
    crossings.clear();
    for (std::size_t i = 0, k = polygon.size() - 1; i < polygon.size(); k = i++) {
      const Point2 &a = polygon[i], &b = polygon[k];
      if ((a.y > y) != (b.y > y)) crossings.push_back((b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x);
    }
    for (int i = 0; i < nx_; ++i) {
      const double cx0 = x0 + i * cell, cx1 = cx0 + cell, x = cx0 + cell / 2;
      const bool crossed = std::any_of(edges.begin(), edges.end(), [&](const Span& e) {
        return e.x0 <= cx1 && e.x1 >= cx0 && e.y0 <= cy1 && e.y1 >= cy0;
      });
      if (crossed) continue;
      const auto right =
          std::count_if(crossings.begin(), crossings.end(), [&](double c) { return x < c; });
      covers_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
              static_cast<std::size_t>(i)] = right % 2 == 1 ? Cover::kInside : Cover::kOutside;
    }
  }
}

PolygonCells PolygonCells::covering(const std::vector<Point2>& polygon, double cell) {
  if (polygon.empty()) return PolygonCells(polygon, 0, 0, cell, 0, 0);
  const PolygonBounds b = polygon_bounds(polygon);
  return PolygonCells(polygon, b.lo.x, b.lo.y, cell,
                      static_cast<int>(std::ceil((b.hi.x - b.lo.x) / cell)),
                      static_cast<int>(std::ceil((b.hi.y - b.lo.y) / cell)));
}

bool PolygonCells::contains(Point2 p) const {
  // Off the polygon's bounds the even-odd count is even: no edge spans the point's
  // height, or every edge that does lies on one side of it.
  if (p.x < bounds_.lo.x - kNear || p.y < bounds_.lo.y - kNear || p.x > bounds_.hi.x + kNear ||
      p.y > bounds_.hi.y + kNear)
    return false;
  const double fi = std::floor((p.x - x0_) / cell_), fj = std::floor((p.y - y0_) / cell_);
  if (fi >= 0 && fj >= 0 && fi < nx_ && fj < ny_) {
    const Cover c = cover(static_cast<int>(fi), static_cast<int>(fj));
    if (c != Cover::kCrossed) return c == Cover::kInside;
  }
  return point_in_polygon(polygon_, p);
}

}  // namespace tandem::site
