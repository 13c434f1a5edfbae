// Where an excavator can work from, against distances worked out by hand.

#include "site/reach.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "site/site_loader.hpp"

namespace tandem::site {
namespace {

using ::testing::HasSubstr;

const Site& paper_site() {
  static const Site s = *load_site_file("assets/sites/paper_site.json").site;
  return s;
}

TEST(Reach, DistanceToAPolygonIsZeroInsideAndToTheNearestEdgeOrCorner) {
  const std::vector<Point2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(distance_to_polygon(square, {1, 1}), 0);
  EXPECT_DOUBLE_EQ(distance_to_polygon(square, {1, 5}), 3);       // above the top edge
  EXPECT_DOUBLE_EQ(distance_to_polygon(square, {5, 6}), 5);       // 3-4-5 from the corner
  EXPECT_DOUBLE_EQ(distance_to_polygon(square, {-0.5, 1}), 0.5);  // left of the left edge
  EXPECT_TRUE(std::isinf(distance_to_polygon({}, {0, 0})));
}

TEST(Reach, ARecordedDigPointIsMeasuredFromWhereTheExcavatorStands) {
  const Site& s = paper_site();
  const Machine& ex = *s.find_machine("excavator");
  const Place& one = *s.find_place("excavation_point_1");
  const Place& two = *s.find_place("excavation_point_2");
  // target_excavate_pose_point_2 is (6.5, 14): 6.5 m from point 2, hypot(6.5, 14) from point 1.
  EXPECT_FALSE(out_of_reach(s, ex, two, two, "excavate"));
  const auto far = out_of_reach(s, ex, one, two, "excavate");
  ASSERT_TRUE(far);
  EXPECT_EQ(*far,
            "excavator cannot excavate at excavation_point_2 from excavation_point_1: the point "
            "of target_excavate_pose_point_2 is 15.4 m from excavation_point_1, beyond its "
            "reach of 8.9 m");
  // The mound's dig point (8.6, 0) is within reach of point 1, not of point 2.
  EXPECT_FALSE(out_of_reach(s, ex, one, *s.find_place("mound"), "excavate"));
  EXPECT_TRUE(out_of_reach(s, ex, two, *s.find_place("mound"), "excavate"));
}

TEST(Reach, APlaceWithoutAPositionRecordIsMeasuredToItsZone) {
  const Site& s = paper_site();
  const Machine& ex = *s.find_machine("excavator");
  const Place& one = *s.find_place("excavation_point_1");
  // The loading zone's near edge is 4.2 m south of point 1; the dumping site is far.
  EXPECT_FALSE(out_of_reach(s, ex, one, *s.find_place("loading_site"), "release"));
  const auto far = out_of_reach(s, ex, one, *s.find_place("dumping_site"), "release");
  ASSERT_TRUE(far);
  EXPECT_THAT(*far, HasSubstr("the nearest point of its zone is 25.6 m"));
}

TEST(Reach, WithoutAStatedReachNothingIsRefused) {
  Site s = paper_site();
  Machine ex = *s.find_machine("excavator");
  ex.reach_m.reset();
  EXPECT_FALSE(out_of_reach(s, ex, *s.find_place("excavation_point_1"),
                            *s.find_place("dumping_site"), "release"));
}

}  // namespace
}  // namespace tandem::site
