// Sensing regressions from files alone: every fixture cloud yields the flags its JSON
// states; PCD files in every encoding read back; broken files are clear errors.

#include <cstdint>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/file_io.hpp"
#include "sensing/flag_rules.hpp"
#include "sensing/occupancy.hpp"
#include "sensing/pcd_io.hpp"
#include "sensing/volume.hpp"
#include "site/site_loader.hpp"

namespace tandem::sensing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

std::vector<std::string> fixtures() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("tests/fixtures/sensing")) {
    if (e.path().extension() == ".json") out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class Fixture : public ::testing::TestWithParam<std::string> {};

TEST_P(Fixture, YieldsTheFlagsItStates) {
  const fs::path dir = "tests/fixtures/sensing";
  const nlohmann::json expect =
      nlohmann::json::parse(*common::read_text_file(dir / (GetParam() + ".json")));
  const site::SiteLoadResult loaded = site::load_site_file(expect.at("site").get<std::string>());
  ASSERT_TRUE(loaded.site);
  FlagEvaluator evaluator(*loaded.site);
  for (const auto& [flag, value] : expect.at("previous").items())
    evaluator.set_last(flag, value.get<bool>());
  const Cloud cloud = read_pcd(dir / expect.at("cloud").get<std::string>());
  ASSERT_TRUE(cloud.sensor) << "fixtures carry the sensor position";
  for (const FlagReading& r : evaluator.evaluate(cloud)) {
    if (expect.at("flags").contains(r.flag)) {
      EXPECT_EQ(r.value, expect["flags"][r.flag].get<bool>()) << r.flag << ": " << r.detail;
    }
    if (expect.at("updated").contains(r.flag)) {
      EXPECT_EQ(r.updated, expect["updated"][r.flag].get<bool>()) << r.flag << ": " << r.detail;
    }
    if (expect.at("volumes").contains(r.flag) && r.m3) {
      const double want = expect["volumes"][r.flag]["m3"].get<double>();
      std::printf("%-20s %-24s measured %7.3f m3, true %7.3f m3 (%+.1f%%)\n", GetParam().c_str(),
                  r.flag.c_str(), *r.m3, want, want > 0 ? (*r.m3 - want) / want * 100 : 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sensing, Fixture, ::testing::ValuesIn(fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Every fixture with a known volume measures within its stated tolerance: 2%, or
// 0.01 m3 where that is more (an empty bed). Today every bed reads within 1%, the
// 5 cm-noise one included (-0.7%; the random sweeps in tests/rehearsal give the
// spread), every pile within 1.5%.
TEST(FixtureVolumes, EveryKnownVolumeIsWithinTolerance) {
  const fs::path dir = "tests/fixtures/sensing";
  int checked = 0;
  for (const std::string& name : fixtures()) {
    const nlohmann::json expect =
        nlohmann::json::parse(*common::read_text_file(dir / (name + ".json")));
    FlagEvaluator evaluator(paper_site());
    for (const FlagReading& r : evaluator.evaluate(read_pcd(dir / (name + ".pcd")))) {
      if (!expect["volumes"].contains(r.flag)) continue;
      const nlohmann::json& v = expect["volumes"][r.flag];
      ASSERT_TRUE(r.m3) << name << " " << r.flag;
      const double want = v["m3"].get<double>();
      EXPECT_NEAR(*r.m3, want,
                  std::max(v["rel_tol"].get<double>() * want, v["abs_tol"].get<double>()))
          << name << " " << r.flag;
      ++checked;
    }
  }
  EXPECT_GE(checked, 16) << "fixtures lost their volumes";
}

// Returns far off (a stray reflection, a corrupt writer's 1e30) change nothing: they
// lie outside every zone and bed, and must not be turned into grid cells.
TEST(FixtureVolumes, ReturnsFarOffChangeNothing) {
  const Cloud clean = read_pcd("tests/fixtures/sensing/one_bucket.pcd");
  Cloud dirty = clean;
  for (const float far : {1e30f, -1e25f, 3e9f}) {
    dirty.points.push_back({far, -6.5f, 2.0f});
    dirty.points.push_back({1.5f, far, 1.9f});
    dirty.points.push_back({far, far, 0.5f});
  }
  FlagEvaluator a(paper_site()), b(paper_site());
  const std::vector<FlagReading> want = a.evaluate(clean), got = b.evaluate(dirty);
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].value, want[k].value) << want[k].flag;
    if (want[k].m3) {
      ASSERT_TRUE(got[k].m3) << want[k].flag;
      EXPECT_NEAR(*got[k].m3, *want[k].m3, 1e-9) << want[k].flag;
    }
  }
}

Cloud small_cloud() {
  Cloud c;
  c.sensor = Origin{1, 2, 3};
  for (int k = 0; k < 100; ++k) c.points.push_back({k * 0.1f, -k * 0.05f, 1.5f + k * 0.01f});
  return c;
}

// Each reading says how much it saw; a rule that asks for more keeps the flag, and says
// why, where the default bound of half would update it.
TEST(FixtureVolumes, AReadingSeenLessThanItsRuleAsksKeepsTheFlag) {
  const Cloud cloud = read_pcd("tests/fixtures/sensing/full_bed.pcd");
  FlagEvaluator lenient(paper_site());
  const FlagReading r = *lenient.evaluate_flag("SENSING_LOADED_FLG", cloud);
  ASSERT_TRUE(r.seen_share);
  EXPECT_NEAR(*r.seen_share, 0.95, 0.01);
  EXPECT_DOUBLE_EQ(r.confidence, *r.seen_share);
  EXPECT_TRUE(r.updated);
  site::Site strict = paper_site();
  for (site::DefaultFlag& f : strict.default_flags) {
    if (f.name == "SENSING_LOADED_FLG") f.rule->min_seen_share = 0.97;
  }
  FlagEvaluator demanding(strict);
  const FlagReading kept = *demanding.evaluate_flag("SENSING_LOADED_FLG", cloud);
  EXPECT_FALSE(kept.updated);
  EXPECT_FALSE(kept.value) << "the last value (false) stands";
  EXPECT_THAT(kept.detail, HasSubstr("the bed is too little seen (95%, under the rule's 97%)"));
}

TEST(Pcd, EveryEncodingReadsBackWithItsViewpoint) {
  for (PcdFormat f : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed}) {
    const fs::path p =
        fs::path(::testing::TempDir()) / ("round_" + std::to_string(int(f)) + ".pcd");
    write_pcd(p, small_cloud(), f);
    const Cloud back = read_pcd(p);
    ASSERT_EQ(back.points.size(), 100u);
    EXPECT_NEAR(back.points[42].x, 4.2f, 1e-5);
    ASSERT_TRUE(back.sensor);
    EXPECT_NEAR(back.sensor->z, 3.0, 1e-6);
  }
}

std::string error_of(const fs::path& p) {
  try {
    (void)read_pcd(p);
  } catch (const SensingError& e) {
    return e.what();
  }
  return "";
}

TEST(Pcd, ASensorFieldSaysWhichSensorSawEachPoint) {
  const fs::path dir = fs::path(::testing::TempDir());
  const std::string header =
      "VERSION 0.7\nFIELDS x y z sensor\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 1\n"
      "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  std::ofstream(dir / "named.pcd") << "# sensors: pole_a pole_b\n"
                                   << header << "1 2 3 1\n4 5 6 0\n";
  const Cloud named = read_pcd(dir / "named.pcd");
  EXPECT_EQ(named.point_sensor, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(named.sensor_names, (std::vector<std::string>{"pole_a", "pole_b"}));
  std::ofstream(dir / "unnamed.pcd") << header << "1 2 3 7\n4 5 6 0\n";
  EXPECT_EQ(read_pcd(dir / "unnamed.pcd").point_sensor, (std::vector<std::uint8_t>{7, 0}));
  std::ofstream(dir / "past.pcd") << "# sensors: pole_a\n" << header << "1 2 3 0\n4 5 6 1\n";
  EXPECT_THAT(error_of(dir / "past.pcd"),
              HasSubstr("past.pcd: point 1: sensor 1.000000 is not the index of a sensor of the 1 "
                        "named"));
  std::ofstream(dir / "half.pcd") << "VERSION 0.7\nFIELDS x y z sensor\nSIZE 4 4 4 4\n"
                                     "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
                                     "DATA ascii\n1 2 3 0.5\n4 5 6 0\n";
  EXPECT_THAT(error_of(dir / "half.pcd"), HasSubstr("point 0: sensor 0.500000"));
  // Written and read back in every format.
  for (PcdFormat f : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed}) {
    write_pcd(dir / "tagged.pcd", named, f);
    const Cloud back = read_pcd(dir / "tagged.pcd");
    EXPECT_EQ(back.point_sensor, named.point_sensor);
    EXPECT_EQ(back.sensor_names, named.sensor_names);
    ASSERT_EQ(back.points.size(), 2u);
    EXPECT_FLOAT_EQ(back.points[1].z, 6.0f);
  }
}

TEST(Pcd, TruncatedAndCorruptFilesAreClearErrors) {
  const fs::path good = fs::path(::testing::TempDir()) / "whole.pcd";
  write_pcd(good, small_cloud(), PcdFormat::kBinary);
  std::string bytes = *common::read_text_file(good);
  const fs::path cut = fs::path(::testing::TempDir()) / "cut.pcd";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 500);
  EXPECT_THAT(error_of(cut), HasSubstr("cut.pcd: truncated: 100 points declared, data for 58"));

  const fs::path z = fs::path(::testing::TempDir()) / "zipped.pcd";
  write_pcd(z, small_cloud(), PcdFormat::kBinaryCompressed);
  std::string zb = *common::read_text_file(z);
  std::ofstream(z, std::ios::binary) << zb.substr(0, zb.size() - 40);
  EXPECT_THAT(error_of(z), HasSubstr("truncated: compressed block"));

  const fs::path junk = fs::path(::testing::TempDir()) / "junk.pcd";
  std::ofstream(junk, std::ios::binary) << "this is not a point cloud\n";
  EXPECT_THAT(error_of(junk), HasSubstr("junk.pcd: not a PCD file"));
  EXPECT_THAT(error_of("no/such.pcd"), HasSubstr("cannot read the file"));

  // Headers PCL's own parser read past and then crashed on (found by fuzz/pcd_fuzzer;
  // both files are in its corpus), and others it would misread.
  const std::string whole = *common::read_text_file(good);
  const auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string b = whole;
    b.replace(b.find(from), from.size(), to);
    const fs::path p = fs::path(::testing::TempDir()) / name;
    std::ofstream(p, std::ios::binary) << b;
    return p;
  };
  EXPECT_THAT(error_of(edited("header_garbled.pcd", "VERSION", "VERSI\xf1\xffON")),
              HasSubstr("header_garbled.pcd: not a PCD file: line 2: 'VERSI??ON'"));
  EXPECT_THAT(error_of(edited("header_width.pcd", "WIDTH 100", "WIDTH 30")),
              HasSubstr("WIDTH x HEIGHT (30 x 1) is not POINTS (100)"));
  EXPECT_THAT(error_of(edited("header_type.pcd", "TYPE F F F", "TYPE F F Q")),
              HasSubstr("TYPE 'Q'"));
  EXPECT_THAT(error_of(edited("header_twice.pcd", "POINTS 100", "POINTS 100\nPOINTS 100")),
              HasSubstr("POINTS comes twice"));
  EXPECT_THAT(error_of(edited("header_tail.pcd", "HEIGHT 1", "HEIGHT 1 x")),
              HasSubstr("'x' after the HEIGHT values"));
  // 1.2 kB claiming 1 GB of points: the old reader allocated it all (2.1 GB, 12 s).
  const fs::path bomb = fs::path(::testing::TempDir()) / "bomb.pcd";
  write_pcd(bomb, small_cloud(), PcdFormat::kBinaryCompressed);
  std::string bb = *common::read_text_file(bomb);
  for (const char* key : {"WIDTH 100\n", "POINTS 100\n"}) {
    const std::string k = key;
    bb.replace(bb.find(k), k.size(), k.substr(0, k.find(' ') + 1) + "90000000\n");
  }
  const std::string data_line = "DATA binary_compressed\n";
  const std::size_t body = bb.find(data_line) + data_line.size();
  const std::uint32_t claimed = 90'000'000u * 12u;
  bb.replace(body + 4, 4, reinterpret_cast<const char*>(&claimed), 4);
  std::ofstream(bomb, std::ios::binary) << bb;
  EXPECT_THAT(error_of(bomb), HasSubstr("cannot hold 1080000000"));
  const fs::path cr = "fuzz/corpus/pcd/crashed_pcl_carriage_return_in_header.pcd";
  EXPECT_NO_THROW((void)read_pcd(cr));
}

// A PCD header names each field's type: clouds written in doubles (survey tools), with
// integer coordinates, or with more than one element to a field read their coordinates.
// PCL's own reader into x-y-z floats leaves any other type at 0 and only warns.
TEST(Pcd, ReadsCoordinatesOfAnyNumericType) {
  const auto header = [](const char* size, const char* type, const char* count) {
    return std::string("VERSION 0.7\nFIELDS x y z\nSIZE ") + size + "\nTYPE " + type + "\nCOUNT " +
           count + "\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n";
  };
  const auto write = [](const std::string& name, const std::string& bytes) {
    const fs::path p = fs::path(::testing::TempDir()) / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  };
  std::string doubles = header("8 8 8", "F F F", "1 1 1");
  for (const double v : {1.25, -6.5, 2.0, 1e6 + 0.5, 3.0, -0.75}) {
    doubles.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  Cloud c = read_pcd(write("numeric_doubles.pcd", doubles));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_FLOAT_EQ(c.points[0].y, -6.5f);
  EXPECT_FLOAT_EQ(c.points[1].x, 1e6f + 0.5f);

  std::string shorts = header("2 2 2", "I I I", "1 1 1");
  for (const std::int16_t v : {3, -4, 5, 300, -301, 0}) {
    shorts.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  c = read_pcd(write("numeric_shorts.pcd", shorts));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_FLOAT_EQ(c.points[1].y, -301.0f);

  std::string longs = header("8 8 8", "I I I", "1 1 1");
  for (const std::int64_t v : {7, 8, 9, -10, 11, 12}) {
    longs.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  c = read_pcd(write("numeric_longs.pcd", longs));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_FLOAT_EQ(c.points[1].x, -10.0f);

  std::string twice = header("4 4 4", "F F F", "1 1 2");  // z, then another float
  for (const float v : {1.0f, 2.0f, 3.0f, 99.0f, 4.0f, 5.0f, 6.0f, 99.0f}) {
    twice.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  c = read_pcd(write("numeric_count_two.pcd", twice));
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_FLOAT_EQ(c.points[1].x, 4.0f);
  EXPECT_FLOAT_EQ(c.points[1].z, 6.0f);
}

TEST(Occupancy, TheWorkAreaMapMarksWhatTheCloudHit) {
  const Cloud cloud = read_pcd("tests/fixtures/sensing/one_bucket.pcd");
  Occupancy map(0.25);
  map.insert(cloud);
  EXPECT_GT(map.leaves(), 1000u);
  const site::Place* loading = paper_site().find_place("loading_site");
  EXPECT_GT(map.occupied_in(loading->zone, 0.5, 3.0), 20u) << "the truck stands there";
  const site::Place* dumping = paper_site().find_place("dumping_site");
  EXPECT_EQ(map.occupied_in(dumping->zone, 0.5, 3.0), 0u) << "the dumping site is clear";
  const fs::path out = fs::path(::testing::TempDir()) / "work_area.bt";
  map.write(out);
  EXPECT_GT(fs::file_size(out), 1000u);
}

}  // namespace
}  // namespace tandem::sensing
