// Crawlers on the ground they drive over: checked against closed forms on a ramp, a
// step, a cross slope, and, in the twin, a heap a truck dumped.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "terrain/heightfield.hpp"
#include "tests/twin/twin_harness.hpp"
#include "twin/ground_contact.hpp"
#include "twin/machine_spec.hpp"

namespace tandem::twin {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = M_PI / 180;

// A heightfield shaped by a function, as the only soil there is.
class Ground final : public SoilContext {
 public:
  explicit Ground(const std::function<double(double, double)>& shape)
      : field_(-20, -20, 400, 400, 0.1) {
    for (int j = 0; j < field_.ny(); ++j) {
      for (int i = 0; i < field_.nx(); ++i)
        field_.set_height(i, j, shape(field_.cell_x(i), field_.cell_y(j)));
    }
  }
  double ground_height(double x, double y) const override { return field_.height_at(x, y); }
  double cut(const Vec3&, const Vec3&, double, double) override { return 0; }
  void drop(const Vec3&, double) override {}
  std::string off_site(double, double) const override { return ""; }

 private:
  terrain::Heightfield field_;
};

// The MST-110CR's tracks, from its machine file, on the ground.
TrackLimits carrier_tracks() {
  TrackLimits l = load_carrier("assets/machines/mst110cr.urdf").tracks;
  l.on_ground = true;
  return l;
}

// Drives from (x0, 0) east to (x1, 0); calls `each` after every step. Returns the
// reason the tracks stopped, or empty when they arrived.
std::string drive_east(const Ground& g, double x0, double x1,
                       const std::function<void(const TrackState&)>& each) {
  const TrackLimits l = carrier_tracks();
  TrackState s{x0, 0, 0, 0, 0};
  settle(s, g, l);
  TrackGoal goal{{{x0, 0, 0, 0, 0, 0, 1}, {x1, 0, 0, 0, 0, 0, 1}}, 0, false};
  std::mt19937_64 rng(1);
  std::string blocked;
  for (int k = 0; k < 20000; ++k) {
    const bool done = drive_on_ground(s, goal, l, g, 0.01, 0, rng, blocked);
    each(s);
    if (done) return "";
    if (!blocked.empty()) return blocked;
  }
  return "did not arrive";
}

// The x of "at (x, y)" in a blocked reason.
double where(const std::string& reason) {
  const std::size_t at = reason.find("at (");
  return at == std::string::npos ? NAN : std::stod(reason.substr(at + 4));
}

TEST(GroundContact, ABaseOnARampTakesItsSlope) {
  // 10% up toward +x everywhere: pitch atan(0.1) heading east, roll -atan(0.1) heading
  // north (the left side, to the west, is lower).
  const Ground ramp([](double x, double) { return 0.1 * x; });
  const TrackLimits l = carrier_tracks();
  const BaseRest east = rest_on_ground(ramp, l, 3, 2, 0);
  EXPECT_NEAR(east.pitch, std::atan(0.1), 0.5 * kDeg);
  EXPECT_NEAR(east.roll, 0, 1e-9);
  EXPECT_NEAR(east.z, 0.3, 0.06);  // the ramp's height under the centre, cells 0.1 m wide
  const BaseRest north = rest_on_ground(ramp, l, 3, 2, M_PI / 2);
  EXPECT_NEAR(north.pitch, 0, 1e-9);
  EXPECT_NEAR(north.roll, -std::atan(0.1), 0.5 * kDeg);
}

TEST(GroundContact, ATruckClimbsATenPercentRampTiltedByItsSlope) {
  // Flat to x = 0, then 10% up.
  const Ground ramp([](double x, double) { return x > 0 ? 0.1 * x : 0.0; });
  double on_ramp_pitch_error = 0, highest = 0;
  int on_ramp = 0;
  const std::string stopped = drive_east(ramp, -8, 12, [&](const TrackState& s) {
    highest = std::max(highest, s.z);
    if (s.x > 3) {  // the whole footprint (4.1 m) on the ramp
      ++on_ramp;
      on_ramp_pitch_error = std::max(on_ramp_pitch_error, std::abs(s.pitch - std::atan(0.1)));
    }
  });
  EXPECT_EQ(stopped, "");
  EXPECT_GT(on_ramp, 100);
  EXPECT_LT(on_ramp_pitch_error, 0.5 * kDeg);
  EXPECT_NEAR(highest, 1.2, 0.1);  // 10% of the 12 m climbed
}

TEST(GroundContact, ATruckStopsAtAStepOverItsLimitAndSaysWhere) {
  const Ground step([](double x, double) { return x > 5 ? 0.6 : 0.0; });
  double front = 0;
  const std::string stopped =
      drive_east(step, -5, 12, [&](const TrackState& s) { front = s.x + 4.1 / 2; });
  EXPECT_THAT(stopped, HasSubstr("blocked by a 0.60 m step up at ("));
  EXPECT_NEAR(where(stopped), 5.0, 0.15);
  EXPECT_THAT(stopped, HasSubstr("(limit 0.30 m)"));
  EXPECT_GT(front, 4.7);   // it drove up to the step
  EXPECT_LT(front, 5.05);  // and no further
}

TEST(GroundContact, AStepUnderTheLimitIsTaken) {
  const Ground kerb([](double x, double) { return x > 5 ? 0.2 : 0.0; });
  double last_z = 0;
  EXPECT_EQ(drive_east(kerb, -5, 12, [&](const TrackState& s) { last_z = s.z; }), "");
  EXPECT_NEAR(last_z, 0.2, 1e-9);
}

TEST(GroundContact, ASlopeOverTheLimitBlocksDownAsWellAsUp) {
  const Ground up([](double x, double) { return x > 5 ? 0.8 * (x - 5) : 0.0; });
  const std::string climbing = drive_east(up, -5, 12, [](const TrackState&) {});
  EXPECT_THAT(climbing, HasSubstr("slope up at ("));
  EXPECT_THAT(climbing, HasSubstr("(limit 58%)"));
  EXPECT_NEAR(where(climbing), 4.7, 0.1);  // judged over the metre ahead
  const Ground down([](double x, double) { return x > 5 ? -0.8 * (x - 5) : 0.0; });
  const std::string descending = drive_east(down, -5, 12, [](const TrackState&) {});
  EXPECT_THAT(descending, HasSubstr("slope down at ("));
  EXPECT_NEAR(where(descending), 4.7, 0.1);
}

TEST(GroundContact, AHeapATruckDumpedBlocksTheTruckThatDrivesIntoIt) {
  TwinOptions on_ground;
  on_ground.ground_contact = true;
  harness::TwinRun run("assets/sites/paper_site.json", on_ground);
  World& w = run.world();
  run.full_cycle();  // loads one bucket, hauls it, tips it at the dumping site
  const TrackState& at = w.state().carriers.at(0).tracks;
  // The heap lies behind the bed; drive straight back over it.
  const double back_x = at.x - 6 * std::cos(at.yaw), back_y = at.y - 6 * std::sin(at.yaw);
  const hal::CommandStatus s =
      run.run("mst110cr_2",
              hal::FollowWaypoints{{{at.x, at.y, 0, 0, 0, 0, 1}, {back_x, back_y, 0, 0, 0, 0, 1}}});
  EXPECT_EQ(s.state, hal::CommandState::kFailed);
  EXPECT_THAT(s.reason, HasSubstr("blocked by"));
  ASSERT_FALSE(w.events().empty());
  EXPECT_EQ(w.events().back().kind, "blocked");
  EXPECT_EQ(w.events().back().part_a, "dump_truck");
}

}  // namespace
}  // namespace tandem::twin
