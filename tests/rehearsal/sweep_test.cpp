// A sweep's runs: varied within the site's bounds, the same for the same seed, and a
// plan that is unsafe under any timing fails in every run for the same reason.

#include "rehearsal/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "site/site_loader.hpp"
#include "tests/rehearsal/sensed_arrival_plan.hpp"

namespace tandem::rehearsal {
namespace {

using ::testing::HasSubstr;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

TEST(Sweep, RunsVaryWithinTheSitesBoundsAndTheSameSeedGivesTheSameRun) {
  const site::Site& site = paper_site();
  const RehearsalOptions a = vary(site, {}, 7), again = vary(site, {}, 7), b = vary(site, {}, 8);
  EXPECT_EQ(a.seed, 7u);
  EXPECT_EQ(variation_json(a), variation_json(again));
  EXPECT_NE(variation_json(a), variation_json(b));
  for (const site::DefaultFlag& f : site.default_flags) {
    if (!f.rule) continue;
    const RuleTiming& t = a.sensing_timing.at(f.name);
    EXPECT_GE(t.latency_s, f.rule->latency_bounds_s[0]) << f.name;
    EXPECT_LE(t.latency_s, f.rule->latency_bounds_s[1]) << f.name;
    EXPECT_GE(t.phase_s, 0) << f.name;
    EXPECT_LT(t.phase_s, 1.0 / f.rule->rate_hz) << f.name;
  }
  // Over many seeds the draws fill their ranges, not one corner of them.
  double lowest = 1e9, highest = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    for (const auto& [id, k] : vary(site, {}, seed).speed_scale) {
      EXPECT_GE(k, 1 - kSpeedVariation);
      EXPECT_LE(k, 1 + kSpeedVariation);
      lowest = std::min(lowest, k);
      highest = std::max(highest, k);
    }
  }
  EXPECT_LT(lowest, 0.92);
  EXPECT_GT(highest, 1.08);
}

TEST(Sweep, AFailureKindHasNoTimesOrAmounts) {
  RehearsalResult r;
  r.outcome = "deadlock: nothing moved for 120 s; excavator waits at T/Sequence";
  r.violations.push_back({10.8, "truck_moved_near_working_excavator", "at 10.8 s", {"dump_truck"}});
  r.events.push_back({36.65, "collision", "excavator/bucket", "dump_truck/cab", "0.02 m deep"});
  r.events.push_back({40.0, "spill", "dump_truck/vessel", "", "0.1 m3"});
  const std::string kind = failure_kind(r);
  EXPECT_EQ(kind,
            "deadlock: nothing moved for # s; excavator waits at T/Sequence; collision "
            "excavator/bucket dump_truck/cab; violation truck_moved_near_working_excavator");
  r.success = true;
  EXPECT_EQ(failure_kind(r), "");
}

// Gated on SENSING_ARRIVAL_FLG alone, the ros2-tms trees drive the truck near the
// working excavator whatever the timing: every varied run fails the same way.
TEST(Sweep, AnUnsafePlanFailsInEveryVariedRun) {
  const std::vector<TreeSource> sources = test_plans::sensed_arrival_trees(paper_site());
  for (std::uint64_t seed : {11u, 12u}) {
    const RehearsalResult r = rehearse(paper_site(), sources, vary(paper_site(), {}, seed));
    EXPECT_FALSE(r.success) << seed;
    EXPECT_THAT(failure_kind(r), HasSubstr("violation truck_moved_near_working_excavator")) << seed;
  }
}

}  // namespace
}  // namespace tandem::rehearsal
