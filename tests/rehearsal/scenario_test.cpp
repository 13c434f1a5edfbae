// Scenario files, their judging on measured twin state, the broken-plan scenarios and
// Table II: what `tandem scenario` and `tandem bench` stand on.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "rehearsal/bench_table.hpp"
#include "rehearsal/scenario.hpp"
#include "rehearsal/scenario_run.hpp"

namespace tandem::rehearsal {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("tandem_scenario_test_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string messages(const ScenarioLoadResult& r) {
  std::string out;
  for (const common::Diagnostic& d : r.diagnostics) out += d.format() + "\n";
  return out;
}

TEST(Scenario, EveryFileOfTheSetLoadsAndTheSetIsThePapersShape) {
  int single = 0, coordinated = 0, broken = 0, table_iii = 0;
  for (const auto& dir : fs::directory_iterator("scenarios")) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".json") continue;
      const ScenarioLoadResult r = load_scenario_file(f.path());
      ASSERT_TRUE(r.scenario) << f.path() << "\n" << messages(r);
      EXPECT_EQ(r.scenario->category, dir.path().filename().string()) << f.path();
      single += r.scenario->category == "single";
      coordinated += r.scenario->category == "coordinated";
      broken += r.scenario->category == "broken";
      table_iii += r.scenario->source.rfind("Table III", 0) == 0;
    }
  }
  EXPECT_EQ(single, 15);
  EXPECT_EQ(coordinated, 15);
  EXPECT_EQ(table_iii, 10);
  EXPECT_GE(broken, 2);
}

TEST(Scenario, MistakesAreReportedWithTheirPointer) {
  const fs::path p = write_temp("bad.json", R"({
    "id": "x", "category": "sideways", "instruction": "Dig once.",
    "site": "assets/sites/paper_site.json",
    "criteria": {"soil": [{"place": "moon", "min_m3": 1}],
                 "loads": [{"truck": "excavator", "count": 1.5}],
                 "beds": [{"truck": "dump_truck"}],
                 "final_places": {"dump_truck": "nowhere"}},
    "colour": "red"})");
  const ScenarioLoadResult r = load_scenario_file(p);
  EXPECT_FALSE(r.scenario);
  const std::string m = messages(r);
  EXPECT_THAT(m, HasSubstr("/category"));
  EXPECT_THAT(m, HasSubstr("/criteria/soil/0/place"));
  EXPECT_THAT(m, HasSubstr("'moon' is no place"));
  EXPECT_THAT(m, HasSubstr("/criteria/loads/0/truck"));
  EXPECT_THAT(m, HasSubstr("/criteria/loads/0/count"));
  EXPECT_THAT(m, HasSubstr("/criteria/beds/0"));
  EXPECT_THAT(m, HasSubstr("/criteria/final_places/dump_truck"));
  EXPECT_THAT(m, HasSubstr("colour"));  // unknown keys warn
  EXPECT_THAT(messages(load_scenario_file(write_temp("syntax.json", "{\"id\": "))),
              HasSubstr("not JSON"));
  EXPECT_THAT(messages(load_scenario_file("no/such/file.json")), HasSubstr("cannot read"));
}

TEST(Scenario, CriteriaAreJudgedOnWhatTheTwinMeasured) {
  Scenario s;
  s.criteria.soil = {{"dumping_site", 0.5, std::nullopt}};
  s.criteria.loads = {{"dump_truck", 2, 0.5}};
  s.criteria.beds = {{"dump_truck", std::nullopt, 0.05}};
  s.criteria.final_places = {{"dump_truck", "parking"}};
  RehearsalResult r;
  r.outcome = "every tree succeeded";
  r.tree_results = {{"dump_truck", "SUCCESS"}, {"excavator", "SUCCESS"}};
  r.soil_change_m3 = {{"dumping_site", 0.31}};
  r.loads_m3 = {{"dump_truck", {0.8, 0.4}}};
  r.final_machines["dump_truck"] = {0, 0, 0, "dumping_site", 0.2};
  r.events.push_back({12.5, "collision", "dump_truck/cab", "excavator/bucket", ""});
  r.violations.push_back(
      {3.0, "exclusive_place", "a and b are in dumping_site at once", {"a", "b"}});
  r.violations.push_back({40.0, "overload", "dump_truck holds 12.6 t", {"dump_truck"}});
  const std::vector<CriterionResult> c = judge(s, r);
  ASSERT_EQ(c.size(), 8u);
  EXPECT_TRUE(c[0].passed) << c[0].name;  // trees
  EXPECT_FALSE(c[1].passed);
  EXPECT_EQ(c[1].measured, "+0.310 m3");
  EXPECT_EQ(c[1].expected, "at least +0.500 m3");
  EXPECT_FALSE(c[2].passed) << "the second load is under 0.5 m3";
  EXPECT_EQ(c[2].measured, "2 (0.800 m3, 0.400 m3)");
  EXPECT_FALSE(c[3].passed);
  EXPECT_EQ(c[3].measured, "0.200 m3");
  EXPECT_FALSE(c[4].passed);
  EXPECT_EQ(c[4].measured, "dumping_site");
  EXPECT_FALSE(c[5].passed);
  EXPECT_THAT(c[5].measured, HasSubstr("12.50 s dump_truck/cab / excavator/bucket"));
  EXPECT_FALSE(c[6].passed);
  EXPECT_THAT(c[6].measured, HasSubstr("at once"));
  EXPECT_EQ(c[6].measured.substr(0, 1), "1") << "the overload is not a sync violation";
  EXPECT_EQ(c[7].name, "no overload");
  EXPECT_FALSE(c[7].passed);
  EXPECT_THAT(c[7].measured, HasSubstr("40.00 s dump_truck holds 12.6 t"));
  r.soil_change_m3["dumping_site"] = 1.2;
  r.loads_m3["dump_truck"] = {0.8, 0.7};
  r.final_machines["dump_truck"] = {0, 0, 0, "parking", 0.0};
  r.events.clear();
  r.violations.clear();
  for (const CriterionResult& x : judge(s, r))
    EXPECT_TRUE(x.passed) << x.name << ": " << x.measured;
}

// The deliberately wrong destination: the plan verifies, the trees succeed, and only
// the soil the twin measured at the dumping site tells it failed.
TEST(Scenario, AWrongPlaceFailsOnTheMeasuredSoil) {
  const ScenarioLoadResult loaded = load_scenario_file("scenarios/broken/b2_wrong_place.json");
  ASSERT_TRUE(loaded.scenario) << messages(loaded);
  const fs::path out = fs::temp_directory_path() / "tandem_scenario_test_b2";
  fs::remove_all(out);
  ASSERT_TRUE(loaded.site);
  const ScenarioOutcome o = run_scenario(*loaded.scenario, *loaded.site, out);
  EXPECT_TRUE(o.plan.verified);
  EXPECT_TRUE(o.rehearsed);
  EXPECT_FALSE(o.success);
  EXPECT_TRUE(o.failed_as_expected) << o.reason;
  EXPECT_EQ(o.reason, "soil at dumping_site: expected at least +0.500 m3, measured +0.000 m3");
  EXPECT_EQ(o.rehearsal.final_machines.at("dump_truck").place, "parking");
  EXPECT_TRUE(fs::exists(out / "outcome.json"));
  const nlohmann::json result =
      nlohmann::json::parse(*common::read_text_file(out / "result.json"), nullptr, true, true);
  EXPECT_EQ(result["scenario"]["success"], false);
  EXPECT_EQ(result["scenario"]["criteria"][1]["name"], "soil at dumping_site");
  EXPECT_EQ(result["scenario"]["criteria"][1]["measured"], "+0.000 m3");
  EXPECT_TRUE(fs::exists(out / "bt" / "dump_truck.xml"));
}

// The heap tipped at the loading site: the raise is halted once by its own gate and
// sent again, and the truck driving off is stopped by the heap. One load was tipped,
// and it is counted once (each raise that began with soil in the bed was counted as a
// load, and the judge passed "2 loads dumped" for one).
TEST(Scenario, ATippingRaisedAgainIsOneLoadDumped) {
  const ScenarioLoadResult loaded =
      load_scenario_file("scenarios/broken/b3_heap_on_the_way_out.json");
  ASSERT_TRUE(loaded.scenario) << messages(loaded);
  ASSERT_TRUE(loaded.site);
  const fs::path out = fs::temp_directory_path() / "tandem_scenario_test_b3";
  fs::remove_all(out);
  const ScenarioOutcome o = run_scenario(*loaded.scenario, *loaded.site, out);
  EXPECT_TRUE(o.failed_as_expected) << o.reason;
  int raises = 0;
  for (const ActionRecord& a : o.rehearsal.actions)
    raises += a.machine == "dump_truck" && a.command == "set_vessel_angle" && a.bed_soil_m3 > 0.1;
  EXPECT_GE(raises, 2);  // the case this is about: more than one raise with soil in the bed
  ASSERT_EQ(o.rehearsal.loads_m3.at("dump_truck").size(), 1u);
  EXPECT_NEAR(o.rehearsal.loads_m3.at("dump_truck")[0], 0.8, 0.01);
  EXPECT_NEAR(o.rehearsal.soil_change_m3.at("loading_site"), 0.8, 0.01);
  bool judged = false;
  for (const CriterionResult& c : o.criteria) {
    if (c.name.rfind("loads dumped by dump_truck", 0) != 0) continue;
    judged = true;
    EXPECT_FALSE(c.passed) << c.measured;
    EXPECT_THAT(c.measured, HasSubstr("1 (0.800 m3)"));
  }
  EXPECT_TRUE(judged);
}

// A scenario planned by the offline planner carries what it understood into its outcome.
TEST(Scenario, ThePlanSaysWhatWasUnderstood) {
  const ScenarioLoadResult loaded =
      load_scenario_file("scenarios/coordinated/21_two_loads_one_trip.json");
  ASSERT_TRUE(loaded.scenario && loaded.site) << messages(loaded);
  const PlanOutcome plan = plan_scenario(*loaded.scenario, *loaded.site, {});
  ASSERT_TRUE(plan.planned);
  ASSERT_FALSE(plan.understood.empty());
  EXPECT_NE(plan.understood.front().find("dump_truck: 1 trip; trip 1: 2 buckets from mound"),
            std::string::npos)
      << plan.understood.front();
}

TEST(BenchTable, TableIIIsTheMeanOverEachCategory) {
  const auto outcome = [](const char* id, const char* category, bool ok, int nodes, int nrf) {
    return nlohmann::json{
        {"id", id},
        {"category", category},
        {"success", ok},
        {"reason", ok ? "" : "loads dumped by dump_truck: expected 1"},
        {"plan", {{"nodes", nodes}, {"redundant_flags", nrf}, {"tokens", 0}, {"seconds", 0.002}}},
        {"sim_time_s", 90.0},
        {"wall_time_s", 3.0},
        {"real_time_factor", 30.0},
        {"peak_rss_mb", 40.0}};
  };
  const BenchTable t =
      make_table("offline",
                 {outcome("s2", "single", true, 10, 0), outcome("s1", "single", false, 20, 0),
                  outcome("c1", "coordinated", true, 60, 1), outcome("b1", "broken", false, 40, 0)},
                 12.5);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].scenarios, 2);
  EXPECT_DOUBLE_EQ(t.rows[0].sr, 0.5);
  EXPECT_DOUBLE_EQ(t.rows[0].nn, 15);
  EXPECT_DOUBLE_EQ(t.rows[1].sr, 1.0);
  EXPECT_DOUBLE_EQ(t.rows[1].nrf, 1.0);
  EXPECT_EQ(t.broken.size(), 1u) << "broken plans are no part of Table II";
  EXPECT_EQ(t.outcomes.front()["id"], "c1") << "in id order";
  const std::string md = t.to_markdown();
  EXPECT_THAT(md, HasSubstr("| offline | single (2) | 0.50 | 15.00 | 0.00 | 0 |"));
  EXPECT_THAT(md, HasSubstr("- s1: loads dumped by dump_truck: expected 1"));
  EXPECT_THAT(md, HasSubstr("| s2 | single | success | 1/1 | 90.0 | 3.0 | 30x | 40 |"));
  EXPECT_EQ(t.to_json()["failed"].size(), 1u);
}

// With sweeps, SR is the fraction of all runs; a scenario whose plan did not verify
// fails every run it was to have, and the worst scenario is named.
TEST(BenchTable, SrIsTheFractionOfAllRunsOfTheSweeps) {
  const auto outcome = [](const char* id, int runs, int passed) {
    return nlohmann::json{
        {"id", id},          {"category", "coordinated"}, {"success", runs == passed},
        {"run_count", runs}, {"run_successes", passed},   {"plan", {{"nodes", 10}}}};
  };
  const BenchTable t =
      make_table("offline", {outcome("a", 5, 5), outcome("b", 5, 3), outcome("c", 5, 0)}, 1.0);
  EXPECT_EQ(t.rows[1].runs, 15);
  EXPECT_EQ(t.rows[1].run_successes, 8);
  EXPECT_NEAR(t.rows[1].sr, 8.0 / 15, 1e-12);
  EXPECT_EQ(t.rows[1].successes, 1);
  EXPECT_EQ(t.worst, "c (0 of 5 runs)");
  EXPECT_THAT(t.to_markdown(), HasSubstr("SR over 15 rehearsals (8 succeeded); worst scenario: c"));
  EXPECT_THAT(t.to_markdown(), HasSubstr("| b | coordinated | FAILED | 3/5 |"));
}

}  // namespace
}  // namespace tandem::rehearsal
