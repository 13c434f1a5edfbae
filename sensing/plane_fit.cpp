#include "sensing/plane_fit.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::sensing {

std::optional<Plane> fit_plane(const std::vector<PlaneSample>& samples, double min_spread) {
  double sw = 0, sx = 0, sy = 0, sz = 0;
  for (const PlaneSample& p : samples) sw += p.w, sx += p.w * p.x, sy += p.w * p.y, sz += p.w * p.z;
  if (sw <= 0) return std::nullopt;
  const double mx = sx / sw, my = sy / sw, mz = sz / sw;
  double cxx = 0, cxy = 0, cyy = 0, cxz = 0, cyz = 0;
  for (const PlaneSample& p : samples) {
    const double x = p.x - mx, y = p.y - my, z = p.z - mz;
    cxx += p.w * x * x, cxy += p.w * x * y, cyy += p.w * y * y;
    cxz += p.w * x * z, cyz += p.w * y * z;
  }
  cxx /= sw, cxy /= sw, cyy /= sw, cxz /= sw, cyz /= sw;
  // The smaller eigenvalue of the positions' covariance: their spread across the line
  // they come closest to lying on.
  const double mean = (cxx + cyy) / 2, dev = std::sqrt((cxx - cyy) * (cxx - cyy) / 4 + cxy * cxy);
  if (mean - dev < min_spread * min_spread) return std::nullopt;
  const double det = cxx * cyy - cxy * cxy;
  const double dx = (cxz * cyy - cyz * cxy) / det, dy = (cyz * cxx - cxz * cxy) / det;
  return Plane{mz - dx * mx - dy * my, dx, dy};
}

std::optional<Plane> fit_plane_robustly(std::vector<PlaneSample>& samples, double min_spread,
                                        double tolerance) {
  const std::optional<Plane> first = fit_plane(samples, min_spread);
  if (!first) return std::nullopt;
  const auto off = [&](const PlaneSample& p) {
    return std::abs(p.z - (first->at + first->dx * p.x + first->dy * p.y)) > tolerance;
  };
  const std::size_t before = samples.size();
  samples.erase(std::remove_if(samples.begin(), samples.end(), off), samples.end());
  if (samples.size() == before) return first;
  return fit_plane(samples, min_spread);
}

}  // namespace tandem::sensing
