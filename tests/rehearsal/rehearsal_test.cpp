// Rehearsals closed-loop on the twin: the authors' trees unchanged, and a plan of ours
// from instruction to result.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "common/file_io.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "rehearsal/rehearsal.hpp"
#include "site/site_loader.hpp"
#include "tests/rehearsal/sensed_arrival_plan.hpp"

namespace tandem::rehearsal {
namespace {

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

TreeSource read(const std::string& path) { return {path, *common::read_text_file(path)}; }

TEST(Rehearsal, TheAuthorsTreesMoveSoilFromTheMoundToTheDumpingSite) {
  const RehearsalResult r =
      rehearse(paper_site(), {read("tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml"),
                              read("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml")});
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_EQ(r.tree_results.at("excavator"), "SUCCESS");
  EXPECT_EQ(r.tree_results.at("dump_truck"), "SUCCESS");
  ASSERT_EQ(r.loads_m3.at("dump_truck").size(), 1u);
  EXPECT_GT(r.loads_m3.at("dump_truck")[0], 0.7);
  EXPECT_NEAR(r.soil_change_m3.at("dumping_site"), r.loads_m3.at("dump_truck")[0], 1e-6);
  EXPECT_LT(r.soil_change_m3.at("mound"), -0.7);
  EXPECT_NEAR(r.soil_total_end, r.soil_total_start, 1e-9 * r.soil_total_start);
  EXPECT_TRUE(r.events.empty()) << r.events.front().kind << " " << r.events.front().part_a;
}

TEST(Rehearsal, SamePlanSiteAndSeedGiveTheSameRun) {
  const planner::OfflinePlan plan = planner::plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  ASSERT_TRUE(plan.sequence);
  const planner::PlanCheck check = planner::check_plan(*plan.sequence, paper_site());
  const planner::CompileResult trees =
      planner::compile_trees(check.explicit_sequence, paper_site());
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  const RehearsalResult a = rehearse(paper_site(), sources), b = rehearse(paper_site(), sources);
  EXPECT_TRUE(a.success) << a.outcome;
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  ASSERT_EQ(a.flags.size(), b.flags.size());
  for (std::size_t i = 0; i < a.flags.size(); ++i) {
    EXPECT_EQ(a.flags[i].time, b.flags[i].time);
    EXPECT_EQ(a.flags[i].flag, b.flags[i].flag);
  }
  EXPECT_EQ(a.actions.size(), b.actions.size());
}

// Groot2 replays a rehearsal from one FileLogger2 file per tree (executor/btlog.hpp;
// the format itself is read back in tests/executor/btlog_test.cpp).
TEST(Rehearsal, WritesAFileLogger2LogPerTree) {
  const planner::OfflinePlan plan = planner::plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  ASSERT_TRUE(plan.sequence);
  const planner::PlanCheck check = planner::check_plan(*plan.sequence, paper_site());
  const planner::CompileResult trees =
      planner::compile_trees(check.explicit_sequence, paper_site());
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  RehearsalOptions o;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "tandem_rehearsal_btlog_test";
  std::filesystem::remove_all(dir);
  o.btlog_dir = dir.string();
  const RehearsalResult r = rehearse(paper_site(), sources, o);
  EXPECT_TRUE(r.success) << r.outcome;
  ASSERT_EQ(r.btlogs.size(), sources.size());
  std::uintmax_t transitions = 0;
  for (const std::string& f : r.btlogs) {
    const std::optional<std::string> bytes = common::read_text_file(f);
    ASSERT_TRUE(bytes) << f;
    EXPECT_EQ(bytes->substr(0, 18), "BTCPP4-FileLogger2") << f;
    const std::size_t xml =
        static_cast<unsigned char>((*bytes)[19]) |
        static_cast<std::size_t>(static_cast<unsigned char>((*bytes)[20])) << 8 |
        static_cast<std::size_t>(static_cast<unsigned char>((*bytes)[21])) << 16;
    ASSERT_EQ((bytes->size() - 23 - xml - 8) % 9, 0u) << f;
    transitions += (bytes->size() - 23 - xml - 8) / 9;
  }
  EXPECT_GT(transitions, 0u);
  EXPECT_LE(transitions, r.trace_events);  // every status change, no halt of its own
  std::filesystem::remove_all(dir);
}

TEST(Rehearsal, ABrokenPlanFailsForItsReason) {
  // The truck waits for a flag no tree ever sets: the run stalls, and says who waits.
  const planner::OfflinePlan plan = planner::plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  planner::ActionSequence seq = planner::check_plan(*plan.sequence, paper_site()).explicit_sequence;
  for (planner::Step& s : seq.steps) {
    if (s.machine() == "dump_truck" && s.depends_on) {
      planner::FlagExpr never;
      never.kind = planner::FlagExpr::Kind::kCompare;
      never.flag = "DUMPTRUCK_NEVER_SET_FLG";
      never.value = true;
      s.depends_on = never;
      break;
    }
  }
  const planner::CompileResult trees = planner::compile_trees(seq, paper_site());
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  RehearsalOptions o;
  o.stall_s = 30;
  const RehearsalResult r = rehearse(paper_site(), sources, o);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.outcome.find("deadlock: nothing moved for 30 s"), std::string::npos) << r.outcome;
  EXPECT_NE(r.outcome.find("dump_truck waits at"), std::string::npos) << r.outcome;
}

// A tree that resets default flags at its start, as some of the authors' do: refused
// where the site keeps default flags their owner's, rehearsed where the site allows the
// resets, and each reset reported.
TEST(Rehearsal, TreesThatResetDefaultFlagsNeedTheSitesLeave) {
  const std::vector<TreeSource> trees = {
      read("tests/fixtures/ros2-tms-variants/ZX200_resets_sensing_flags.xml"),
      read("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml")};
  RehearsalOptions o;
  o.stall_s = 30;
  const RehearsalResult refused = rehearse(paper_site(), trees, o);
  EXPECT_FALSE(refused.success);
  EXPECT_EQ(refused.tree_results.at("excavator"), "FAILURE");
  EXPECT_TRUE(refused.resets.empty());
  // The refusal says what the site would have to state to allow it.
  bool said = false;
  for (const auto& v : refused.violations)
    said = said || v.detail.find("\"default_flag_resets\": \"allow_false\"") != std::string::npos;
  EXPECT_TRUE(said);
  site::Site lenient = paper_site();
  lenient.machines_reset_default_flags = true;
  const RehearsalResult allowed = rehearse(lenient, trees);
  EXPECT_TRUE(allowed.success) << allowed.outcome;
  ASSERT_EQ(allowed.resets.size(), 2u);
  EXPECT_EQ(allowed.resets[0].flag, "SENSING_ARRIVAL_FLG");
  EXPECT_EQ(allowed.resets[0].writer, "excavator");
  EXPECT_EQ(allowed.resets[1].flag, "SENSING_LOADED_FLG");
  // A machine may reset, never set, a default flag.
  EXPECT_TRUE(lenient.write_refusal("excavator", "SENSING_LOADED_FLG", true));
  EXPECT_FALSE(lenient.write_refusal("excavator", "SENSING_LOADED_FLG", false));
  EXPECT_TRUE(lenient.write_refusal("operator", "SENSING_LOADED_FLG", false));
}

// Scans cast only the rays over what the rules read: every reading, to the last digit
// of its volume, is what scans of every ray give.
TEST(Rehearsal, ScansOfWhatTheRulesReadChangeNoReading) {
  const std::vector<TreeSource> authors = {
      read("tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml"),
      read("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml")};
  RehearsalOptions full;
  full.full_scans = true;
  const RehearsalResult a = rehearse(paper_site(), authors),
                        b = rehearse(paper_site(), authors, full);
  EXPECT_TRUE(a.success) << a.outcome;
  ASSERT_EQ(a.readings.size(), b.readings.size());
  ASSERT_GT(a.readings.size(), 100u);
  for (std::size_t i = 0; i < a.readings.size(); ++i) {
    const SensingReading &x = a.readings[i], &y = b.readings[i];
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.flag, y.flag);
    EXPECT_EQ(x.value, y.value);
    EXPECT_EQ(x.updated, y.updated);
    EXPECT_EQ(x.m3, y.m3) << x.flag << " at " << x.time;
    EXPECT_EQ(x.detail, y.detail);
  }
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
}

// Over the authors' whole scenario, every scan that casts again only the rays near
// what changed gives the points a scan of every ray gives, to the bit (the loop checks
// each one and throws on a difference), and most rays are reused.
TEST(Rehearsal, IncrementalScansEqualFullScansOverAWholeScenario) {
  const std::vector<TreeSource> authors = {
      read("tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml"),
      read("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml")};
  RehearsalOptions checked;
  checked.scan_mode = SensingLoop::ScanMode::kChecked;
  const RehearsalResult r = rehearse(paper_site(), authors, checked);
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_GT(r.scans, 300u);
  EXPECT_LT(r.rays_cast * 5, r.rays_aimed) << r.rays_cast << " of " << r.rays_aimed;
  const RehearsalResult plain = rehearse(paper_site(), authors);
  EXPECT_EQ(plain.sim_time_s, r.sim_time_s);
  EXPECT_EQ(plain.rays_cast, r.rays_cast);
}

void rename_flags(planner::FlagExpr& e, const std::map<std::string, std::string>& names) {
  if (auto it = names.find(e.flag); it != names.end()) e.flag = it->second;
  for (planner::FlagExpr& o : e.operands) rename_flags(o, names);
}

// A plan names its flags as it likes: each machine's tree may write what it writes,
// though no write rule of the site names the flag (the site's rules would let a truck
// write F1_FLG only false).
TEST(Rehearsal, FlagsNamedAsThePlanLikesAreWrittenByTheirOwnTrees) {
  const planner::OfflinePlan plan = planner::plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  ASSERT_TRUE(plan.sequence);
  planner::ActionSequence seq = planner::check_plan(*plan.sequence, paper_site()).explicit_sequence;
  std::map<std::string, std::string> names;
  for (planner::Step& s : seq.steps) {
    for (auto* effects : {&s.on_start, &s.on_done}) {
      for (planner::Effect& e : *effects) {
        if (paper_site().find_default_flag(e.flag) != nullptr) continue;
        names.emplace(e.flag, "F" + std::to_string(names.size() + 1) + "_FLG");
        e.flag = names.at(e.flag);
      }
    }
  }
  for (planner::Step& s : seq.steps) {
    if (s.depends_on) rename_flags(*s.depends_on, names);
  }
  ASSERT_GE(names.size(), 2u);
  const planner::CompileResult trees = planner::compile_trees(seq, paper_site());
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  const RehearsalResult r = rehearse(paper_site(), sources);
  EXPECT_TRUE(r.success) << r.outcome;
  int written = 0;
  for (const FlagChange& c : r.flags) {
    EXPECT_TRUE(c.accepted) << c.flag << "=" << c.value << " by " << c.writer;
    written += c.flag.starts_with("F") && c.accepted;
  }
  EXPECT_GE(written, 2);
}

// Trees that all return SUCCESS over a broken synchronization rule are not a success
// (sensed_arrival_plan.hpp).
TEST(Rehearsal, TreesThatSucceedOverAViolationAreAFailure) {
  const std::vector<TreeSource> sources = test_plans::sensed_arrival_trees(paper_site());
  const RehearsalResult r = rehearse(paper_site(), sources);
  EXPECT_EQ(r.tree_results.at("excavator"), "SUCCESS");
  EXPECT_EQ(r.tree_results.at("dump_truck"), "SUCCESS");
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.front().kind, "truck_moved_near_working_excavator");
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.outcome.find("every tree succeeded, but with 1 synchronization violation"),
            std::string::npos)
      << r.outcome;
  EXPECT_FALSE(r.to_json()["success"].get<bool>());
}

}  // namespace
}  // namespace tandem::rehearsal
