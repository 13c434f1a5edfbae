// The report's charts from a small made-up rehearsal, checked against what they must
// say: who waited, for which flag, how much soil each place held.

#include "render/timeline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "render/report.hpp"
#include "site/site_loader.hpp"

namespace tandem::render {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

rehearsal::RehearsalResult made_up() {
  rehearsal::RehearsalResult r;
  r.sim_time_s = 60;
  r.outcome = "every tree succeeded";
  r.tree_results = {{"dump_truck", "SUCCESS"}, {"excavator", "SUCCESS"}};
  r.actions = {{"dump_truck", "follow_waypoints", false, 0, 10, "succeeded", "", 0},
               {"excavator", "excavate", false, 2, 20, "succeeded", "", 0},
               // The truck waits 10-30 s for its load; SENSING_LOADED_FLG ends the wait.
               {"dump_truck", "follow_waypoints", false, 30, 50, "succeeded", "", 0}};
  r.flags = {{0, "SENSING_LOADED_FLG", "false", "site", true},
             {5, "OTHER_FLG", "true", "excavator", true},
             {29.8, "SENSING_LOADED_FLG", "true", "sensing", true},
             {29.9, "UNREAD_FLG", "true", "excavator", true},
             // The truck's own effect as its next action starts: not what it waited for.
             {30, "TRUCK_MOVING_FLG", "true", "dump_truck", true},
             {31, "SENSING_LOADED_FLG", "false", "dump_truck", false}};
  r.violations = {{12.5, "exclusive_place", "dump_truck enters <loading_site>", {"dump_truck"}}};
  return r;
}

const std::map<std::string, std::string> kTrees = {
    {"dump_truck",
     "<Condition flag=\"SENSING_LOADED_FLG\"/><X v='OTHER_FLG'/><Set f='TRUCK_MOVING_FLG'/>"},
    {"excavator", "<SetFlag flag=\"OTHER_FLG\"/>"}};

TEST(Timeline, AWaitIsLabelledByTheFlagItsTreeReadThatEndedIt) {
  const std::vector<Wait> waits = waits_of(made_up(), kTrees);
  // The truck's wait 10-30 s (UNREAD_FLG changed later but its tree does not read it),
  // and the excavator's before its first action (2 s).
  ASSERT_EQ(waits.size(), 2u);
  const Wait& truck = waits[0].machine == "dump_truck" ? waits[0] : waits[1];
  EXPECT_DOUBLE_EQ(truck.start, 10);
  EXPECT_DOUBLE_EQ(truck.end, 30);
  EXPECT_THAT(truck.released_by, ::testing::ElementsAre("SENSING_LOADED_FLG = true"));
  const std::string svg = gantt_svg(made_up(), waits);
  EXPECT_THAT(svg, HasSubstr("waits 10.0-30.0 s until SENSING_LOADED_FLG = true"));
  EXPECT_THAT(svg, HasSubstr("exclusive_place: dump_truck enters &lt;loading_site&gt;"));
  EXPECT_THAT(svg, Not(HasSubstr("<loading_site>")));
}

TEST(Timeline, TheFlagChartShowsEachValueAndEveryRefusedWrite) {
  const std::string svg = flags_svg(made_up());
  EXPECT_THAT(svg, HasSubstr("SENSING_LOADED_FLG = true from 29.80 s (sensing)"));
  EXPECT_THAT(svg, HasSubstr("refused: dump_truck may not write SENSING_LOADED_FLG = false"));
}

TEST(Timeline, SoilInAPlaceIsWhatThePatchesPutThere) {
  site::SiteLoadResult loaded = site::load_site_file("assets/sites/paper_site.json");
  ASSERT_TRUE(loaded.site);
  const site::Place* dump = loaded.site->find_place("dumping_site");
  ASSERT_TRUE(dump != nullptr);
  rehearsal::Replay replay;
  replay.x0 = -30, replay.y0 = -30, replay.cell_m = 0.5, replay.nx = 140, replay.ny = 110;
  replay.initial.assign(static_cast<std::size_t>(replay.nx * replay.ny), 0.0f);
  replay.end_time = 50;
  // 0.2 m over 4 x 4 cells of 0.25 m2 in the middle of the dumping site: 0.8 m3.
  double cx = 0, cy = 0;
  for (const site::Point2& p : dump->zone)
    cx += p.x / dump->zone.size(), cy += p.y / dump->zone.size();
  rehearsal::TerrainPatch p;
  p.time = 20;
  p.i0 = static_cast<int>((cx - replay.x0) / replay.cell_m) - 2;
  p.j0 = static_cast<int>((cy - replay.y0) / replay.cell_m) - 2;
  p.nx = p.ny = 4;
  p.heights.assign(16, 0.2f);
  replay.patches.push_back(p);
  const SoilSeries series = soil_series(replay, *loaded.site);
  ASSERT_EQ(series.times, (std::vector<double>{0, 20, 50}));
  const std::vector<double>& v = series.m3.at("dumping_site");
  EXPECT_NEAR(v[0], 0, 1e-9);
  EXPECT_NEAR(v[1], 16 * 0.25 * 0.2, 1e-6);
  EXPECT_NEAR(v[2], 16 * 0.25 * 0.2, 1e-6);
  EXPECT_NEAR(series.m3.at("mound")[2], 0, 1e-9);
  EXPECT_THAT(soil_svg(series, 50), HasSubstr("dumping_site (0.00 to 0.80 m3)"));
}

TEST(Report, ThePageSaysWhatHappenedAndEscapesWhatItQuotes) {
  site::SiteLoadResult loaded = site::load_site_file("assets/sites/paper_site.json");
  ASSERT_TRUE(loaded.site);
  ReportInputs in;
  in.title = "Scenario <x>";
  in.instruction = "Load the truck & go";
  in.verdict = "FAILED: 1 broken safety rule";
  in.trees = {{"dump_truck.xml", "<root><Condition flag=\"SENSING_LOADED_FLG\"/></root>"}};
  in.frames = {{"frames/000_0000.00.png", 0, "the start"}};
  const std::string html = report_html(in, made_up(), *loaded.site);
  EXPECT_THAT(html, HasSubstr("<title>Scenario &lt;x&gt;</title>"));
  EXPECT_THAT(html, HasSubstr("Load the truck &amp; go"));
  EXPECT_THAT(html, HasSubstr("class='verdict bad'"));
  EXPECT_THAT(html, HasSubstr("<img src='frames/000_0000.00.png'"));
  EXPECT_THAT(html, HasSubstr("12.50 s: exclusive_place"));
  EXPECT_THAT(html, HasSubstr("&lt;Condition flag=&quot;SENSING_LOADED_FLG&quot;/&gt;"));
  EXPECT_THAT(html, Not(HasSubstr("src='http")));  // nothing from the network...
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("<script")));  // ...and nothing to run
}

}  // namespace
}  // namespace tandem::render
