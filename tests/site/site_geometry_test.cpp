// The site files must be physically plausible for the machines: joint poses put the
// bucket where their names say, digging targets lie within a ZX200's reach. The
// planar kinematics here follow the "conventions" the site files state.

#include <cmath>

#include <gtest/gtest.h>

#include "site/site_loader.hpp"

namespace tandem::site {
namespace {

// ZX200 class (site "conventions"): boom foot 0.15 m ahead of the swing axis, 2.0 m up.
constexpr double kFootRadius = 0.15, kFootHeight = 2.0;
constexpr double kBoom = 5.65, kArm = 2.89, kBucket = 1.56;
// Hitachi's ZX200 brochure: maximum digging reach about 9.9 m at ground level.
constexpr double kMaxReach = 9.9;

struct Planar {
  double radius;  // from the swing axis
  double height;
};

Planar arm_end(const JointPose& p) {
  const double arm = p.boom_joint - p.arm_joint;
  return {kFootRadius + kBoom * std::cos(p.boom_joint) + kArm * std::cos(arm),
          kFootHeight + kBoom * std::sin(p.boom_joint) + kArm * std::sin(arm)};
}

Planar bucket_tip(const JointPose& p) {
  const Planar pin = arm_end(p);
  const double bucket = p.boom_joint - p.arm_joint - p.bucket_joint;
  return {pin.radius + kBucket * std::cos(bucket), pin.height + kBucket * std::sin(bucket)};
}

const JointPose& joint_pose(const Site& s, const char* name) {
  const Record* r = s.find_record("zx200", name);
  EXPECT_NE(r, nullptr) << name;
  return std::get<JointPose>(r->value);
}

class SiteGeometry : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    SiteLoadResult r = load_site_file(GetParam());
    ASSERT_TRUE(r.site);
    site_ = *r.site;
  }
  Site site_;
};

TEST_P(SiteGeometry, ReleasePoseHoldsTheBucketOverTheTruckBed) {
  const JointPose& p = joint_pose(site_, "target_release_pose");
  const Planar pin = arm_end(p);
  const Machine* ex = site_.find_machine("excavator");
  const Point2 over{ex->initial_pose.x + pin.radius * std::cos(p.swing_joint),
                    ex->initial_pose.y + pin.radius * std::sin(p.swing_joint)};
  EXPECT_TRUE(point_in_polygon(site_.find_place("loading_site")->zone, over))
      << over.x << ", " << over.y;
  // An MST110CR bed top is about 2.5 m up; the pin must clear it with the bucket hanging.
  EXPECT_GT(pin.height, 2.5 + kBucket * 0.5);
}

TEST_P(SiteGeometry, HoldPosesKeepTheBucketCurledAndRaised) {
  for (const char* name :
       {"hold_soil_while_elevating_pose", "hold_soil_while_turning_pose", "target_release_pose"}) {
    const JointPose& p = joint_pose(site_, name);
    const double bucket = p.boom_joint - p.arm_joint - p.bucket_joint;
    EXPECT_GT(bucket, 0.0) << name << ": a bucket holding soil points up from the pin";
    EXPECT_GT(bucket_tip(p).height, 3.0) << name;
  }
  // Opening the bucket at the release pose turns it past straight down.
  const JointPose& release = joint_pose(site_, "target_release_pose");
  const double open =
      std::get<TargetAngle>(site_.find_record("zx200", "release_angle")->value).target_angle;
  EXPECT_LT(release.boom_joint - release.arm_joint - open, -M_PI / 2);
}

TEST_P(SiteGeometry, DiggingTargetsAreWithinReachOfWhereTheExcavatorStands) {
  for (const Place& place : site_.places) {
    const std::string record = place.record_for("excavate", place.name);
    if (record.empty()) continue;
    const auto& target = std::get<PositionWithAngle>(site_.find_record("zx200", record)->value);
    // The nearest excavation point is where the machine stands to dig it.
    double nearest = 1e9;
    for (const Place& stand : site_.places) {
      if (stand.kind != PlaceKind::kExcavationPoint) continue;
      nearest = std::min(nearest, std::hypot(target.x - stand.pose.x, target.y - stand.pose.y));
    }
    EXPECT_LT(nearest, kMaxReach) << place.name;
    EXPECT_GT(nearest, 3.0) << place.name << ": too close to dig without hitting the tracks";
  }
}

INSTANTIATE_TEST_SUITE_P(RealSites, SiteGeometry,
                         ::testing::Values("assets/sites/paper_site.json",
                                           "assets/sites/two_trucks.json"));

}  // namespace
}  // namespace tandem::site
