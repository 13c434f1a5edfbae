#include "site/site_loader.hpp"

#include <filesystem>
#include <regex>

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/file_io.hpp"

namespace tandem::site {
namespace {

using common::Diagnostic;
using common::read_text_file;
using common::Severity;
using nlohmann::json;
using ::testing::HasSubstr;

json paper_site_json() {
  auto text = read_text_file("assets/sites/paper_site.json");
  EXPECT_TRUE(text.has_value());
  return json::parse(*text);
}

SiteLoadResult parse_json(const json& j) { return parse_site(j.dump(), "test_site.json"); }

// The diagnostic at `pointer`, or a failure.
const Diagnostic* at_pointer(const SiteLoadResult& r, const std::string& pointer) {
  for (const Diagnostic& d : r.diagnostics) {
    if (d.pointer == pointer) return &d;
  }
  ADD_FAILURE() << "no diagnostic at " << pointer;
  for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << "  have: " << d.format();
  return nullptr;
}

std::size_t index_of_path(const json& site, const std::string& record) {
  for (std::size_t i = 0; i < site["paths"].size(); ++i) {
    if (site["paths"][i]["record"] == record) return i;
  }
  ADD_FAILURE() << "no path " << record;
  return 0;
}

TEST(SiteLoader, RealSitesLoadWithoutFindings) {
  for (const char* file : {"assets/sites/paper_site.json", "assets/sites/two_trucks.json"}) {
    SiteLoadResult r = load_site_file(file);
    ASSERT_TRUE(r.site.has_value()) << file;
    for (const Diagnostic& d : r.diagnostics) ADD_FAILURE() << d.format();
  }
}

TEST(SiteLoader, PaperSiteHasTheMachinesAndPlacesTheIssueNames) {
  SiteLoadResult r = load_site_file("assets/sites/paper_site.json");
  ASSERT_TRUE(r.site);
  const Site& s = *r.site;
  for (const char* place : {"mound", "loading_site", "dumping_site", "temporary_site",
                            "excavation_point_2", "leveling_area"}) {
    EXPECT_NE(s.find_place(place), nullptr) << place;
  }
  ASSERT_NE(s.find_machine("excavator"), nullptr);
  ASSERT_NE(s.find_machine("dump_truck"), nullptr);
  EXPECT_EQ(s.find_machine("dump_truck")->model_name, "mst110cr_2");
  EXPECT_EQ(s.find_machine_by_model("zx200")->id, "excavator");
  SiteLoadResult two = load_site_file("assets/sites/two_trucks.json");
  ASSERT_TRUE(two.site);
  EXPECT_EQ(two.site->machines_of_type(MachineType::kDumpTruck).size(), 2u);
}

// Every (model_name, record_name) the authors' trees use must be in the paper site.
TEST(SiteLoader, PaperSiteCoversEveryRecordOfTheAuthorsTrees) {
  SiteLoadResult r = load_site_file("assets/sites/paper_site.json");
  ASSERT_TRUE(r.site);
  const std::regex leaf(R"re(model_name="([^"]+)" record_name="([^"]+)")re");
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator("tests/fixtures/ros2-tms")) {
    if (entry.path().extension() != ".xml") continue;
    const std::string xml = *read_text_file(entry.path());
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), leaf); it != std::sregex_iterator();
         ++it) {
      EXPECT_NE(r.site->find_record((*it)[1].str(), (*it)[2].str()), nullptr)
          << entry.path() << ": (" << (*it)[1] << ", " << (*it)[2] << ")";
      ++checked;
    }
  }
  EXPECT_GE(checked, 13);  // the two trees hold 13 leaf nodes
}

TEST(SiteLoader, WrongArityNamesThePointer) {
  json j = paper_site_json();
  j["machines"][1]["initial_pose"] = {1.0, 2.0};
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  const Diagnostic* d = at_pointer(r, "/machines/1/initial_pose");
  ASSERT_NE(d, nullptr);
  EXPECT_THAT(d->message, HasSubstr("expected 3 numbers"));
  EXPECT_THAT(d->format(), HasSubstr("test_site.json: /machines/1/initial_pose: error:"));
}

TEST(SiteLoader, PathToUnknownPlace) {
  json j = paper_site_json();
  const std::size_t i = index_of_path(j, "LOAD_PATH");
  j["paths"][i]["to"] = "loading_zone_9";
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  const Diagnostic* d = at_pointer(r, "/paths/" + std::to_string(i) + "/to");
  ASSERT_NE(d, nullptr);
  EXPECT_THAT(d->message, HasSubstr("unknown place loading_zone_9"));
}

TEST(SiteLoader, RecordOfUnknownMachineModel) {
  json j = paper_site_json();
  j["records"][0]["model_name"] = "zx999";
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  const Diagnostic* d = at_pointer(r, "/records/0/model_name");
  ASSERT_NE(d, nullptr);
  EXPECT_THAT(d->message, HasSubstr("unknown machine model zx999"));
}

TEST(SiteLoader, ReportsEveryProblemNotOnlyTheFirst) {
  json j = paper_site_json();
  j["places"][0].erase("name");
  j["places"][1]["kind"] = "swamp";
  j["machines"][0]["type"] = "crane";
  j["write_permissions"][0]["writer"] = "ghost";
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  EXPECT_NE(at_pointer(r, "/places/0/name"), nullptr);
  EXPECT_NE(at_pointer(r, "/places/1/kind"), nullptr);
  EXPECT_NE(at_pointer(r, "/machines/0/type"), nullptr);
  EXPECT_NE(at_pointer(r, "/write_permissions/0/writer"), nullptr);
}

TEST(SiteLoader, SyntaxErrorHasLineAndColumn) {
  SiteLoadResult r = parse_site("{\n  \"name\": \"x\",\n  \"places\": [,]\n}\n", "broken.json");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].line, 3);
  EXPECT_EQ(r.diagnostics[0].column, 14);
  EXPECT_THAT(r.diagnostics[0].format(), HasSubstr("broken.json:3:14: error: invalid JSON"));
}

TEST(SiteLoader, NumberTooLargeIsADiagnosticNotAnException) {
  // Found by the fuzzer: nlohmann throws out_of_range, not parse_error, here.
  SiteLoadResult r = parse_site("{\"name\": 1" + std::string(400, '0') + "}", "big.json");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("invalid JSON: number overflow"));
}

TEST(SiteLoader, UnreadableFileIsADiagnostic) {
  SiteLoadResult r = load_site_file("no/such/site.json");
  EXPECT_FALSE(r.site);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("cannot read"));
}

TEST(SiteLoader, TopLevelMustBeAnObject) {
  SiteLoadResult r = parse_site("[1, 2]", "a.json");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].pointer, "/");
}

TEST(SiteLoader, MisspeltKeyIsAWarningAndTheSiteStillLoads) {
  json j = paper_site_json();
  j["machines"][0]["intial_place"] = "mound";
  SiteLoadResult r = parse_json(j);
  ASSERT_TRUE(r.site);
  const Diagnostic* d = at_pointer(r, "/machines/0/intial_place");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, Severity::kWarning);
}

TEST(SiteLoader, DuplicatesAreErrors) {
  json j = paper_site_json();
  j["places"][2]["name"] = j["places"][1]["name"];
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  EXPECT_THAT(at_pointer(r, "/places/2")->message, HasSubstr("duplicate place"));
}

TEST(SiteLoader, WaypointArraysMustAgreeAndQuaternionsBeUnit) {
  json j = paper_site_json();
  std::size_t load = 0;
  for (std::size_t i = 0; i < j["records"].size(); ++i) {
    if (j["records"][i]["record_name"] == "LOAD_PATH") load = i;
  }
  const std::string p = "/records/" + std::to_string(load);
  json bad_length = j;
  bad_length["records"][load]["qz"].erase(0);
  EXPECT_THAT(at_pointer(parse_json(bad_length), p + "/qz")->message, HasSubstr("elements but x"));
  json bad_norm = j;
  bad_norm["records"][load]["qw"][1] = 0.5;
  EXPECT_THAT(at_pointer(parse_json(bad_norm), p + "/qw/1")->message, HasSubstr("norm"));
}

TEST(SiteLoader, RecordWithNoKnownSchema) {
  json j = paper_site_json();
  j["records"].push_back({{"model_name", "zx200"}, {"record_name", "odd"}, {"speed", 3}});
  SiteLoadResult r = parse_json(j);
  const std::string p = "/records/" + std::to_string(j["records"].size() - 1);
  EXPECT_THAT(at_pointer(r, p)->message, HasSubstr("matches no ROS2-TMS schema"));
}

TEST(SiteLoader, PlaceRoleNamingAMissingRecord) {
  json j = paper_site_json();
  j["places"][1]["records"]["excavate"] = "target_excavate_pose_typo";
  SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  EXPECT_THAT(at_pointer(r, "/places/1/records/excavate")->message,
              HasSubstr("record 'target_excavate_pose_typo' not found for model_name zx200"));
}

TEST(SiteLoader, RoleWithTheWrongSchema) {
  json j = paper_site_json();
  j["machines"][0]["records"]["initial_pose"] = "release_angle";
  SiteLoadResult r = parse_json(j);
  EXPECT_THAT(at_pointer(r, "/machines/0/records/initial_pose")->message,
              HasSubstr("is a target_angle, the role needs a joint_pose"));
}

TEST(SiteLoader, PathMustEndInItsDestinationZone) {
  json j = paper_site_json();
  const std::size_t i = index_of_path(j, "LOAD_PATH");
  j["paths"][i]["to"] = "dumping_site";
  SiteLoadResult r = parse_json(j);
  EXPECT_THAT(at_pointer(r, "/paths/" + std::to_string(i) + "/record")->message,
              HasSubstr("ends outside the zone of dumping_site"));
}

TEST(SiteLoader, SensingRuleOnUnknownPlace) {
  json j = paper_site_json();
  j["default_flags"][0]["rule"]["place"] = "nowhere";
  SiteLoadResult r = parse_json(j);
  EXPECT_NE(at_pointer(r, "/default_flags/0/rule/place"), nullptr);
}

TEST(SiteLoader, MinPointsMustBeAWholeNumberInRange) {
  // Found by the fuzzer: a huge double cast to int is undefined behaviour.
  json j = paper_site_json();
  j["default_flags"][0]["rule"]["min_points"] = 1e300;
  EXPECT_THAT(at_pointer(parse_json(j), "/default_flags/0/rule/min_points")->message,
              HasSubstr("whole number"));
  j["default_flags"][0]["rule"]["min_points"] = 2.5;
  EXPECT_NE(at_pointer(parse_json(j), "/default_flags/0/rule/min_points"), nullptr);
}

// How fast or slow a rule's processing can be, for sweeps: around its nominal latency.
TEST(SiteLoader, LatencyBoundsMustHoldTheNominalLatency) {
  json j = paper_site_json();
  const SiteLoadResult good = parse_json(j);
  ASSERT_TRUE(good.site);
  const SensingRule& loaded = *good.site->find_default_flag("SENSING_LOADED_FLG")->rule;
  EXPECT_LE(loaded.latency_bounds_s[0], loaded.latency_s);
  EXPECT_GE(loaded.latency_bounds_s[1], loaded.latency_s);
  j["default_flags"][1]["rule"]["latency_bounds_s"] = {3.0, 4.0};  // latency_s is 2.5
  EXPECT_THAT(at_pointer(parse_json(j), "/default_flags/1/rule/latency_bounds_s")->message,
              HasSubstr("0 <= min <= latency_s <= max"));
  j["default_flags"][1]["rule"]["latency_bounds_s"] = {1.0};
  EXPECT_NE(at_pointer(parse_json(j), "/default_flags/1/rule/latency_bounds_s"), nullptr);
  j["default_flags"][1]["rule"].erase("latency_bounds_s");
  const SiteLoadResult none = parse_json(j);
  ASSERT_TRUE(none.site);
  const SensingRule& nominal = *none.site->find_default_flag("SENSING_LOADED_FLG")->rule;
  EXPECT_EQ(nominal.latency_bounds_s[0], nominal.latency_s);
  EXPECT_EQ(nominal.latency_bounds_s[1], nominal.latency_s);
}

// The tandem extensions of position_with_angle: how far the drag goes, the bucket's
// angle at its end, how far the machine may move over to dig where soil stands.
TEST(SiteLoader, DigStrokeExtensionsAreReadAndChecked) {
  json j = paper_site_json();
  std::size_t k = 0;
  while (j["records"][k]["record_name"] != "target_level_bed_pose") ++k;
  SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  const auto& level =
      std::get<PositionWithAngle>(ok.site->find_record("zx200", "target_level_bed_pose")->value);
  EXPECT_DOUBLE_EQ(level.stroke_m, j["records"][k]["stroke_m"].get<double>());
  ASSERT_TRUE(level.theta_end_w);
  EXPECT_DOUBLE_EQ(*level.theta_end_w, j["records"][k]["theta_w"].get<double>());
  EXPECT_GT(
      std::get<PositionWithAngle>(ok.site->find_record("zx200", "target_excavate_pose")->value)
          .search_m,
      0.0);
  j["records"][k]["stroke_m"] = -1;
  j["records"][k]["search_m"] = 50;
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  const std::string at = "/records/" + std::to_string(k);
  EXPECT_THAT(at_pointer(bad, at + "/stroke_m")->message, HasSubstr("(0, 10]"));
}

TEST(SiteLoader, ReachAndWhereSoilGoesAreReadAndChecked) {
  json j = paper_site_json();
  const SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  EXPECT_EQ(ok.site->find_machine("excavator")->reach_m, 8.9);
  EXPECT_FALSE(ok.site->find_machine("dump_truck")->reach_m);
  EXPECT_TRUE(ok.site->find_place("parking")->accepts_soil);        // stated in the file
  EXPECT_FALSE(ok.site->find_place("loading_site")->accepts_soil);  // by its kind
  EXPECT_TRUE(ok.site->find_place("dumping_site")->accepts_soil);
  EXPECT_FALSE(ok.site->find_place("excavation_point_2")->accepts_soil);
  j["machines"][0]["reach_m"] = 0;
  j["machines"][1]["reach_m"] = 5;
  j["places"][0]["accepts_soil"] = "yes";
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/machines/0/reach_m")->message, HasSubstr("positive"));
  EXPECT_THAT(at_pointer(bad, "/machines/1/reach_m")->message, HasSubstr("a dump truck has none"));
  EXPECT_THAT(at_pointer(bad, "/places/0/accepts_soil")->message,
              HasSubstr("expected true or false"));
}

TEST(SiteLoader, APayloadCountsABedsBuckets) {
  json j = paper_site_json();
  const SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  const Site& s = *ok.site;
  const Machine& truck = *s.find_machine("dump_truck");
  EXPECT_EQ(truck.payload_t, 11.0);
  EXPECT_EQ(s.terrain.soil_density_t_m3, 1.8);
  // 11 t / (1.8 t/m3 x 0.8 m3) = 7.6: seven whole buckets.
  EXPECT_EQ(s.bed_buckets(truck), 7);
  EXPECT_EQ(s.bed_buckets(*s.find_machine("excavator")), std::nullopt);
  EXPECT_EQ(s.why_overloaded(truck, 8),
            "8 buckets of 0.8 m3 at 1.8 t/m3 are 11.5 t, over its payload of 11.0 t (7 buckets)");
  j["machines"][0]["payload_t"] = 3;
  j["machines"][1]["payload_t"] = 0;
  j["terrain"]["soil_density_t_m3"] = 9;
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/machines/0/payload_t")->message,
              HasSubstr("an excavator has none"));
  EXPECT_THAT(at_pointer(bad, "/machines/1/payload_t")->message, HasSubstr("positive"));
  EXPECT_THAT(at_pointer(bad, "/terrain/soil_density_t_m3")->message, HasSubstr("0.5 to 3"));
}

TEST(SiteLoader, TheLooseDensityIsTheBankDensityOverOnePlusTheSwell) {
  json j = paper_site_json();
  EXPECT_EQ(parse_json(j).site->terrain.bank_density_t_m3, 2.25);
  EXPECT_EQ(parse_json(j).site->terrain.swell, 0.25);
  j["terrain"].erase("soil_density_t_m3");
  j["terrain"]["bank_density_t_m3"] = 2.0;
  j["terrain"]["swell"] = 0.25;
  ASSERT_TRUE(parse_json(j).site);
  EXPECT_DOUBLE_EQ(*parse_json(j).site->terrain.soil_density_t_m3, 1.6);
  j["terrain"]["soil_density_t_m3"] = 1.8;  // stated as well, and not their quotient
  SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/terrain/soil_density_t_m3")->message,
              HasSubstr("1.800 t/m3 does not agree with bank_density_t_m3 / (1 + swell) = 1.600"));
  j["terrain"].erase("soil_density_t_m3");
  j["terrain"].erase("swell");
  bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/terrain/bank_density_t_m3")->message, HasSubstr("stated together"));
  j["terrain"]["swell"] = 1.5;
  EXPECT_THAT(at_pointer(parse_json(j), "/terrain/swell")->message, HasSubstr("0 to 1"));
}

TEST(SiteLoader, ARuleStatesTheShareOfItsViewAReadingMustHaveSeen) {
  json j = paper_site_json();
  for (json& f : j["default_flags"]) {
    if (f["name"] == "SENSING_LOADED_FLG") f["rule"]["min_seen_share"] = 0.8;
  }
  const SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  EXPECT_EQ(ok.site->find_default_flag("SENSING_LOADED_FLG")->rule->min_seen_share, 0.8);
  EXPECT_EQ(ok.site->find_default_flag("SENSING_CHECK_MOUND_FLG")->rule->min_seen_share, 0.5);
  for (json& f : j["default_flags"]) {
    if (f["name"] == "SENSING_LOADED_FLG") f["rule"]["min_seen_share"] = 0.3;
  }
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/default_flags/1/rule/min_seen_share")->message,
              HasSubstr("expected 0.5 to 1"));
}

TEST(SiteLoader, ResetsOfDefaultFlagsAreThePolicyTheSiteStates) {
  json j = paper_site_json();
  EXPECT_FALSE(parse_json(j).site->machines_reset_default_flags);
  j["default_flag_resets"] = "allow_false";
  EXPECT_TRUE(parse_json(j).site->machines_reset_default_flags);
  j["default_flag_resets"] = "sometimes";
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/default_flag_resets")->message,
              HasSubstr("expected \"refuse\" or \"allow_false\", got 'sometimes'"));
}

TEST(SiteLoader, TheBucketCountsAPilesBuckets) {
  json j = paper_site_json();
  const SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  const Site& s = *ok.site;
  EXPECT_EQ(s.find_machine("excavator")->bucket_m3, 0.8);
  EXPECT_EQ(s.bucket_m3(), 0.8);
  // The mound is a cone 2 m high over 3 m: 6 pi = 18.85 m3, 23 whole buckets.
  EXPECT_NEAR(s.pile_m3("mound"), 6 * std::numbers::pi, 1e-9);
  EXPECT_EQ(s.pile_buckets("mound"), 23);
  EXPECT_EQ(s.pile_buckets("temporary_site"), 0);                 // no pile
  EXPECT_EQ(s.pile_buckets("excavation_point_2"), std::nullopt);  // the ground
  EXPECT_EQ(s.why_dug_out("mound", 2, 25),
            "its pile of 18.8 m3 holds 23 buckets of 0.8 m3, earlier steps put 2 there, and 25 "
            "have been dug");
  EXPECT_EQ(s.why_dug_out("temporary_site", 0, 0),
            "the site's terrain has no pile there and no earlier step puts soil there, and 0 "
            "have been dug");
  Site unstated = s;
  for (Machine& m : unstated.machines) m.bucket_m3.reset();
  EXPECT_EQ(unstated.pile_buckets("mound"), std::nullopt);  // nothing to count it by
  EXPECT_EQ(unstated.pile_buckets("temporary_site"), 0);

  j["machines"][0]["bucket_m3"] = -1;
  j["machines"][1]["bucket_m3"] = 6;
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/machines/0/bucket_m3")->message, HasSubstr("positive"));
  EXPECT_THAT(at_pointer(bad, "/machines/1/bucket_m3")->message,
              HasSubstr("a dump truck has none"));
}

TEST(SiteLoader, ARuleReadsOneSensorOrAListOfThem) {
  json j = paper_site_json();
  SiteLoadResult ok = parse_json(j);
  ASSERT_TRUE(ok.site);
  const SensingRule& loaded = *ok.site->find_default_flag("SENSING_LOADED_FLG")->rule;
  EXPECT_TRUE(loaded.reads("loading_lidar"));
  EXPECT_TRUE(loaded.reads("loading_lidar_west"));
  EXPECT_FALSE(loaded.reads("mound_lidar"));
  for (json& f : j["default_flags"]) {
    if (f["name"] == "SENSING_LOADED_FLG") f["rule"]["sensor"] = {"loading_lidar", "no_such_pole"};
  }
  const SiteLoadResult bad = parse_json(j);
  EXPECT_FALSE(bad.site);
  EXPECT_THAT(at_pointer(bad, "/default_flags")->message,
              HasSubstr("unknown sensor 'no_such_pole'"));
}

TEST(SiteLoader, PointerEscapesSpecialCharacters) {
  json j = paper_site_json();
  j["places"][0]["a/b~c"] = 1;
  SiteLoadResult r = parse_json(j);
  EXPECT_NE(at_pointer(r, "/places/0/a~1b~0c"), nullptr);
}

TEST(SiteLoader, TerrainPilesAndBoundsAreChecked) {
  json j = paper_site_json();
  {
    const SiteLoadResult r = parse_json(j);
    ASSERT_TRUE(r.site);
    ASSERT_EQ(r.site->terrain.piles.size(), 1u);
    EXPECT_EQ(r.site->terrain.piles[0].place, "mound");
    EXPECT_DOUBLE_EQ(r.site->terrain.cell_size_m, 0.1);
  }
  j["terrain"]["piles"][0]["place"] = "moon";
  j["terrain"]["max"] = json::array({20, 25});
  j["terrain"]["cell_size_m"] = 0;
  const SiteLoadResult r = parse_json(j);
  EXPECT_FALSE(r.site);
  if (const Diagnostic* d = at_pointer(r, "/terrain/piles/0/place")) {
    EXPECT_THAT(d->message, HasSubstr("unknown place 'moon'"));
  }
  if (const Diagnostic* d = at_pointer(r, "/terrain/cell_size_m")) {
    EXPECT_THAT(d->message, HasSubstr("0.01 to 2"));
  }
  j["terrain"]["cell_size_m"] = 0.1;
  const SiteLoadResult r2 = parse_json(j);
  bool zone_outside = false;
  for (const Diagnostic& d : r2.diagnostics) {
    zone_outside = zone_outside ||
                   d.message.find("'dumping_site' leaves the terrain bounds") != std::string::npos;
  }
  EXPECT_TRUE(zone_outside);
}

TEST(SiteLoader, WithoutTerrainTheGroundCoversEveryZone) {
  json j = paper_site_json();
  j.erase("terrain");
  const SiteLoadResult r = parse_json(j);
  ASSERT_TRUE(r.site);
  EXPECT_LE(r.site->terrain.min.x, -22.5 - 5);
  EXPECT_GE(r.site->terrain.max.x, 30 + 5);
  EXPECT_TRUE(r.site->terrain.piles.empty());
}

}  // namespace
}  // namespace tandem::site
