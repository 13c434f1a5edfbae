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

// How the cones are scanned: rings `ring_gap` apart, heights off by `noise` (one
// sigma), and where `lateral`, each return moved across its ring by that much noise
// too (a range error moves a return along its ray). Nothing is seen beyond
// `hidden_from_y` (a wall's shadow).
struct Scan {
  double ring_gap = 0.25, noise = 0.01, lateral = 0, hidden_from_y = 1e9;
};

double read_volume(const Cone& cone, const Scan& scan) {
  constexpr double kCell = 0.1, kLength = 3.6, kWidth = 2.1, kFloor = 1.6;
  const int nx = 36, ny = 21;
  HeightGrid grid(nx, ny);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0, 1);
  // The rings cross the bed at a slant, as they do from a pole beside it.
  for (double offset = -3; offset < 3; offset += scan.ring_gap) {
    for (double t = -3; t < 3; t += 0.03) {
      const double across = offset + scan.lateral * n(rng);
      const double x = t * 0.94 + across * 0.34 + kLength / 2,
                   y = -t * 0.34 + across * 0.94 + kWidth / 2;
      const double dz = scan.noise * n(rng);
      if (x < 0 || y < 0 || x >= kLength || y >= kWidth || y > scan.hidden_from_y) continue;
      const int i = static_cast<int>(x / kCell), j = static_cast<int>(y / kCell);
      grid.add(i, j, x / kCell - i, y / kCell - j, kFloor + cone.at(x, y) + dz);
    }
  }
  const std::vector<double> h = grid.surface_over_floor(kFloor, scan.noise, kCell);
  double m3 = 0;
  for (double z : h) m3 += (z - kFloor) * kCell * kCell;
  return m3;
}

double read_volume(const Cone& cone, double ring_gap, double noise) {
  return read_volume(cone, Scan{ring_gap, noise});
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

// 5 cm of noise, the returns scattered across their rings by as much: a plane through
// one ring's returns alone takes its tilt across the ring from that scatter, and
// carried across the gap to the next ring it reads the gap 0.1-0.2 m off. With a tilt
// fixed only by a wider spread these seven small cones (0.16-0.73 m3) read -7.8% to
// +0.7% (rms 3.5%); fixed by any spread over 2 cm, -12% to -0.1% (rms 5.6%).
TEST(HeightGrid, ANoisyRingFixesNoTiltAcrossTheGapBesideIt) {
  double sum2 = 0;
  int n = 0;
  for (const Cone& cone :
       {Cone{1.8, 1.05, 0.9, 0.63}, Cone{1.1, 0.9, 0.6, 0.42}, Cone{2.3, 1.05, 0.95, 0.66},
        Cone{1.5, 0.8, 0.7, 0.49}, Cone{2.6, 1.2, 0.8, 0.56}, Cone{0.9, 1.2, 0.75, 0.52},
        Cone{2.0, 0.9, 1.0, 0.7}}) {
    const double m3 = read_volume(cone, Scan{0.25, 0.05, 0.05});
    const double off = m3 / cone.volume() - 1;
    std::printf("cone of %.2f m at 5 cm of noise: %+.2f%%\n", cone.radius, 100 * off);
    EXPECT_NEAR(off, 0, 0.10) << cone.radius;
    sum2 += off * off, ++n;
  }
  EXPECT_LT(std::sqrt(sum2 / n), 0.045);
}

// A heap against a wall whose shadow hides its far side (a fifth of the smaller cone
// unseen): the hidden flank is guessed from what is seen, and never over the floor
// beyond it. Where the returns around a hidden cell all lie on the floor it is floor,
// and at the toe the flank's plane bounds it: +13% and +5% (+20% and +9% before
// those two rules and the noise-wide spread above).
TEST(HeightGrid, AHeapsHiddenSideIsFilledFromItsSeenFlank) {
  for (const Cone& cone : {Cone{1.2, 1.45, 0.6, 0.42}, Cone{2.4, 1.4, 0.65, 0.45}}) {
    const double m3 = read_volume(cone, Scan{0.25, 0.02, 0.02, 1.75});
    const double off = m3 / cone.volume() - 1;
    std::printf("cone of %.2f m, strip from y = 1.75 m hidden: %+.2f%%\n", cone.radius, 100 * off);
    EXPECT_GT(off, -0.05) << cone.radius;
    EXPECT_LT(off, 0.16) << cone.radius;
  }
}

TEST(HeightGrid, ReadsTheScatterOfItsReturnsAboutTheSurface) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> at(0, 1);
  for (const double noise : {0.005, 0.02, 0.05}) {
    std::normal_distribution<double> n(0, noise);
    HeightGrid grid(30, 20);
    for (int i = 0; i < 30; ++i) {
      for (int j = 0; j < 20; ++j) {
        for (int k = 0; k < 8; ++k) {
          const double fx = at(rng), fy = at(rng);
          grid.add(i, j, fx, fy, 1.0 + 0.07 * (i + fx) - 0.03 * (j + fy) + n(rng));
        }
      }
    }
    EXPECT_NEAR(grid.scatter_about_planes(), noise, 0.1 * noise);
  }
  HeightGrid few(30, 20);
  few.add(3, 3, 1.0);
  EXPECT_LT(few.scatter_about_planes(), 0);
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

// Cells are kept in one array, packed when read: returns added after some cells were
// cleared read as if the grid had been filled with what survived, in the same order.
TEST(HeightGrid, ReturnsAddedAfterACellIsClearedReadAsAFreshGridWithTheSurvivors) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> at(0.0, 1.0), z(0.95, 1.05);
  struct Return {
    int i, j;
    double fx, fy, z;
  };
  std::vector<Return> first, second;
  for (int n = 0; n < 600; ++n) {
    if (n % 12 == 6 && (n / 12) % 12 == 6) continue;
    first.push_back({n % 12, (n / 12) % 12, at(rng), at(rng), z(rng)});
  }
  first.push_back({6, 6, 0.5, 0.5, 2.5});  // a cell of one spike, dropped below
  for (int n = 0; n < 300; ++n)
    second.push_back({(n * 7) % 12, (n * 5) % 12, at(rng), at(rng), z(rng)});
  HeightGrid grid(12, 12);
  for (const Return& r : first) grid.add(r.i, r.j, r.fx, r.fy, r.z);
  grid.drop_spikes(0.1, 0.05);
  ASSERT_FALSE(grid.known(6, 6));
  for (const Return& r : second) grid.add(r.i, r.j, r.fx, r.fy, r.z);
  HeightGrid fresh(12, 12);
  for (const Return& r : first) {
    if (r.i != 6 || r.j != 6) fresh.add(r.i, r.j, r.fx, r.fy, r.z);
  }
  for (const Return& r : second) fresh.add(r.i, r.j, r.fx, r.fy, r.z);
  EXPECT_TRUE(grid.known(6, 6));  // cell (6, 6) has returns of the second batch
  EXPECT_EQ(grid.surface(), fresh.surface());
  EXPECT_EQ(grid.surface_over_floor(0.9, 0.02, 0.2), fresh.surface_over_floor(0.9, 0.02, 0.2));
}

}  // namespace
}  // namespace tandem::sensing
