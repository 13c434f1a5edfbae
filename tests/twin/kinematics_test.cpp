// Kinematics and actuation against closed-form answers.

#include <cmath>

#include <gtest/gtest.h>

#include "twin/axis.hpp"
#include "twin/excavator_kinematics.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {
namespace {

const ExcavatorSpec& zx200() {
  static const ExcavatorSpec spec = load_excavator("assets/machines/zx200.urdf");
  return spec;
}

TEST(MachineSpec, ReadsTheZx200GeometryFromItsUrdf) {
  const ExcavatorSpec& s = zx200();
  EXPECT_DOUBLE_EQ(s.boom, 5.65);
  EXPECT_DOUBLE_EQ(s.arm, 2.89);
  EXPECT_DOUBLE_EQ(s.bucket, 1.56);
  EXPECT_DOUBLE_EQ(s.foot_forward, 0.15);
  EXPECT_DOUBLE_EQ(s.foot_height, 2.0);
  EXPECT_DOUBLE_EQ(s.bucket_capacity_m3, 0.8);
  EXPECT_DOUBLE_EQ(s.boom_joint.upper, 1.2);
  EXPECT_GT(s.swing.max_acceleration, 0);
}

TEST(MachineSpec, ReadsTheCarrierBedFromItsUrdf) {
  const CarrierSpec s = load_carrier("assets/machines/mst110cr.urdf");
  EXPECT_NEAR(s.bed_floor_height_m, 1.6, 1e-12);
  EXPECT_NEAR(s.bed_centre_forward_m, -1.0, 1e-12);
  EXPECT_NEAR(s.bed_length_m * s.bed_width_m * s.bed_wall_m, 6.4, 0.1);
  EXPECT_DOUBLE_EQ(s.vessel.upper, 1.047);
  EXPECT_DOUBLE_EQ(s.payload_kg, 11000);
}

TEST(Kinematics, InverseOfForwardIsTheIdentity) {
  const ExcavatorSpec& s = zx200();
  // Level, and resting on a slope (front up 6 degrees, left side down 4).
  for (const Base base : {Base{3, -2, 0, 0.7}, Base{3, -2, 0.4, 0.7, 0.1, -0.07}}) {
    for (double boom : {-0.3, 0.2, 0.7, 1.0}) {
      for (double arm : {0.8, 1.5, 2.3}) {
        for (double bucket : {-1.2, 0.0, 1.0}) {
          const hal::JointTargets q{0.4, boom, arm, bucket};
          if (limit_violation(s, q)) continue;
          const Vec3 tip = to_site(base, q.swing, bucket_tip(s, q));
          const IkSolution ik = solve_tip(s, base, tip, bucket_angle(q));
          ASSERT_TRUE(ik.joints) << ik.why;
          EXPECT_NEAR(ik.joints->swing, q.swing, 1e-9);
          EXPECT_NEAR(ik.joints->boom, q.boom, 1e-9);
          EXPECT_NEAR(ik.joints->arm, q.arm, 1e-9);
          EXPECT_NEAR(ik.joints->bucket, q.bucket, 1e-9);
        }
      }
    }
  }
}

TEST(Kinematics, ATiltedBaseTurnsItsFrameByItsPitchAndRoll) {
  // Front up by p: the forward axis rises by sin p; left side up by r: the left axis by
  // cos p sin r. The frames are orthonormal, and to the base and back is the identity.
  const Base b{1, 2, 0.3, 0.5, 0.1, -0.05};
  Vec3 a[3];
  base_axes(b, a);
  EXPECT_NEAR(a[0].z, std::sin(0.1), 1e-12);
  EXPECT_NEAR(a[1].z, std::cos(0.1) * std::sin(-0.05), 1e-12);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double dot = a[i].x * a[j].x + a[i].y * a[j].y + a[i].z * a[j].z;
      EXPECT_NEAR(dot, i == j ? 1 : 0, 1e-12);
    }
  }
  const Vec3 p{4, -1, 2};
  const Vec3 back = site_to_base(b, base_to_site(b, p));
  EXPECT_NEAR(back.x, p.x, 1e-12);
  EXPECT_NEAR(back.y, p.y, 1e-12);
  EXPECT_NEAR(back.z, p.z, 1e-12);
}

TEST(Kinematics, ReachIsBoomPlusArmPlusBucketStretchedOut) {
  const ExcavatorSpec& s = zx200();
  // Arm and bucket in line with the boom at the arm's lower limit cannot be straight;
  // beyond boom + arm + bucket from the foot nothing solves.
  const double beyond = s.foot_forward + s.boom + s.arm + s.bucket + 0.01;
  const IkSolution far = solve_tip(s, {}, {beyond, 0, s.foot_height}, 0);
  EXPECT_FALSE(far.joints);
  EXPECT_NE(far.why.find("beyond the arm's reach"), std::string::npos) << far.why;
  const IkSolution limit = solve_tip(s, {}, {4, 0, 7.5}, -1.5);
  ASSERT_FALSE(limit.joints);
  EXPECT_NE(limit.why.find("limit"), std::string::npos) << limit.why;
}

TEST(Axis, TrapezoidalMoveTakesTheClosedFormTime) {
  const AxisLimits l{-10, 10, 0.5, 1.0};  // v 0.5, a 1.0
  AxisState a;
  const double dt = 0.001, d = 2.0;
  int steps = 0;
  while (!step_axis(a, l, d, dt) && steps < 100000) ++steps;
  // Accelerate to v (v/a), cruise, brake (v/a): d/v + v/a.
  // The stepped profile brakes on the step it must, never later: within a few steps.
  EXPECT_NEAR(steps * dt, d / l.max_velocity + l.max_velocity / l.max_acceleration, 0.03);
  EXPECT_DOUBLE_EQ(a.position, d);
  // A short move never reaches full speed: 2 sqrt(d/a).
  AxisState b;
  steps = 0;
  while (!step_axis(b, l, 0.1, dt) && steps < 100000) ++steps;
  EXPECT_NEAR(steps * dt, 2 * std::sqrt(0.1 / l.max_acceleration), 0.03);
}

TEST(Axis, ContinuousJointsTurnTheShortWay) {
  EXPECT_NEAR(nearest_equivalent(-3.0, 3.0), -3.0 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(nearest_equivalent(0.5, 0.0), 0.5, 1e-12);
}

}  // namespace
}  // namespace tandem::twin
