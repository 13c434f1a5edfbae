#include "planner/compile/bt_compiler.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/file_io.hpp"
#include "executor/xml_loader.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"
#include "tests/planner/scripted_site.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

site::Site paper_site() { return *site::load_site_file("assets/sites/paper_site.json").site; }

ActionSequence explicit_plan(const std::string& text, const site::Site& site) {
  ParseResult r = parse_action_sequence(text);
  EXPECT_TRUE(r.sequence);
  PlanCheck c = check_plan(*r.sequence, site);
  for (const auto& d : c.diagnostics) {
    if (d.severity == common::Severity::kError) ADD_FAILURE() << d.format();
  }
  return c.explicit_sequence;
}

std::string fig3() { return *common::read_text_file("assets/plans/paper_fig3.plan"); }

class BothDialects : public ::testing::TestWithParam<TreeDialect> {};

TEST_P(BothDialects, PaperExampleCompilesToTreesThatLoad) {
  const site::Site site = paper_site();
  CompileOptions options;
  options.dialect = GetParam();
  CompileResult r = compile_trees(explicit_plan(fig3(), site), site, options);
  for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
  ASSERT_EQ(r.trees.size(), 2u);
  EXPECT_EQ(r.trees[0].machine, "excavator");
  EXPECT_EQ(r.trees[1].machine, "dump_truck");
  for (const CompiledTree& t : r.trees) {
    executor::TreeLoadResult loaded = executor::load_tree_xml(t.xml, t.machine);
    ASSERT_TRUE(loaded.tree) << t.xml;
    EXPECT_EQ(t.node_count, static_cast<int>(loaded.tree->nodes().size()));
    EXPECT_EQ(loaded.tree->dialect(), GetParam() == TreeDialect::kRos2Tms
                                          ? executor::Dialect::kRos2Tms
                                          : executor::Dialect::kBtcpp4);
  }
}

// The compiled trees run together to completion on scripted machines, with sensing
// reporting the truck's arrival once its drive has ended.
TEST_P(BothDialects, CompiledPaperExampleRunsToCompletion) {
  const site::Site site = paper_site();
  CompileOptions options;
  options.dialect = GetParam();
  options.human_gates = true;
  CompileResult r = compile_trees(explicit_plan(fig3(), site), site, options);
  ASSERT_EQ(r.trees.size(), 2u);
  testing::ScriptedSite run(site, r.trees);
  const hal::ScriptedMachine& mst = run.machine("dump_truck");
  while (run.clock.now() < 300 && !run.runner.step()) {
    const bool arrived =
        !mst.received().empty() && mst.status(1).state == hal::CommandState::kSucceeded;
    if (arrived) run.sense("SENSING_ARRIVAL_FLG", true);
    run.clock.advance(0.1);
  }
  const auto& runner = run.runner;
  const hal::ScriptedMachine& zx200 = run.machine("excavator");
  EXPECT_EQ(runner.result(0), executor::NodeStatus::kSuccess);
  EXPECT_EQ(runner.result(1), executor::NodeStatus::kSuccess);
  // initial_pose; then excavate_and_release: plan, dig, two hold poses, plan, release pose, open.
  std::vector<std::string> commands;
  for (const hal::Command& c : zx200.received()) {
    commands.push_back(std::string(hal::command_name(c.body)) + (c.plan_only ? "?" : ""));
  }
  EXPECT_THAT(commands, ::testing::ElementsAre("change_pose", "excavate?", "excavate",
                                               "change_pose", "change_pose", "change_pose?",
                                               "change_pose", "release_bucket"));
}

INSTANTIATE_TEST_SUITE_P(Dialects, BothDialects,
                         ::testing::Values(TreeDialect::kBtcpp4, TreeDialect::kRos2Tms),
                         [](const auto& p) {
                           return std::string(p.param == TreeDialect::kBtcpp4 ? "btcpp4"
                                                                              : "ros2tms");
                         });

TEST(BtCompiler, RosTmsOutputHasTheShapeOfTheAuthorsTrees) {
  const site::Site site = paper_site();
  CompileOptions options;
  options.dialect = TreeDialect::kRos2Tms;
  const CompileResult r = compile_trees(explicit_plan(fig3(), site), site, options);
  ASSERT_EQ(r.trees.size(), 2u);
  const std::string& x = r.trees[0].xml;
  EXPECT_THAT(x, HasSubstr("<root main_tree_to_execute=\"excavator_BT\">"));
  EXPECT_THAT(x, HasSubstr("<Decorator ID=\"KeepRunningUntilFlgup\" key=\"TERMINATE_FLG\">"));
  EXPECT_THAT(x, HasSubstr("subtask_name=\"subtask_zx200_excavate_simple_plan\""));
  EXPECT_THAT(
      x,
      HasSubstr("record_name=\"target_release_pose\" subtask_name=\"subtask_zx200_change_pose\""));
  EXPECT_THAT(x, HasSubstr("conditional_expression=\"DUMPTRUCK_AT_LOADING_SITE_FLG == true and "
                           "SENSING_ARRIVAL_FLG == true\""));
  EXPECT_THAT(x, HasSubstr("<TreeNodesModel>"));
}

TEST(BtCompiler, MissingRecordsAndPathsAreErrorsThatNameThem) {
  site::Site site = paper_site();
  for (site::Place& p : site.places) {
    if (p.name == "mound") p.records.erase("excavate");
  }
  const ActionSequence plan = explicit_plan(fig3(), paper_site());
  CompileResult r = compile_trees(plan, site, {}, "fig3.plan");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_THAT(r.diagnostics[0].format(),
              HasSubstr("fig3.plan:3:1: error: step 3 (excavate_and_release): place 'mound' has no "
                        "'excavate' record for excavator standing at excavation_point_1"));
  EXPECT_TRUE(r.trees.empty());

  const site::Site full = paper_site();
  CompileResult no_path =
      compile_trees(explicit_plan("1. move(dump_truck, temporary_site)\n", full), full, {}, "p");
  ASSERT_FALSE(no_path.diagnostics.empty());
  EXPECT_THAT(no_path.diagnostics[0].message,
              HasSubstr("the site has no path for dump_truck from parking to temporary_site"));
}

TEST(BtCompiler, ConditionalExpressionPushesNotDownToComparisons) {
  const auto expr = [](const std::string& text) {
    ParseResult r = parse_action_sequence("1. dump_soil(dump_truck) depends_on " + text + "\n");
    return conditional_expression_text(*r.sequence->steps[0].depends_on);
  };
  EXPECT_EQ(expr("A==true and B"), "A == true and B == true");
  EXPECT_EQ(expr("not (A and B==false)"), "A != true or B != false");
  EXPECT_EQ(expr("(A or B) and not C"), "(A == true or B == true) and C != true");
  EXPECT_EQ(expr("not not A!=3"), "A != 3");
  EXPECT_EQ(expr("S==\"x\""), "S == 'x'");
}

TEST(BtCompiler, TwoTrucksGetOneTreeEach) {
  const site::Site site = *site::load_site_file("assets/sites/two_trucks.json").site;
  const ActionSequence plan = explicit_plan(
      "1. move(dump_truck_1, loading_site) on_done DUMPTRUCK_1_AT_LOADING_SITE_FLG=true\n"
      "2. excavate_and_release(excavator, mound, dump_truck_1) depends_on "
      "DUMPTRUCK_1_AT_LOADING_SITE_FLG==true on_done EXCAVATOR_LOADED_TRUCK_1_FLG=true\n"
      "3. move(dump_truck_1, dumping_site) depends_on EXCAVATOR_LOADED_TRUCK_1_FLG==true\n"
      "4. move(dump_truck_2, loading_site) depends_on EXCAVATOR_LOADED_TRUCK_1_FLG==true\n\n"
      "DUMPTRUCK_1_AT_LOADING_SITE_FLG: True when dump truck 1 is at the loading site.\n"
      "EXCAVATOR_LOADED_TRUCK_1_FLG: True when the excavator has loaded dump truck 1.\n",
      site);
  CompileResult r = compile_trees(plan, site);
  for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
  ASSERT_EQ(r.trees.size(), 3u);
  EXPECT_EQ(r.trees[2].machine, "dump_truck_2");
  EXPECT_THAT(r.trees[2].xml, HasSubstr("model_name=\"mst110cr_2\" record_name=\"LOAD_PATH\""));
}

}  // namespace
}  // namespace tandem::planner
