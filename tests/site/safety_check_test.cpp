// The site's state safety rules as one function: the verifier and the rehearsal's
// monitor both call it, so these cases hold for both.

#include "site/safety_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "site/site_loader.hpp"

namespace tandem::site {
namespace {

using ::testing::IsEmpty;

const Site& paper_site() {
  static const Site s = *load_site_file("assets/sites/paper_site.json").site;
  return s;
}

struct Scene {
  MachineSituation excavator, truck;
  explicit Scene(const Site& site) {
    excavator.machine = site.find_machine("excavator");
    truck.machine = site.find_machine("dump_truck");
    excavator.occupies = {site.find_place("excavation_point_1")};
  }
  [[nodiscard]] std::vector<std::string> rules(const Site& site) const {
    std::vector<std::string> out;
    for (const SafetyFinding& f : check_safety(site, {excavator, truck})) out.push_back(f.rule);
    return out;
  }
};

TEST(SafetyCheck, ATruckDrivingInTheLoadingZoneNeedsEveryExcavatorInItsInitialPose) {
  const Site& site = paper_site();
  Scene s(site);
  s.truck.drive = Drive::kEntering;
  s.truck.drive_place = site.find_place("loading_site");
  EXPECT_THAT(s.rules(site), IsEmpty());
  s.excavator.in_initial_pose = false;
  const auto found = check_safety(site, {s.excavator, s.truck});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].rule, "truck_moved_near_working_excavator");
  EXPECT_EQ(found[0].key, "moving:dump_truck");
  EXPECT_EQ(found[0].message,
            "dump_truck enters loading_site while excavator is out of its initial pose");
  // Driving elsewhere is no concern of the rule; nor is it when the site turns it off.
  s.truck.drive_place = site.find_place("dumping_site");
  EXPECT_THAT(s.rules(site), IsEmpty());
  Site relaxed = site;
  relaxed.safety.truck_moves_need_initial_pose = false;
  s.truck.drive_place = relaxed.find_place("loading_site");
  s.truck.machine = relaxed.find_machine("dump_truck");
  s.excavator.machine = relaxed.find_machine("excavator");
  EXPECT_THAT(s.rules(relaxed), IsEmpty());
}

TEST(SafetyCheck, ATruckStoppedShortInTheLoadingZoneWhileTheExcavatorWorks) {
  const Site& site = paper_site();
  Scene s(site);
  s.excavator.in_initial_pose = false;
  s.truck.stopped_short_in = site.find_place("loading_site");
  const auto found = check_safety(site, {s.excavator, s.truck});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].message,
            "dump_truck is stopped in loading_site short of its stop while excavator is out of "
            "its initial pose");
}

TEST(SafetyCheck, TwoMachinesInAnExclusivePlace) {
  const Site& site = paper_site();
  Scene s(site);
  s.truck.occupies = {site.find_place("loading_site")};
  EXPECT_THAT(s.rules(site), IsEmpty());
  s.excavator.occupies.push_back(site.find_place("loading_site"));
  const auto found = check_safety(site, {s.excavator, s.truck});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].rule, "exclusive_place");
  EXPECT_EQ(found[0].message, "excavator and dump_truck are in loading_site at once");
  s.truck.occupies = {site.find_place("dumping_site")};
  EXPECT_THAT(s.rules(site), IsEmpty());
}

}  // namespace
}  // namespace tandem::site
