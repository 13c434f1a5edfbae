// Soil has weight: a carrier's top speed falls from its empty to its loaded speed
// (mst110cr.urdf: 2.2 and 1.8 m/s) as its bed's weight nears its payload, checked
// against the closed-form time of a straight drive under the tracks' limits.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "twin/machine_spec.hpp"
#include "twin/world.hpp"
#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

// Straight east from the truck's parking spot (-18, -6.5) to (0.5, -6.5): 18.5 m.
site::Waypoints straight_east() {
  site::Waypoints w;
  for (double x : {-18.0, -8.0, 0.5}) {
    w.x.push_back(x);
    w.y.push_back(-6.5);
    w.z.push_back(0);
    w.qx.push_back(0);
    w.qy.push_back(0);
    w.qz.push_back(0);
    w.qw.push_back(1);
  }
  return w;
}

// Accelerating at a to v, cruising, braking at a: d / v + v / a (when d > v^2 / a).
double trapezoid_s(double d, double v, double a) { return d / v + v / a; }

struct Drive {
  double seconds = 0;
  double bed_m3 = 0;  ///< what the bed took of the soil offered
};

Drive drive_with(double offered_m3) {
  TwinOptions options;
  options.track_slip = 0;  // the closed form has no slip to correct
  TwinRun run("assets/sites/paper_site.json", options);
  const double spilled = offered_m3 > 0 ? run.world().load_bed("dump_truck", offered_m3) : 0;
  const double start = run.world().time();
  run.expect_ok(run.run("mst110cr_2", path_command(straight_east())));
  return {run.world().time() - start, offered_m3 - spilled};
}

TEST(SoilMass, ACarrierDrivesAtTheSpeedItsLoadAllows) {
  constexpr double kDensity = 1.8, kPayloadT = 11.0, kAcceleration = 0.5, kDistance = 18.5;
  const auto top_speed = [&](double bed_m3) {
    return 2.2 - 0.4 * std::min(1.0, bed_m3 * kDensity / kPayloadT);
  };
  const double payload_m3 = kPayloadT / kDensity;  // 6.11 m3 weighs the payload
  const Drive empty = drive_with(0), half = drive_with(payload_m3 / 2),
              full = drive_with(payload_m3);
  EXPECT_GT(full.bed_m3, 0.9 * payload_m3) << "the heap over the middle holds most of it";
  // Within 0.3 s of the closed form: the controller's last centimetres and its check
  // of the final heading are not in it.
  for (const Drive& d : {empty, half, full}) {
    EXPECT_NEAR(d.seconds, trapezoid_s(kDistance, top_speed(d.bed_m3), kAcceleration), 0.3)
        << d.bed_m3 << " m3 aboard";
  }
  EXPECT_LT(empty.seconds, half.seconds);
  EXPECT_LT(half.seconds, full.seconds);
}

double highest(const terrain::Heightfield& h) {
  double top = 0;
  for (int j = 0; j < h.ny(); ++j) {
    for (int i = 0; i < h.nx(); ++i) top = std::max(top, h.height(i, j));
  }
  return top;
}

// Leveling over a bed moves the bed's soil: the edge strikes the heap down to its
// stroke's height, and what it cuts stays in the bed or the bucket, none lost.
TEST(SoilMass, LevelingOverABedStrikesItsHeap) {
  TwinRun run;
  World& w = run.world();
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  run.expect_ok(run.run("mst110cr_2", run.path("mst110cr_2", "LOAD_PATH")));
  run.expect_ok(run.run("mst110cr_2", run.swing("mst110cr_2", "SWING_ANGLE_LOADING")));
  EXPECT_LT(w.load_bed("dump_truck", 5.5), 0.3);
  const double total = w.soil().total();
  const terrain::Bed& bed = w.state().carriers.at(0).bed;
  const double before = highest(bed.surface()), in_bed = bed.volume();
  // The stroke's edge runs 0.3 m over the rim: 0.85 m wall + 0.3 m above the floor.
  ASSERT_GT(before, 1.2) << "the heap must stand above the stroke for the test to mean anything";
  run.expect_ok(run.run("zx200", run.excavate("target_level_bed_pose")));
  const double after = highest(w.state().carriers.at(0).bed.surface());
  EXPECT_LT(after, before - 0.05) << "the heap's top was not struck";
  EXPECT_LT(w.state().carriers.at(0).bed.volume(), in_bed) << "no soil moved";
  EXPECT_NEAR(w.soil().total(), total, 1e-9 * total);
}

TEST(SoilMass, ALoadedSpeedAboveTheEmptyOneIsAModelError) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tandem_soil_mass";
  std::filesystem::create_directories(dir);
  std::ifstream in("assets/machines/mst110cr.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "loaded_max_speed=\"1.8\"";
  ASSERT_NE(urdf.find(from), std::string::npos);
  urdf.replace(urdf.find(from), from.size(), "loaded_max_speed=\"2.5\"");
  std::ofstream(dir / "fast.urdf") << urdf;
  try {
    (void)load_carrier(dir / "fast.urdf");
    FAIL() << "a loaded speed above the empty one loaded";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("loaded_max_speed is above max_speed"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("fast.urdf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tandem::twin
