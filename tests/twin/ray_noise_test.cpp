#include "twin/ray_noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tandem::twin {
namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Half a million normals from as many rays of one scan, checked against the closed-form
// distribution: moments, the tails the ziggurat handles apart, and the largest gap
// between the sample's distribution and the exact one (Kolmogorov-Smirnov).
TEST(RayStream, NormalsFollowTheStandardNormalDistribution) {
  constexpr std::size_t n = 500000;
  std::vector<double> x(n);
  for (std::size_t r = 0; r < n; ++r) x[r] = RayStream(0x5eed, r).normal();
  double mean = 0, m2 = 0, m4 = 0;
  std::size_t beyond3 = 0, beyond_tail = 0;
  for (double v : x) {
    mean += v;
    m2 += v * v;
    m4 += v * v * v * v;
    beyond3 += std::abs(v) > 3;
    beyond_tail += std::abs(v) > 3.442619855899;
  }
  mean /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(mean, 0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(m2, 1, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3, 5 * std::sqrt(96.0 / n));
  const double p3 = 2 * normal_cdf(-3), p_tail = 2 * normal_cdf(-3.442619855899);
  EXPECT_NEAR(static_cast<double>(beyond3) / n, p3, 5 * std::sqrt(p3 / n));
  EXPECT_NEAR(static_cast<double>(beyond_tail) / n, p_tail, 5 * std::sqrt(p_tail / n));
  std::sort(x.begin(), x.end());
  double gap = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double f = normal_cdf(x[k]);
    gap = std::max({gap, std::abs(f - static_cast<double>(k) / n),
                    std::abs(f - static_cast<double>(k + 1) / n)});
  }
  // 1.95 / sqrt(n) is the 0.1% critical value.
  EXPECT_LT(gap, 1.95 / std::sqrt(static_cast<double>(n)));
}

// Neighbouring rays, and one ray's successive numbers, are uncorrelated; another key
// gives other numbers; the same key and ray give the same numbers.
TEST(RayStream, RaysAreIndependentAndReproducible) {
  constexpr std::size_t n = 200000;
  double across = 0, along = 0, keys = 0;
  for (std::size_t r = 0; r < n; ++r) {
    RayStream a(7, r), b(7, r + 1), c(8, r);
    const double ua = a.uniform() - 0.5, ub = b.uniform() - 0.5, uc = c.uniform() - 0.5;
    across += ua * ub;
    keys += ua * uc;
    along += ua * (a.uniform() - 0.5);
  }
  // Each product has variance 1/144; five standard errors.
  const double bound = 5 * std::sqrt(1.0 / 144 / n);
  EXPECT_LT(std::abs(across / n), bound);
  EXPECT_LT(std::abs(along / n), bound);
  EXPECT_LT(std::abs(keys / n), bound);
  RayStream x(42, 9), y(42, 9);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(x.normal(), y.normal());
}

// Uniforms lie strictly inside (0, 1), so that their logarithm is finite.
TEST(RayStream, UniformsAvoidZeroAndOne) {
  for (std::size_t r = 0; r < 100000; ++r) {
    const double u = RayStream(0, r).uniform();
    ASSERT_GT(u, 0);
    ASSERT_LT(u, 1);
  }
}

}  // namespace
}  // namespace tandem::twin
