// A dump truck in the loading zone as sensing tells it, over poses no fixture holds:
// the truck anywhere around the zone, at any heading, scanned by the site's LiDARs at
// several noise and dropout levels. The twin knows where the truck stands.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "noisy_scans.hpp"
#include "tests/twin/twin_harness.hpp"

namespace tandem::rehearsal {
namespace {

// How far `p` lies from the nearest edge of `zone`.
double distance_to_edge(const std::vector<site::Point2>& zone, site::Point2 p) {
  double out = 1e18;
  for (std::size_t a = 0; a < zone.size(); ++a) {
    const site::Point2 s = zone[a], e = zone[(a + 1) % zone.size()];
    const double dx = e.x - s.x, dy = e.y - s.y;
    const double u =
        std::clamp(((p.x - s.x) * dx + (p.y - s.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    out = std::min(out, std::hypot(p.x - (s.x + u * dx), p.y - (s.y + u * dy)));
  }
  return out;
}

TEST(Presence, ATruckIsInTheZoneWhenItsCentreIsForAllButOneInAHundred) {
  twin::harness::TwinRun twin;
  const site::Site& site = twin.site();
  const site::Place& zone = *site.find_place("loading_site");
  twin::World& world = twin.world();
  twin.expect_ok(twin.run("zx200", twin.pose("initial_pose")));
  const twin::WorldState base = world.snapshot();
  std::mt19937_64 rng(2030);
  std::uniform_real_distribution<double> xs(-9, 10), ys(-11, -2), yaws(-M_PI, M_PI);
  const std::vector<double> noises = {0.01, 0.05}, dropouts = {0.01, 0.4};
  int scenes = 0, right = 0, near_edge = 0;
  for (int k = 0; k < 200; ++k) {
    twin::WorldState s = base;
    twin::TrackState& t = s.carriers.at(0).tracks;
    t.x = xs(rng), t.y = ys(rng), t.yaw = yaws(rng);
    world.restore(s);
    const hal::MachineState st = world.machine("mst110cr_2").state();
    const bool inside = site::point_in_polygon(zone.zone, {st.x, st.y});
    const sensing::Cloud cloud =
        sweep::scan_with(site, world, sweep::condition(k, noises, dropouts), rng);
    sensing::FlagEvaluator evaluator(site);
    const std::optional<sensing::FlagReading> r =
        evaluator.evaluate_flag("SENSING_ARRIVAL_FLG", cloud);
    ASSERT_TRUE(r);
    // Within 0.5 m of the zone's edge either answer can stand: the middle of what the
    // sensors see of a truck is not the machine's reference point.
    const double edge = distance_to_edge(zone.zone, {st.x, st.y});
    const bool judged = edge > 0.5;
    near_edge += !judged;
    if (!judged) continue;
    ++scenes;
    right += r->value == inside;
    std::printf("truck at (%.2f, %.2f) yaw %.2f, %s: %s (%s)%s\n", st.x, st.y, t.yaw,
                inside ? "inside" : "outside", r->value ? "present" : "absent", r->detail.c_str(),
                r->value == inside ? "" : "  <-- wrong");
  }
  std::printf("%d of %d right (%d near the edge not judged)\n", right, scenes, near_edge);
  // A truck standing across the zone's edge, its centre 0.5-1 m out and half its body
  // in, is the one still read wrong (2 of 333 in a longer run; 15 with the returns'
  // centroid instead of the footprint's middle).
  EXPECT_GE(right, scenes * 99 / 100);
}

}  // namespace
}  // namespace tandem::rehearsal
