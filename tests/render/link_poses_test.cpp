// The renderer's chain against the twin's own kinematics: where the URDF chain puts the
// bucket tip is where the twin's closed-form planar kinematics put it.

#include "render/link_poses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "twin/excavator_kinematics.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::render {
namespace {

TEST(LinkPoses, TheBucketTipIsWhereTheTwinsKinematicsPutIt) {
  const twin::ExcavatorSpec spec = twin::load_excavator("assets/machines/zx200.urdf");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  for (int k = 0; k < 50; ++k) {
    hal::JointTargets q{angle(rng) * 2, angle(rng) * 0.5, angle(rng), angle(rng)};
    // On tilted ground as well: the base resting on a slope.
    const twin::Base base{angle(rng) * 10, angle(rng) * 10,  angle(rng),
                          angle(rng) * 2,  angle(rng) * 0.2, angle(rng) * 0.2};
    const auto frames = link_poses(spec.chain, base.x, base.y, base.z, base.yaw,
                                   {{"swing_joint", q.swing},
                                    {"boom_joint", q.boom},
                                    {"arm_joint", q.arm},
                                    {"bucket_joint", q.bucket}},
                                   base.pitch, base.roll);
    ASSERT_TRUE(frames.count("bucket_tip"));
    const Vec3d tip = apply(frames.at("bucket_tip"), {0, 0, 0});
    const twin::Vec3 expected = twin::to_site(base, q.swing, twin::bucket_tip(spec, q));
    EXPECT_NEAR(tip.x, expected.x, 1e-9) << k;
    EXPECT_NEAR(tip.y, expected.y, 1e-9) << k;
    EXPECT_NEAR(tip.z, expected.z, 1e-9) << k;
  }
}

TEST(LinkPoses, AFixedJointCarriesItsChildWithoutTurningIt) {
  const twin::ExcavatorSpec spec = twin::load_excavator("assets/machines/zx200.urdf");
  const auto a = link_poses(spec.chain, 0, 0, 0, 0, {{"swing_joint", 0}});
  const auto b = link_poses(spec.chain, 0, 0, 0, 0, {{"swing_joint", M_PI / 2}});
  // The cab rides on the upper body: a quarter swing takes it a quarter turn round z.
  const Vec3d ca = apply(a.at("cab"), {0, 0, 0}), cb = apply(b.at("cab"), {0, 0, 0});
  EXPECT_NEAR(cb.x, -ca.y, 1e-12);
  EXPECT_NEAR(cb.y, ca.x, 1e-12);
  EXPECT_NEAR(cb.z, ca.z, 1e-12);
}

}  // namespace
}  // namespace tandem::render
