// A dig record with search_m: where its line is dug out, the machine moves over (and
// down a layer) to where the soil stands; without it the same record digs air.

#include <gtest/gtest.h>

#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

// The bucket's fill on each of `digs` digs from the site's mound record, the soil
// carried off to the temporary site each time.
std::vector<double> fills(double search_m, int digs) {
  TwinRun run;
  World& w = run.world();
  hal::Excavate dig = std::get<hal::Excavate>(run.excavate("target_excavate_pose"));
  dig.search_m = search_m;
  std::vector<double> out;
  run.expect_ok(run.run("zx200", run.pose("initial_pose")));
  for (int k = 0; k < digs; ++k) {
    run.expect_ok(run.run("zx200", dig));
    out.push_back(w.machine("zx200").state().bucket_soil_m3);
    run.expect_ok(run.run("zx200", run.pose("hold_soil_while_elevating_pose")));
    run.expect_ok(run.run("zx200", run.pose("target_release_pose_temporary")));
    run.expect_ok(run.run("zx200", run.release()));
  }
  return out;
}

TEST(DigSearch, MovesOverWhereTheLineIsDugOut) {
  constexpr int kDigs = 8;
  const std::vector<double> searching = fills(2.0, kDigs);
  const std::vector<double> fixed = fills(0.0, kDigs);
  // The first dig is the record's own line either way.
  EXPECT_DOUBLE_EQ(searching[0], fixed[0]);
  for (int k = 0; k < kDigs; ++k) EXPECT_GT(searching[k], 0.6) << "dig " << k + 1;
  EXPECT_LT(fixed.back(), 0.3) << "the fixed line is dug out by the last dig";
}

}  // namespace
}  // namespace tandem::twin
