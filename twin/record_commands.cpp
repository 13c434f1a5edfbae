#include "twin/record_commands.hpp"

namespace tandem::twin {

hal::ChangePose pose_command(const site::JointPose& p) {
  return {{p.swing_joint, p.boom_joint, p.arm_joint, p.bucket_joint}};
}

hal::Excavate dig_command(const site::PositionWithAngle& p) {
  return {p.x, p.y, p.z, p.theta_w, p.stroke_m, p.theta_end_w, p.search_m};
}

hal::FollowWaypoints path_command(const site::Waypoints& w) {
  hal::FollowWaypoints f;
  for (std::size_t i = 0; i < w.size(); ++i) {
    f.waypoints.push_back({w.x[i], w.y[i], w.z[i], w.qx[i], w.qy[i], w.qz[i], w.qw[i]});
  }
  return f;
}

hal::CommandStatus run_to_end(World& world, hal::Machine& machine, const hal::CommandBody& body,
                              double limit_s) {
  const hal::CommandId id = machine.send({body, false});
  const double end = world.time() + limit_s;
  while (machine.status(id).state == hal::CommandState::kRunning && world.time() < end)
    world.step();
  return machine.status(id);
}

}  // namespace tandem::twin
