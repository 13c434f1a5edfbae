// The reach a site states for an excavator (what the verifier checks the places it
// works on against) is reached by the twin's machine: whatever the verifier calls
// within reach, the twin's inverse kinematics can dig at.

#include <filesystem>

#include <gtest/gtest.h>

#include "site/site_loader.hpp"
#include "twin/excavator_kinematics.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {
namespace {

TEST(SiteReach, EveryStatedReachIsReachedAtEachDigRecordsHeightAndAngle) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator("assets/sites")) {
    if (entry.path().extension() != ".json") continue;
    const site::SiteLoadResult loaded = site::load_site_file(entry.path().string());
    ASSERT_TRUE(loaded.site) << entry.path();
    const site::Site& s = *loaded.site;
    for (const site::Machine& m : s.machines) {
      if (m.type != site::MachineType::kExcavator || !m.reach_m) continue;
      const ExcavatorSpec spec = load_excavator(m.urdf);
      for (const site::Place& p : s.places) {
        for (const auto& [role, record] : p.records) {
          if (role.rfind("excavate", 0) != 0) continue;
          const site::Record* r = s.find_record(m.model_name, record);
          ASSERT_NE(r, nullptr) << record;
          const auto& at = std::get<site::PositionWithAngle>(r->value);
          // Straight ahead at the stated reach, at the record's depth and angle.
          const IkSolution ik = solve_tip(spec, {}, {*m.reach_m, 0, at.z}, at.theta_w);
          EXPECT_TRUE(ik.joints) << entry.path() << ": " << m.id << " reach_m " << *m.reach_m
                                 << " for " << record << ": " << ik.why;
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 6);
}

// The bucket a site states (what the verifier and the planner count a pile's buckets
// by) is the twin's machine's heaped bucket.
TEST(SiteReach, EveryStatedBucketIsTheMachinesBucket) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator("assets/sites")) {
    if (entry.path().extension() != ".json") continue;
    const site::SiteLoadResult loaded = site::load_site_file(entry.path().string());
    ASSERT_TRUE(loaded.site) << entry.path();
    for (const site::Machine& m : loaded.site->machines) {
      if (!m.bucket_m3) continue;
      EXPECT_DOUBLE_EQ(*m.bucket_m3, load_excavator(m.urdf).bucket_capacity_m3)
          << entry.path() << ": " << m.id;
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

// A truck's payload the site states (what a bed's buckets are counted by) is the
// twin's carrier's.
TEST(SiteReach, EveryStatedPayloadIsTheCarriersPayload) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator("assets/sites")) {
    if (entry.path().extension() != ".json") continue;
    const site::SiteLoadResult loaded = site::load_site_file(entry.path().string());
    ASSERT_TRUE(loaded.site) << entry.path();
    for (const site::Machine& m : loaded.site->machines) {
      if (!m.payload_t) continue;
      EXPECT_DOUBLE_EQ(*m.payload_t * 1000, load_carrier(m.urdf).payload_kg)
          << entry.path() << ": " << m.id;
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
}

}  // namespace
}  // namespace tandem::twin
