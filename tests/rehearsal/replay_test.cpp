// The replay a rehearsal keeps for the renderer: sampled at its periods, interpolated
// between samples, the ground rebuilt from its patches, and read back from its JSON
// with every malformed field named.

#include "rehearsal/replay.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rehearsal/replay_recorder.hpp"
#include "site/site_loader.hpp"

namespace tandem::rehearsal {
namespace {

using ::testing::HasSubstr;

Replay small() {
  Replay r;
  r.x0 = -1, r.y0 = -1, r.cell_m = 0.5, r.nx = 3, r.ny = 2;
  r.initial = {0, 0, 0.01f, 0, 0, 0};
  r.patches = {{0.1, 1, 0, 2, 1, {0.005f, -0.003f}}};
  r.end_time = 0.2;
  PoseSample a, b;
  a.time = 0, b.time = 0.2;
  a.x = 0, b.x = 2;
  a.yaw = 3.0, b.yaw = -3.0;  // 0.28 rad apart the short way, across +-pi
  a.bucket = 0.5, b.bucket = 1.5;
  r.poses["excavator"] = {a, b};
  return r;
}

TEST(Replay, APoseBetweenSamplesIsInterpolatedTheShortWayRound) {
  const Replay r = small();
  const PoseSample p = r.pose_at("excavator", 0.1);
  EXPECT_DOUBLE_EQ(p.x, 1);
  EXPECT_DOUBLE_EQ(p.bucket, 1.0);
  EXPECT_NEAR(std::remainder(p.yaw - M_PI, 2 * M_PI), 0, 1e-12);
  EXPECT_DOUBLE_EQ(r.pose_at("excavator", -5).x, 0);
  EXPECT_DOUBLE_EQ(r.pose_at("excavator", 99).x, 2);
  EXPECT_DOUBLE_EQ(r.pose_at("excavator", std::nan("")).x, 0);
  EXPECT_THROW((void)r.pose_at("crane", 0), std::out_of_range);
}

TEST(Replay, TheGroundAtATimeHasEveryPatchUpToThen) {
  const Replay r = small();
  EXPECT_EQ(r.terrain_at(0.05), r.initial);
  const std::vector<float> later = r.terrain_at(0.1);
  EXPECT_FLOAT_EQ(later[1], 0.005f);
  EXPECT_FLOAT_EQ(later[2], -0.003f);
  EXPECT_FLOAT_EQ(later[0], 0);
}

TEST(Replay, ItSurvivesItsJsonToTheMillimetre) {
  const Replay r = small();
  const Replay back = Replay::from_json(r.to_json());
  EXPECT_EQ(back.nx, 3);
  EXPECT_EQ(back.ny, 2);
  ASSERT_EQ(back.patches.size(), 1u);
  EXPECT_NEAR(back.patches[0].heights[1], -0.003, 1e-6);
  EXPECT_NEAR(back.initial[2], 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(back.pose_at("excavator", 0.1).x, 1);
}

TEST(Replay, AMalformedFileIsRefusedNamingTheField) {
  const auto refusal = [](nlohmann::json j) {
    try {
      (void)Replay::from_json(j);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  nlohmann::json j = small().to_json();
  j["terrain"]["patches"][0]["i0"] = 2;
  EXPECT_THAT(refusal(j), HasSubstr("terrain.patches[0]: the window is outside the grid"));
  j = small().to_json();
  j["machines"]["excavator"]["t"] = {0.2, 0.1};
  EXPECT_THAT(refusal(j), HasSubstr("machines.excavator.t[1]: times go backwards"));
  j = small().to_json();
  j["machines"]["excavator"]["boom"] = {0.0};
  EXPECT_THAT(refusal(j), HasSubstr("machines.excavator.boom: expected 2 numbers"));
  j = small().to_json();
  j["terrain"].erase("initial_mm");
  EXPECT_THAT(refusal(j), HasSubstr("terrain: missing field 'initial_mm'"));
  j = small().to_json();
  j["format"] = "something else";
  EXPECT_THAT(refusal(j), HasSubstr("not a tandem replay"));
  j["format"] = 7;  // found by the fuzzer: a number where the name goes threw a type error
  EXPECT_THAT(refusal(j), HasSubstr("not a tandem replay"));
}

TEST(Replay, TheRecorderSamplesPosesAtItsPeriod) {
  site::SiteLoadResult loaded = site::load_site_file("assets/sites/paper_site.json");
  ASSERT_TRUE(loaded.site);
  twin::World world(*loaded.site, twin::TwinOptions{});
  ReplayRecorder recorder(world, *loaded.site, 0.2, 1.0, 0.2);
  while (world.time() < 1.0 - 1e-9) {
    world.step();
    recorder.sample();
  }
  const Replay r = recorder.finish();
  // At 0, 0.2, ..., 1.0, and the last sample at the world's time.
  EXPECT_EQ(r.poses.at("excavator").size(), 7u);
  EXPECT_NEAR(r.cell_m, 0.2, 1e-12);
  EXPECT_EQ(r.initial.size(), static_cast<std::size_t>(r.nx) * r.ny);
  EXPECT_TRUE(r.patches.empty());  // nothing dug
  EXPECT_NEAR(r.end_time, 1.0, 1e-9);
}

}  // namespace
}  // namespace tandem::rehearsal
