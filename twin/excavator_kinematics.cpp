#include "twin/excavator_kinematics.hpp"

#include <cmath>
#include <cstdio>

#include "twin/axis.hpp"

namespace tandem::twin {

Planar arm_pin(const ExcavatorSpec& s, const hal::JointTargets& q) {
  const double arm = q.boom - q.arm;
  return {s.foot_forward + s.boom * std::cos(q.boom) + s.arm * std::cos(arm),
          s.foot_height + s.boom * std::sin(q.boom) + s.arm * std::sin(arm)};
}

double bucket_angle(const hal::JointTargets& q) { return q.boom - q.arm - q.bucket; }

Planar bucket_tip(const ExcavatorSpec& s, const hal::JointTargets& q) {
  const Planar pin = arm_pin(s, q);
  const double b = bucket_angle(q);
  return {pin.r + s.bucket * std::cos(b), pin.z + s.bucket * std::sin(b)};
}

Vec3 to_site(const Base& base, double swing, Planar p) {
  const double heading = base.yaw + swing;
  return {base.x + p.r * std::cos(heading), base.y + p.r * std::sin(heading), base.z + p.z};
}

IkSolution solve_tip(const ExcavatorSpec& s, const Base& base, Vec3 tip, double theta_w) {
  const double dx = tip.x - base.x, dy = tip.y - base.y;
  const double reach = std::hypot(dx, dy);
  hal::JointTargets q;
  q.swing = reach > 1e-9 ? std::remainder(std::atan2(dy, dx) - base.yaw, 2 * M_PI) : 0.0;
  // The arm pin relative to the boom foot, in the arm plane.
  const double pr = reach - s.foot_forward - s.bucket * std::cos(theta_w);
  const double pz = tip.z - base.z - s.foot_height - s.bucket * std::sin(theta_w);
  const double d2 = pr * pr + pz * pz;
  const double c = (d2 - s.boom * s.boom - s.arm * s.arm) / (2 * s.boom * s.arm);
  char buf[160];
  if (c > 1 || c < -1) {
    std::snprintf(buf, sizeof buf, "bucket tip (%.2f, %.2f, %.2f) is %s the arm's reach", tip.x,
                  tip.y, tip.z, c > 1 ? "beyond" : "too close for");
    return {std::nullopt, buf};
  }
  // Relative arm angle (arm minus boom) is negative: folded down.
  const double rel = -std::acos(c);
  q.boom = std::atan2(pz, pr) - std::atan2(s.arm * std::sin(rel), s.boom + s.arm * std::cos(rel));
  q.arm = -rel;
  q.bucket = q.boom - q.arm - theta_w;
  if (auto why = limit_violation(s, q)) {
    std::snprintf(buf, sizeof buf, "bucket tip (%.2f, %.2f, %.2f) at %.2f rad: ", tip.x, tip.y,
                  tip.z, theta_w);
    return {std::nullopt, buf + *why};
  }
  return {q, ""};
}

std::optional<std::string> limit_violation(const ExcavatorSpec& s, const hal::JointTargets& q) {
  struct Check {
    const char* name;
    const AxisLimits& limits;
    double value;
  };
  for (const Check& c :
       {Check{"boom_joint", s.boom_joint, q.boom}, Check{"arm_joint", s.arm_joint, q.arm},
        Check{"bucket_joint", s.bucket_joint, q.bucket}}) {
    if (within(c.limits, c.value)) continue;
    const bool above = c.value > c.limits.upper;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s %.3f %s its %s limit %.3f", c.name, c.value,
                  above ? "above" : "below", above ? "upper" : "lower",
                  above ? c.limits.upper : c.limits.lower);
    return std::string(buf);
  }
  return std::nullopt;
}

}  // namespace tandem::twin
