#pragma once
// One actuated axis (a joint, a vessel hinge) moving to a target under velocity and
// acceleration limits: the time-optimal profile that stops at the target, stepped on
// a fixed time step. State (position, velocity) is plain data kept in the world state.

#include "twin/machine_spec.hpp"

namespace tandem::twin {

struct AxisState {
  double position = 0;
  double velocity = 0;
};

/// Steps `axis` toward `target` by `dt`; returns true once it rests at the target.
/// A target outside the limits is clamped (callers check limits when a command starts).
bool step_axis(AxisState& axis, const AxisLimits& limits, double target, double dt);

/// For continuous joints: the angle equal to `target` modulo 2 pi nearest `current`.
[[nodiscard]] double nearest_equivalent(double target, double current);

/// Whether `value` lies within the limits (with a small tolerance for rounding).
[[nodiscard]] bool within(const AxisLimits& limits, double value);

}  // namespace tandem::twin
