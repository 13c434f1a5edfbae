#include "twin/ground_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tandem::twin {
namespace {

// Samples of the footprint: along and across the tracks.
constexpr int kAlong = 9, kAcross = 5;
// The ground ahead of the leading edge, sampled every kCell for kAhead samples: a rise
// steeper than kStepGradient is a step; a slope is judged over a track nose's length
// (kSlopeCells), so that a low ridge of spilled soil is ridden over and a heap is not.
constexpr double kCell = 0.1, kStepGradient = 1.5;
constexpr int kAhead = 10, kSlopeCells = 10;
constexpr double kPads = 0.8;

}  // namespace

BaseRest rest_on_ground(const SoilContext& ground, const TrackLimits& l, double x, double y,
                        double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  // A symmetric grid: the plane's height, slope along and slope across decouple.
  double sum = 0, su = 0, suu = 0, sv = 0, svv = 0;
  double h[kAlong][kAcross], u[kAlong], v[kAcross];
  for (int a = 0; a < kAlong; ++a) u[a] = l.length_m * (a / double(kAlong - 1) - 0.5);
  for (int b = 0; b < kAcross; ++b) v[b] = l.width_m * (b / double(kAcross - 1) - 0.5);
  for (int a = 0; a < kAlong; ++a) {
    for (int b = 0; b < kAcross; ++b) {
      h[a][b] = ground.ground_height(x + u[a] * c - v[b] * s, y + u[a] * s + v[b] * c);
      sum += h[a][b];
      su += h[a][b] * u[a];
      sv += h[a][b] * v[b];
    }
  }
  for (int a = 0; a < kAlong; ++a) suu += u[a] * u[a] * kAcross;
  for (int b = 0; b < kAcross; ++b) svv += v[b] * v[b] * kAlong;
  const double mean = sum / (kAlong * kAcross), du = su / suu, dv = sv / svv;
  double lift = 0;
  for (int a = 0; a < kAlong; ++a) {
    for (int b = 0; b < kAcross; ++b)
      lift = std::max(lift, h[a][b] - (mean + du * u[a] + dv * v[b]));
  }
  return {mean + lift, std::atan(du), std::atan(dv)};
}

std::string obstacle_ahead(const SoilContext& ground, const TrackLimits& l, double x, double y,
                           double yaw, int direction) {
  const double c = std::cos(yaw) * direction, s = std::sin(yaw) * direction;
  double worst_step = 0, worst_slope = 0;
  Vec3 step_at, slope_at;
  for (int b = 0; b < kAcross; ++b) {
    // Across the tracks' pads, not their outer rims: soil grazing a side is pushed aside.
    const double v = kPads * l.width_m * (b / double(kAcross - 1) - 0.5);
    // The ground along this line of the tracks, from the leading edge on.
    const double ex = x + c * l.length_m / 2 - s * v, ey = y + s * l.length_m / 2 + c * v;
    double h[kAhead + 1];
    for (int k = 0; k <= kAhead; ++k)
      h[k] = ground.ground_height(ex + c * k * kCell, ey + s * k * kCell);
    // A jump steeper than kStepGradient is a step, judged by its height; a step right at
    // the edge is what the tracks meet now.
    const auto step = [&](int k) { return std::abs(h[k + 1] - h[k]) > kStepGradient * kCell; };
    const int first = step(0) ? 0 : 1;  // where the step begins: at once, or a sample on
    double rise = 0;
    for (int k = first; k < kAhead && step(k); ++k) rise += h[k + 1] - h[k];
    if (std::abs(rise) > std::abs(worst_step)) {
      worst_step = rise;
      step_at = {ex + c * (first + 0.5) * kCell, ey + s * (first + 0.5) * kCell, 0};
    }
    // The steepest stretch of kSlopeCells in front, steps left out (they are judged above).
    for (int k = 0; k + kSlopeCells <= kAhead; ++k) {
      double up = 0;
      for (int n = k; n < k + kSlopeCells; ++n) up += step(n) ? 0 : h[n + 1] - h[n];
      const double slope = up / (kSlopeCells * kCell);
      if (std::abs(slope) > std::abs(worst_slope)) {
        worst_slope = slope;
        slope_at = {ex + c * k * kCell, ey + s * k * kCell, 0};
      }
    }
  }
  char buf[160];
  if (std::abs(worst_step) > l.max_step_m) {
    std::snprintf(buf, sizeof buf, "blocked by a %.2f m step %s at (%.1f, %.1f) (limit %.2f m)",
                  std::abs(worst_step), worst_step > 0 ? "up" : "down", step_at.x, step_at.y,
                  l.max_step_m);
    return buf;
  }
  if (std::abs(worst_slope) > l.max_grade) {
    std::snprintf(buf, sizeof buf, "blocked by a %.0f%% slope %s at (%.1f, %.1f) (limit %.0f%%)",
                  100 * std::abs(worst_slope), worst_slope > 0 ? "up" : "down", slope_at.x,
                  slope_at.y, 100 * l.max_grade);
    return buf;
  }
  return "";
}

void settle(TrackState& s, const SoilContext& ground, const TrackLimits& l) {
  if (!l.on_ground) return;
  const BaseRest r = rest_on_ground(ground, l, s.x, s.y, s.yaw);
  s.z = r.z;
  s.pitch = r.pitch;
  s.roll = r.roll;
}

bool brake_on_ground(TrackState& s, const TrackLimits& l, const SoilContext& ground, double dt) {
  const double x = s.x, y = s.y, yaw = s.yaw;
  const bool rest = brake_tracks(s, l, dt);
  if (s.x != x || s.y != y || s.yaw != yaw) settle(s, ground, l);
  return rest;
}

bool drive_on_ground(TrackState& s, TrackGoal& goal, const TrackLimits& l,
                     const SoilContext& ground, double dt, double slip, std::mt19937_64& rng,
                     std::string& blocked) {
  const TrackState before = s;
  const bool done = step_tracks(s, goal, l, dt, slip, rng);
  if (l.on_ground && (s.x != before.x || s.y != before.y)) {
    const std::string why = obstacle_ahead(ground, l, s.x, s.y, s.yaw, s.speed >= 0 ? 1 : -1);
    if (!why.empty()) {
      s = before;
      s.speed = 0;
      s.yaw_rate = 0;
      blocked = why;
      return false;
    }
  }
  settle(s, ground, l);
  return done;
}

}  // namespace tandem::twin
