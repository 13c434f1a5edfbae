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

void base_axes(const Base& b, Vec3 axes[3]) {
  // R = Rz(yaw) Ry(-pitch) Rx(roll): columns are the forward, left and up axes.
  const double cy = std::cos(b.yaw), sy = std::sin(b.yaw);
  const double cp = std::cos(b.pitch), sp = std::sin(b.pitch);
  const double cr = std::cos(b.roll), sr = std::sin(b.roll);
  axes[0] = {cy * cp, sy * cp, sp};
  axes[1] = {-sy * cr - cy * sp * sr, cy * cr - sy * sp * sr, cp * sr};
  axes[2] = {sy * sr - cy * sp * cr, -cy * sr - sy * sp * cr, cp * cr};
}

Vec3 base_to_site(const Base& b, const Vec3& l) {
  Vec3 a[3];
  base_axes(b, a);
  return {b.x + a[0].x * l.x + a[1].x * l.y + a[2].x * l.z,
          b.y + a[0].y * l.x + a[1].y * l.y + a[2].y * l.z,
          b.z + a[0].z * l.x + a[1].z * l.y + a[2].z * l.z};
}

Vec3 site_to_base(const Base& b, const Vec3& p) {
  Vec3 a[3];
  base_axes(b, a);
  const Vec3 d{p.x - b.x, p.y - b.y, p.z - b.z};
  const auto dot = [&](const Vec3& u) { return u.x * d.x + u.y * d.y + u.z * d.z; };
  return {dot(a[0]), dot(a[1]), dot(a[2])};
}

Vec3 to_site(const Base& base, double swing, Planar p) {
  return base_to_site(base, {p.r * std::cos(swing), p.r * std::sin(swing), p.z});
}

IkSolution solve_tip(const ExcavatorSpec& s, const Base& base, Vec3 tip, double theta_w) {
  // In the base frame: the arm plane turns about the base's up axis.
  const Vec3 local = site_to_base(base, tip);
  const double reach = std::hypot(local.x, local.y);
  hal::JointTargets q;
  q.swing = reach > 1e-9 ? std::remainder(std::atan2(local.y, local.x), 2 * M_PI) : 0.0;
  // The arm pin relative to the boom foot, in the arm plane.
  const double pr = reach - s.foot_forward - s.bucket * std::cos(theta_w);
  const double pz = local.z - s.foot_height - s.bucket * std::sin(theta_w);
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
