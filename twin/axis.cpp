#include "twin/axis.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::twin {
namespace {
constexpr double kPositionTolerance = 1e-4;
constexpr double kLimitTolerance = 1e-6;
}  // namespace

bool step_axis(AxisState& axis, const AxisLimits& limits, double target, double dt) {
  target = std::clamp(target, limits.lower, limits.upper);
  const double error = target - axis.position;
  const double a = limits.max_acceleration;
  if (std::abs(error) <= kPositionTolerance && std::abs(axis.velocity) <= a * dt) {
    axis.position = target;
    axis.velocity = 0;
    return true;
  }
  // The fastest speed from which the axis can still stop at the target.
  const double stopping = std::sqrt(2 * a * std::abs(error));
  const double desired = std::copysign(std::min(limits.max_velocity, stopping), error);
  const double dv = std::clamp(desired - axis.velocity, -a * dt, a * dt);
  axis.velocity += dv;
  double move = axis.velocity * dt;
  if ((error > 0 && move > error) || (error < 0 && move < error)) {
    move = error;  // arrive exactly; the last step may brake harder than `a` by < a*dt
    axis.velocity = 0;
  }
  axis.position += move;
  return false;
}

double nearest_equivalent(double target, double current) {
  const double two_pi = 2 * M_PI;
  return target + two_pi * std::round((current - target) / two_pi);
}

bool within(const AxisLimits& limits, double value) {
  return value >= limits.lower - kLimitTolerance && value <= limits.upper + kLimitTolerance;
}

}  // namespace tandem::twin
