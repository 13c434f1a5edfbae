// A polygon's cells against point_in_polygon, point by point: the cell-wise answer
// must be the test's own, on edges, on vertices, on grid lines and off the bounds too.

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "site/polygon_cells.hpp"

namespace tandem::site {
namespace {

// Points spread over and around `polygon`, with the ones a cell-wise answer is most
// likely to get wrong: on its vertices, along its edges, on the grid's lines.
std::vector<Point2> probes(const std::vector<Point2>& polygon, double x0, double y0, double cell,
                           int nx, int ny) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point2> out;
  const double w = nx * cell, h = ny * cell;
  for (int k = 0; k < 20000; ++k)
    out.push_back({x0 - 1 + (w + 2) * u(rng), y0 - 1 + (h + 2) * u(rng)});
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    out.push_back(polygon[i]);
    for (int k = 0; k <= 50; ++k) {
      const double t = k / 50.0;
      out.push_back({polygon[j].x + (polygon[i].x - polygon[j].x) * t,
                     polygon[j].y + (polygon[i].y - polygon[j].y) * t});
    }
  }
  for (int i = 0; i <= nx; ++i) {
    for (int k = 0; k < 40; ++k) out.push_back({x0 + i * cell, y0 + h * u(rng)});
  }
  for (int j = 0; j <= ny; ++j) {
    for (int k = 0; k < 40; ++k) out.push_back({x0 + w * u(rng), y0 + j * cell});
  }
  return out;
}

void expect_same_as_the_test(const std::vector<Point2>& polygon, double x0, double y0, double cell,
                             int nx, int ny) {
  const PolygonCells cells(polygon, x0, y0, cell, nx, ny);
  int inside = 0, crossed = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      inside += cells.cover(i, j) == PolygonCells::Cover::kInside;
      crossed += cells.cover(i, j) == PolygonCells::Cover::kCrossed;
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(crossed, 0);
  EXPECT_LT(crossed, nx * ny / 2);  // most cells are answered whole
  for (const Point2& p : probes(polygon, x0, y0, cell, nx, ny)) {
    ASSERT_EQ(cells.contains(p), point_in_polygon(polygon, p))
        << "at (" << p.x << ", " << p.y << ")";
  }
}

TEST(PolygonCells, ARectangleAlignedWithTheCellsAnswersAsTheTest) {
  // The zone's edges on the grid's lines, as a place's zone and its sensing grid are.
  expect_same_as_the_test({{-4.5, -8.8}, {5.5, -8.8}, {5.5, -4.2}, {-4.5, -4.2}}, -4.5, -8.8, 0.2,
                          50, 23);
}

TEST(PolygonCells, AConcaveSlantedPolygonOnAWiderGridAnswersAsTheTest) {
  const std::vector<Point2> l_shape{{0, 0}, {6, 0.5}, {5.5, 2}, {2.2, 2.3}, {2.7, 6}, {0.3, 5.1}};
  expect_same_as_the_test(l_shape, -3, -2, 0.25, 48, 40);
}

TEST(PolygonCells, PointsOffTheGridAndOffTheBoundsAreStillAnswered) {
  const std::vector<Point2> triangle{{0, 0}, {4, 0}, {1, 3}};
  // A grid over part of the triangle only: the rest is answered by the test itself.
  const PolygonCells cells(triangle, 0, 0, 0.5, 4, 2);
  for (const Point2 p : {Point2{3.0, 0.5}, Point2{0.5, 2.5}, Point2{1.0, 3.0}, Point2{-0.1, 0.0},
                         Point2{5.0, 1.0}, Point2{2.0, -1e-12}, Point2{0.9, 2.6}}) {
    EXPECT_EQ(cells.contains(p), point_in_polygon(triangle, p)) << p.x << ", " << p.y;
  }
}

}  // namespace
}  // namespace tandem::site
