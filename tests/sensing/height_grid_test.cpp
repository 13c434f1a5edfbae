// Planes through height samples and the surfaces read from a height grid, against
// shapes whose volumes are known in closed form.

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "sensing/height_grid.hpp"
#include "sensing/plane_fit.hpp"

namespace tandem::sensing {
namespace {

TEST(PlaneFit, RecoversAPlaneExactlyAndRefusesALine) {
  std::vector<PlaneSample> s;
  for (int k = 0; k < 20; ++k) {
    const double x = std::cos(k) * 1.3, y = std::sin(2 * k) * 0.9;
    s.push_back({x, y, 0.4 + 0.2 * x - 0.7 * y, 1.0 + k % 3});
  }
  const std::optional<Plane> p = fit_plane(s, 0.2);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->at, 0.4, 1e-12);
  EXPECT_NEAR(p->dx, 0.2, 1e-12);
  EXPECT_NEAR(p->dy, -0.7, 1e-12);
  // One ring's returns: a line leaves the tilt across it free.
  std::vector<PlaneSample> line;
  for (int k = 0; k < 20; ++k) line.push_back({k * 0.1, 0.5 + k * 0.1 + 0.001 * (k % 2), 1.0, 1});
  EXPECT_FALSE(fit_plane(line, 0.2));
}

TEST(PlaneFit, ARobustFitLeavesAStrayOut) {
  std::vector<PlaneSample> s;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) s.push_back({double(i), double(j), 1.0 + 0.1 * i, 1});
  }
  s.push_back({0.2, 0.1, 1.8, 1});  // a wall's face return, 0.8 m off
  const std::optional<Plane> plain = fit_plane(s, 0.2);
  std::vector<PlaneSample> kept = s;
  const std::optional<Plane> robust = fit_plane_robustly(kept, 0.2, 0.1);
  ASSERT_TRUE(plain && robust);
  EXPECT_GT(plain->at, 1.02);
  EXPECT_NEAR(robust->at, 1.0, 1e-12);
  EXPECT_EQ(kept.size(), s.size() - 1);
}

// A cone of soil at its angle of repose (35 degrees) standing on the floor of a
// 3.6 x 2.1 m bed, seen the way a LiDAR sees it: rows of returns 0.25 m apart (its
// rings), 3 cm apart along them, with 1 cm of noise. The cone holds pi r^2 h / 3.
struct Cone {
  double cx, cy, radius, height;
  [[nodiscard]] double at(double x, double y) const {
    const double r = std::hypot(x - cx, y - cy);
    return r >= radius ? 0 : height * (1 - r / radius);
  }
  [[nodiscard]] double volume() const { return M_PI * radius * radius * height / 3; }
};

double read_volume(const Cone& cone, double ring_gap, double noise) {
  constexpr double kCell = 0.1, kLength = 3.6, kWidth = 2.1, kFloor = 1.6;
  const int nx = 36, ny = 21;
  HeightGrid grid(nx, ny);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0, noise);
  // The rings cross the bed at a slant, as they do from a pole beside it.
  for (double offset = -3; offset < 3; offset += ring_gap) {
    for (double t = -3; t < 3; t += 0.03) {
      const double x = t * 0.94 + offset * 0.34 + kLength / 2,
                   y = -t * 0.34 + offset * 0.94 + kWidth / 2;
      if (x < 0 || y < 0 || x >= kLength || y >= kWidth) continue;
      const int i = static_cast<int>(x / kCell), j = static_cast<int>(y / kCell);
      grid.add(i, j, x / kCell - i, y / kCell - j, kFloor + cone.at(x, y) + n(rng));
    }
  }
  const std::vector<double> h = grid.surface_over_floor(kFloor, noise);
  double m3 = 0;
  for (double z : h) m3 += (z - kFloor) * kCell * kCell;
  return m3;
}

TEST(HeightGrid, ReadsAConeOnTheFloorWithinTwoPercentOrThreeBetweenWideRings) {
  // Rings 0.1 m apart (near the pole) and 0.25 m (farther off). Between the wider ones a
  // plane spans more of the crest, which it cuts: a sharp cone reads up to 2.5% low.
  for (const double gap : {0.1, 0.25}) {
    const double tolerance = gap < 0.2 ? 0.02 : 0.03;
    for (const Cone& cone :
         {Cone{1.8, 1.05, 0.9, 0.63}, Cone{1.1, 0.9, 0.6, 0.42}, Cone{2.3, 1.05, 0.95, 0.66}}) {
      const double m3 = read_volume(cone, gap, 0.01);
      std::printf("cone of %.2f m, rings %.2f m apart: %+.2f%%\n", cone.radius, gap,
                  100 * (m3 / cone.volume() - 1));
      EXPECT_NEAR(m3, cone.volume(), tolerance * cone.volume())
          << cone.radius << " m, rings " << gap;
    }
  }
}

TEST(HeightGrid, AnEmptyFloorReadsNothingWhateverItsNoise) {
  for (const double noise : {0.005, 0.02, 0.05}) {
    const double m3 = read_volume(Cone{1.8, 1.05, 0, 0}, 0.25, noise);
    EXPECT_NEAR(m3, 0, 0.005) << noise;
  }
}

TEST(HeightGrid, DropsAStrayReturnStandingOffTheSurface) {
  HeightGrid grid(10, 10);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) grid.add(i, j, 1.0);
  }
  grid.add(5, 5, 1.9);  // with the cell's own return, a median of 1.45
  grid.add(9, 9, 1.9);
  grid.add(9, 9, 1.9);
  grid.drop_spikes(0.1, 0.05);
  EXPECT_FALSE(grid.known(5, 5));
  EXPECT_FALSE(grid.known(9, 9));
  EXPECT_TRUE(grid.known(4, 5));
}

}  // namespace
}  // namespace tandem::sensing
