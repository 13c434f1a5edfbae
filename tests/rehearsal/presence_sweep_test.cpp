// A dump truck in the loading zone as sensing tells it, over poses no fixture holds:
// the truck anywhere around the zone, at any heading, scanned by the site's LiDARs at
// several noise and dropout levels. The twin knows where the truck stands.

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "rehearsal/sensing_loop.hpp"
#include "sensing/flag_rules.hpp"
#include "site/site_loader.hpp"
#include "twin/lidar.hpp"
#include "twin/ray_caster.hpp"
#include "twin/record_commands.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {
namespace {

template <typename T>
const T& rec(const site::Site& s, const char* model, const char* name) {
  return std::get<T>(s.find_record(model, name)->value);
}

TEST(Presence, ATruckIsInTheZoneWhenItsCentreIsForAllButOneInAHundred) {
  const site::Site site = *site::load_site_file("assets/sites/paper_site.json").site;
  const site::Place& zone = *site.find_place("loading_site");
  twin::World world(site, {});
  hal::Machine& ex = world.machine("zx200");
  const hal::CommandId id =
      ex.send({twin::pose_command(rec<site::JointPose>(site, "zx200", "initial_pose")), false});
  while (ex.status(id).state == hal::CommandState::kRunning) world.step();
  const twin::WorldState base = world.snapshot();
  std::mt19937_64 rng(2030);
  std::uniform_real_distribution<double> xs(-9, 10), ys(-11, -2), yaws(-M_PI, M_PI);
  const double noises[] = {0.01, 0.05};
  const double dropouts[] = {0.01, 0.4};
  int scenes = 0, right = 0, near_edge = 0;
  for (int k = 0; k < 200; ++k) {
    twin::WorldState s = base;
    twin::TrackState& t = s.carriers.at(0).tracks;
    t.x = xs(rng), t.y = ys(rng), t.yaw = yaws(rng);
    world.restore(s);
    const hal::MachineState st = world.machine("mst110cr_2").state();
    const bool inside = site::point_in_polygon(zone.zone, {st.x, st.y});
    sensing::Cloud cloud;
    const twin::RayCaster caster(world.scene_view());
    for (site::LidarSpec l : site.sensors) {
      l.noise_m = noises[k % 2];
      l.dropout = dropouts[(k / 2) % 2];
      add_scan(cloud, twin::scan(world, caster, l, rng));
    }
    sensing::FlagEvaluator evaluator(site);
    const std::optional<sensing::FlagReading> r =
        evaluator.evaluate_flag("SENSING_ARRIVAL_FLG", cloud);
    ASSERT_TRUE(r);
    // Within 0.5 m of the zone's edge either answer can stand: a centroid of returns
    // is not the machine's reference point.
    double edge = 1e9;
    for (std::size_t a = 0; a < zone.zone.size(); ++a) {
      const site::Point2 p = zone.zone[a], q = zone.zone[(a + 1) % zone.zone.size()];
      const double dx = q.x - p.x, dy = q.y - p.y;
      const double u =
          std::clamp(((st.x - p.x) * dx + (st.y - p.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      edge = std::min(edge, std::hypot(st.x - (p.x + u * dx), st.y - (p.y + u * dy)));
    }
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
