#pragma once
// hal commands from site records, and running one command on the twin to its end:
// for tests, benchmarks and tools that drive machines without a behavior tree.

#include "site/site.hpp"
#include "twin/world.hpp"

namespace tandem::twin {

[[nodiscard]] hal::ChangePose pose_command(const site::JointPose& p);
[[nodiscard]] hal::Excavate dig_command(const site::PositionWithAngle& p);
[[nodiscard]] hal::FollowWaypoints path_command(const site::Waypoints& w);

/// Sends `body` to `machine` and steps the world until it ends or `limit_s` passes
/// (then it is still running).
hal::CommandStatus run_to_end(World& world, hal::Machine& machine, const hal::CommandBody& body,
                              double limit_s);

}  // namespace tandem::twin
