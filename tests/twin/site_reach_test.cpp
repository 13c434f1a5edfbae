// What a site states of its machines (what the verifier and the planner count with)
// is what the twin's machines are: whatever the verifier calls within reach, the
// twin's inverse kinematics can dig at; a stated bucket and payload are the URDF's.

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "site/site_loader.hpp"
#include "twin/excavator_kinematics.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {
namespace {

// Every shipped site file, loaded.
std::vector<site::Site> shipped_sites() {
  std::vector<site::Site> out;
  for (const auto& entry : std::filesystem::directory_iterator("assets/sites")) {
    if (entry.path().extension() != ".json") continue;
    site::SiteLoadResult loaded = site::load_site_file(entry.path().string());
    EXPECT_TRUE(loaded.site) << entry.path();
    if (loaded.site) out.push_back(std::move(*loaded.site));
  }
  return out;
}

TEST(SiteReach, EveryStatedReachIsReachedAtEachDigRecordsHeightAndAngle) {
  int checked = 0;
  for (const site::Site& s : shipped_sites()) {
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
          EXPECT_TRUE(ik.joints) << s.source << ": " << m.id << " reach_m " << *m.reach_m << " for "
                                 << record << ": " << ik.why;
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 6);
}

// The bucket a site states (what a pile's buckets are counted by) is the twin's
// machine's heaped bucket; a truck's payload (what a bed's buckets are counted by) is
// the twin's carrier's.
TEST(SiteReach, EveryStatedBucketAndPayloadIsTheMachinesOwn) {
  int buckets = 0, payloads = 0;
  for (const site::Site& s : shipped_sites()) {
    for (const site::Machine& m : s.machines) {
      if (m.bucket_m3) {
        EXPECT_DOUBLE_EQ(*m.bucket_m3, load_excavator(m.urdf).bucket_capacity_m3)
            << s.source << ": " << m.id;
        ++buckets;
      }
      if (m.payload_t) {
        EXPECT_DOUBLE_EQ(*m.payload_t * 1000, load_carrier(m.urdf).payload_kg)
            << s.source << ": " << m.id;
        ++payloads;
      }
    }
  }
  EXPECT_GE(buckets, 3);
  EXPECT_GE(payloads, 6);
}

}  // namespace
}  // namespace tandem::twin
