#include "site/site.hpp"

#include <gtest/gtest.h>

#include "site/site_loader.hpp"

namespace tandem::site {
namespace {

Site paper_site() {
  SiteLoadResult r = load_site_file("assets/sites/paper_site.json");
  EXPECT_TRUE(r.site);
  return r.site.value_or(Site{});
}

TEST(Glob, StarMatchesAnyRun) {
  EXPECT_TRUE(glob_match("SENSING_*", "SENSING_LOADED_FLG"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("A*B*C", "AxxBxxC"));
  EXPECT_TRUE(glob_match("*_FLG", "X_FLG"));
  EXPECT_FALSE(glob_match("SENSING_*", "SENSIN_X"));
  EXPECT_FALSE(glob_match("A*B", "AxxBx"));
  EXPECT_FALSE(glob_match("", "A"));
}

TEST(WritePermissions, MachinesWriteOwnFlagsAndOnlySensingWritesDefaults) {
  const Site s = paper_site();
  EXPECT_FALSE(s.write_refusal("excavator", "EXCAVATOR_INITIAL_POSE_FLG", true));
  EXPECT_FALSE(s.write_refusal("excavator", "ZX200_INITIAL_POSE_FLG", true));
  EXPECT_FALSE(s.write_refusal("dump_truck", "DUMPTRUCK_AT_LOADING_SITE_FLG", true));
  EXPECT_FALSE(s.write_refusal("sensing", "SENSING_LOADED_FLG", true));
  // Another machine's flag: only the start-of-tree reset to false.
  EXPECT_FALSE(s.write_refusal("excavator", "MST110CR_ARRIVAL_FLG", false));
  const auto refused = s.write_refusal("excavator", "MST110CR_ARRIVAL_FLG", true);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->find("not the value true"), std::string::npos) << *refused;
  // Default flags: owner only, even though the reset rule matches every name.
  const auto sensing = s.write_refusal("excavator", "SENSING_LOADED_FLG", false);
  ASSERT_TRUE(sensing);
  EXPECT_NE(sensing->find("owned by 'sensing'"), std::string::npos) << *sensing;
  EXPECT_TRUE(s.write_refusal("nobody", "X_FLG", true));
  EXPECT_FALSE(s.write_refusal("operator", "ANYTHING", std::string("x")));
}

TEST(Places, FoundByNameOrSynonym) {
  const Site s = paper_site();
  EXPECT_EQ(s.find_place_by_word("Dump site")->name, "dumping_site");
  EXPECT_EQ(s.find_place_by_word("unloading area")->name, "dumping_site");
  EXPECT_EQ(s.find_place_by_word("loading point")->name, "loading_site");
  EXPECT_EQ(s.find_place_by_word("soil pile")->name, "mound");
  EXPECT_EQ(s.find_place_by_word("loading_site")->name, "loading_site");
  EXPECT_EQ(s.find_place_by_word("the moon"), nullptr);
}

TEST(Places, QualifiedRoleWinsWhereThePerformerStands) {
  const Site s = paper_site();
  const Place* temp = s.find_place("temporary_site");
  ASSERT_NE(temp, nullptr);
  EXPECT_EQ(temp->record_for("release", "excavation_point_1"), "target_release_pose_temporary");
  EXPECT_EQ(temp->record_for("release", "excavation_point_2"),
            "target_release_pose_temporary_from_point_2");
  EXPECT_EQ(temp->record_for("level", "excavation_point_1"), "");
}

TEST(Paths, LookUpByMachineAndEnds) {
  const Site s = paper_site();
  const Path* p = s.find_path("dump_truck", "parking", "loading_site");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->record, "LOAD_PATH");
  EXPECT_EQ(s.find_path("dump_truck", "loading_site", "parking")->record, "PARK_PATH");
  EXPECT_EQ(s.find_path("excavator", "parking", "loading_site"), nullptr);
}

TEST(Polygon, EvenOddInside) {
  const std::vector<Point2> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(point_in_polygon(square, {1, 1}));
  EXPECT_FALSE(point_in_polygon(square, {3, 1}));
  const std::vector<Point2> l_shape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_FALSE(point_in_polygon(l_shape, {1.5, 1.5}));
  EXPECT_TRUE(point_in_polygon(l_shape, {0.5, 1.5}));
}

}  // namespace
}  // namespace tandem::site
