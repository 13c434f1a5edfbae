#include "twin/track_drive.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::twin {
namespace {

constexpr double kPassRadius = 0.5;  // an intermediate waypoint counts as passed within this
constexpr double kArriveRadius = 0.08;
constexpr double kHeadingTolerance = 0.01;
constexpr double kPivotAbove = 0.6;  // heading error (rad) beyond which the tracks pivot
constexpr double kHeadingGain = 1.5;

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

// Speed and yaw rate toward their targets under the acceleration limits.
void actuate(TrackState& s, const TrackLimits& l, double speed, double yaw_rate, double dt) {
  s.speed =
      approach(s.speed, std::clamp(speed, -l.max_speed, l.max_speed), l.max_acceleration * dt);
  s.yaw_rate = approach(s.yaw_rate, std::clamp(yaw_rate, -l.max_yaw_rate, l.max_yaw_rate),
                        l.max_yaw_acceleration * dt);
}

// The largest rate from which the tracks can still stop within `distance`.
double stopping_rate(double distance, double acceleration) {
  return std::sqrt(2 * acceleration * std::max(0.0, distance));
}

}  // namespace

double waypoint_yaw(const hal::Pose3& p) {
  return std::atan2(2 * (p.qw * p.qz + p.qx * p.qy), 1 - 2 * (p.qy * p.qy + p.qz * p.qz));
}

bool brake_tracks(TrackState& s, const TrackLimits& limits, double dt) {
  actuate(s, limits, 0, 0, dt);
  s.x += s.speed * std::cos(s.yaw) * dt;
  s.y += s.speed * std::sin(s.yaw) * dt;
  s.yaw += s.yaw_rate * dt;
  return s.speed == 0 && s.yaw_rate == 0;
}

bool step_tracks(TrackState& s, TrackGoal& goal, const TrackLimits& l, double dt, double slip,
                 std::mt19937_64& rng) {
  if (goal.waypoints.empty()) return brake_tracks(s, l, dt);
  const std::size_t last = goal.waypoints.size() - 1;
  // Passing an intermediate waypoint is enough; the last one must be reached.
  while (goal.next < last && std::hypot(goal.waypoints[goal.next].x - s.x,
                                        goal.waypoints[goal.next].y - s.y) < kPassRadius) {
    ++goal.next;
  }
  const hal::Pose3& target = goal.waypoints[goal.next];
  const double dx = target.x - s.x, dy = target.y - s.y;
  const double distance = std::hypot(dx, dy);
  if (goal.next == last && (goal.final_turn || distance < kArriveRadius)) goal.final_turn = true;

  double speed = 0, yaw_rate = 0;
  if (goal.final_turn) {
    const double error = std::remainder(waypoint_yaw(target) - s.yaw, 2 * M_PI);
    if (std::abs(error) < kHeadingTolerance && std::abs(s.speed) < 1e-3 &&
        std::abs(s.yaw_rate) < l.max_yaw_acceleration * dt) {
      s.speed = 0;
      s.yaw_rate = 0;
      return true;
    }
    yaw_rate = std::copysign(
        std::min(l.max_yaw_rate, stopping_rate(std::abs(error), l.max_yaw_acceleration)), error);
  } else {
    const double error = std::remainder(std::atan2(dy, dx) - s.yaw, 2 * M_PI);
    // Distance left along the path, to slow down for the last waypoint in time.
    double remaining = distance;
    for (std::size_t k = goal.next; k < last; ++k) {
      remaining += std::hypot(goal.waypoints[k + 1].x - goal.waypoints[k].x,
                              goal.waypoints[k + 1].y - goal.waypoints[k].y);
    }
    if (std::abs(error) > kPivotAbove && distance > kPassRadius) {
      yaw_rate = std::copysign(
          std::min(l.max_yaw_rate, stopping_rate(std::abs(error), l.max_yaw_acceleration)), error);
    } else {
      speed = std::min(l.max_speed, stopping_rate(remaining, l.max_acceleration)) * std::cos(error);
      yaw_rate = kHeadingGain * error;
    }
  }
  actuate(s, l, speed, yaw_rate, dt);
  double turn = s.yaw_rate;
  if (slip > 0) {
    std::normal_distribution<double> noise(0.0, slip);
    turn += noise(rng) * (std::abs(s.yaw_rate) + std::abs(s.speed) * 0.1);
  }
  s.x += s.speed * std::cos(s.yaw) * dt;
  s.y += s.speed * std::sin(s.yaw) * dt;
  s.yaw = std::remainder(s.yaw + turn * dt, 2 * M_PI);
  return false;
}

}  // namespace tandem::twin
