// Trees lifted into the verifier's model: the authors' trees show the race DESIGN.md
// describes; our own compiled trees verify exactly as the plans they came from.

#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/tree_lifter.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

const site::Site& site_file(const char* path) {
  static std::map<std::string, site::Site> sites;
  auto it = sites.find(path);
  if (it == sites.end()) it = sites.emplace(path, *site::load_site_file(path).site).first;
  return it->second;
}

TreeSource read(const std::string& path) { return {path, *common::read_text_file(path)}; }

TEST(TreeLifter, TheAuthorsTreesHaveTheReleaseRace) {
  const site::Site& site = site_file("assets/sites/paper_site.json");
  std::vector<common::Diagnostic> diagnostics;
  const PlanModel model =
      lift_trees({read("tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml"),
                  read("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml")},
                 site, diagnostics);
  ASSERT_TRUE(diagnostics.empty()) << diagnostics[0].format();
  // Excavator: initial pose, load, initial pose; truck: in, out, dump.
  std::vector<ModelSkill> skills;
  for (const ModelStep& s : model.steps) skills.push_back(s.skill);
  EXPECT_THAT(skills,
              ::testing::ElementsAre(ModelSkill::kInitialPose, ModelSkill::kExcavateAndRelease,
                                     ModelSkill::kInitialPose, ModelSkill::kMove, ModelSkill::kMove,
                                     ModelSkill::kDumpSoil));
  EXPECT_EQ(model.steps[1].place, "mound");
  EXPECT_EQ(model.steps[1].release_place, "loading_site");
  EXPECT_EQ(model.steps[4].place, "dumping_site");
  EXPECT_FALSE(model.initial_writes.empty()) << "both trees reset flags as they start";

  const VerifyReport r = verify_model(model, site);
  std::vector<const Finding*> races;
  for (const Finding& f : r.findings) {
    if (f.kind == Finding::Kind::kRace) races.push_back(&f);
  }
  ASSERT_EQ(races.size(), 1u);
  EXPECT_THAT(races[0]->message, HasSubstr("SENSING_LOADED_FLG==false"));
  EXPECT_THAT(races[0]->message, HasSubstr("ZX200_BT_formed.xml"));
  EXPECT_THAT(races[0]->counter_example.back(), HasSubstr("SENSING_LOADED_FLG=true"));
  // The race's other side: under 3.8 the excavator's tree sees its release end only
  // while the gate holds, so if sensing reports the load first it waits for ever. The
  // twin's trees finish only because sensing is late. Nothing else is wrong with them.
  for (const Finding& f : r.findings) {
    if (f.kind == Finding::Kind::kRace || !f.error) continue;
    EXPECT_EQ(f.kind, Finding::Kind::kDeadlock) << f.message;
    EXPECT_THAT(f.message, HasSubstr("excavator waits to end step 2"));
    bool sensed_first = false;
    for (const std::string& line : f.counter_example)
      sensed_first =
          sensed_first || line.find("sensing sees SENSING_LOADED_FLG=true") != std::string::npos;
    EXPECT_TRUE(sensed_first) << ::testing::PrintToString(f.counter_example);
  }
}

// The compiler's trees lifted back are their plan: the same steps, interleavings and
// work, in both dialects. Runs of ungated steps with no flag between them (three digs
// in a row, a drive then a dig) are as many steps as the plan has, not one.
TEST(TreeLifter, CompiledTreesVerifyAsTheirPlanInBothDialects) {
  const struct {
    const char* site;
    const char* instruction;
  } cases[] = {
      {"assets/sites/two_trucks.json",
       "Use two dump trucks to excavate and transport soil a total of four times. Load soil onto "
       "each dump truck twice per trip."},
      {"assets/sites/paper_site.json",
       "Excavate the soil three times and put it at the temporary site."},
      {"assets/sites/paper_site.json",
       "Dig once and put it at the temporary storage, then level the leveling area and return "
       "to the initial position."},
      {"assets/sites/three_carriers.json",
       "Fill every carrier with two buckets and send each one to the tipping area."},
  };
  for (const auto& c : cases) {
    const site::Site& site = site_file(c.site);
    const OfflinePlan plan = plan_offline(c.instruction, site);
    ASSERT_TRUE(plan.sequence) << c.instruction;
    const PlanCheck check = check_plan(*plan.sequence, site);
    std::vector<common::Diagnostic> diagnostics;
    const VerifyReport of_plan =
        verify_model(model_of_plan(check.explicit_sequence, site, "", diagnostics), site);
    ASSERT_TRUE(of_plan.work) << c.instruction;
    for (TreeDialect dialect : {TreeDialect::kBtcpp4, TreeDialect::kRos2Tms}) {
      CompileOptions options;
      options.dialect = dialect;
      const CompileResult trees = compile_trees(check.explicit_sequence, site, options);
      std::vector<TreeSource> sources;
      for (const CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
      const PlanModel lifted = lift_trees(sources, site, diagnostics);
      ASSERT_TRUE(diagnostics.empty()) << diagnostics[0].format();
      ASSERT_EQ(lifted.steps.size(), check.explicit_sequence.steps.size()) << c.instruction;
      const VerifyReport of_trees = verify_model(lifted, site);
      EXPECT_TRUE(of_trees.ok()) << c.instruction;
      ASSERT_TRUE(of_trees.work) << c.instruction;
      EXPECT_EQ(of_trees.work->text(), of_plan.work->text()) << c.instruction;
      if (dialect == TreeDialect::kBtcpp4) {
        EXPECT_EQ(of_trees.states, of_plan.states) << "the same interleavings: " << c.instruction;
      }
    }
  }
}

TEST(TreeLifter, BrokenTreesAreDiagnosticsWithFileAndLine) {
  const site::Site& site = site_file("assets/sites/paper_site.json");
  std::vector<common::Diagnostic> d;
  (void)lift_trees({{"bad.xml", "<root>\n<BehaviorTree ID='x'>\n</root>"}}, site, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "bad.xml");
  EXPECT_THAT(d[0].message, HasSubstr("invalid XML"));
  d.clear();
  (void)lift_trees(
      {{"nobody.xml",
        "<root BTCPP_format='4' main_tree_to_execute='T'><BehaviorTree ID='T'><Sequence>"
        "<MachineCommand model_name='pc200' record_name='x' command='swing'/></Sequence>"
        "</BehaviorTree></root>"}},
      site, d);
  ASSERT_FALSE(d.empty());
  EXPECT_THAT(d[0].message, HasSubstr("no machine of model 'pc200'"));
  d.clear();
  (void)lift_trees(
      {{"gate.xml",
        "<root main_tree_to_execute='T'><BehaviorTree ID='T'><ReactiveSequence>"
        "<RetryUntilSuccessful num_attempts='-1'><Sequence>"
        "<Action ID='ConditionalExpression' conditional_expression='A == == true'/>"
        "</Sequence></RetryUntilSuccessful>"
        "<Action ID='LeafNodeMst110cr' model_name='mst110cr_2' record_name='LOAD_PATH' "
        "subtask_name='st_mst110cr_follow_waypoints'/></ReactiveSequence></BehaviorTree></root>"}},
      site, d);
  ASSERT_FALSE(d.empty());
  // The executor would not load it: its own parser names the gate's node and the error.
  EXPECT_THAT(d[0].message, HasSubstr("T/ReactiveSequence/RetryUntilSuccessful/Sequence/"
                                      "ConditionalExpression: conditional_expression "
                                      "'A == == true': expected a key or a value"));
  d.clear();
  // Nor a node the executor does not have, or a port its node does not take.
  (void)lift_trees({{"unknown.xml",
                     "<root BTCPP_format='4' main_tree_to_execute='T'><BehaviorTree ID='T'>"
                     "<Sequence><Teleport/></Sequence></BehaviorTree></root>"}},
                   site, d);
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].file, "unknown.xml");
  EXPECT_THAT(d[0].message, HasSubstr("Teleport"));
}

// The gate is read as the executor evaluates it: its local keys are the readers'
// output ports, so a reader that renames the flag still gates on the flag.
TEST(TreeLifter, GateKeysAreTheReadersOutputPorts) {
  const site::Site& site = site_file("assets/sites/paper_site.json");
  const auto tree = [](const std::string& condition) {
    return "<root main_tree_to_execute='T'><BehaviorTree ID='T'><ReactiveSequence>"
           "<RetryUntilSuccessful num_attempts='-1'><Sequence>"
           "<Action ID='BlackboardValueReaderMongo' mongo_param_name='SENSING_LOADED_FLG' "
           "mongo_record_name='GLOBAL_BLACKBOARD' output_port='loaded'/>"
           "<Action ID='ConditionalExpression' conditional_expression='" +
           condition +
           "'/></Sequence></RetryUntilSuccessful>"
           "<Action ID='LeafNodeMst110cr' model_name='mst110cr_2' record_name='LOAD_PATH' "
           "subtask_name='st_mst110cr_follow_waypoints'/></ReactiveSequence></BehaviorTree>"
           "</root>";
  };
  std::vector<common::Diagnostic> d;
  const PlanModel model = lift_trees({{"t.xml", tree("loaded == True")}}, site, d);
  ASSERT_TRUE(d.empty()) << d[0].message;
  ASSERT_EQ(model.steps.size(), 1u);
  ASSERT_TRUE(model.steps[0].gate);
  EXPECT_EQ(model.steps[0].gate->flag, "SENSING_LOADED_FLG");
  EXPECT_EQ(model.steps[0].gate->value, common::FlagValue{true});

  // The flag's own name is not a key of this tree: the executor reads it as "".
  (void)lift_trees({{"t.xml", tree("SENSING_LOADED_FLG == true")}}, site, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_THAT(d[0].message, HasSubstr("it reads local key 'SENSING_LOADED_FLG', which no "
                                      "reader in the gate fills; no verdict"));
}

// A node the model cannot follow gets no verdict: the lifter names it and where it is,
// rather than walking it as a sequence (a Fallback's alternatives would become steps
// run one after another, a Repeat's body would run once).
TEST(TreeLifter, NodesItCannotModelAreNamedWithTheirPathAndGiveNoVerdict) {
  const site::Site& site = site_file("assets/sites/paper_site.json");
  const std::string move =
      "<MachineCommand model_name='mst110cr_2' record_name='LOAD_PATH' "
      "command='follow_waypoints'/>";
  const struct {
    const char* body;
    const char* expected;
  } cases[] = {
      {"<Fallback>%</Fallback>", "cannot model Fallback at T/Sequence/Fallback"},
      {"<Repeat num_cycles='3'>%</Repeat>", "cannot model Repeat at T/Sequence/Repeat"},
      {"<Parallel>%</Parallel>", "cannot model Parallel at T/Sequence/Parallel"},
      {"<SubTree ID='Other'/>%", "cannot model SubTree at T/Sequence/SubTree"},
      {"<Inverter>%</Inverter>", "cannot model Inverter at T/Sequence/Inverter"},
      {"<Sequence _skipIf='x == 1'>%</Sequence>",
       "cannot model Sequence at T/Sequence/Sequence: its pre/post condition _skipIf"},
      {"<ReactiveSequence><AlwaysSuccess/>%</ReactiveSequence>",
       "a ReactiveSequence whose first child is not a flag gate"},
      {"<KeepRunningUntilFlgup key='DONE'><Sequence>%</Sequence></KeepRunningUntilFlgup>",
       "a loop whose body never sets its key"},
  };
  for (const auto& c : cases) {
    std::string body = c.body;
    body.replace(body.find('%'), 1, move);
    std::vector<common::Diagnostic> d;
    (void)lift_trees({{"t.xml",
                       "<root BTCPP_format='4' main_tree_to_execute='T'>"
                       "<BehaviorTree ID='T'><Sequence>" +
                           body +
                           "</Sequence></BehaviorTree>"
                           "<BehaviorTree ID='Other'><AlwaysSuccess/></BehaviorTree></root>"}},
                     site, d);
    ASSERT_FALSE(d.empty()) << c.body;
    EXPECT_TRUE(common::has_errors(d)) << c.body;
    EXPECT_THAT(d[0].message, HasSubstr(c.expected)) << c.body;
    EXPECT_THAT(d[0].message, HasSubstr("no verdict")) << c.body;
  }
  // The authors' loop, whose body sets its key at the end, is modelled (once).
  std::vector<common::Diagnostic> d;
  (void)lift_trees({{"t.xml",
                     "<root BTCPP_format='4' main_tree_to_execute='T'>"
                     "<BehaviorTree ID='T'><KeepRunningUntilFlgup key='DONE'><Sequence>" +
                         move +
                         "<SetLocalBlackboard output_key='DONE' value='true'/>"
                         "</Sequence></KeepRunningUntilFlgup></BehaviorTree></root>"}},
                   site, d);
  EXPECT_FALSE(common::has_errors(d)) << (d.empty() ? "" : d[0].format());
}

}  // namespace
}  // namespace tandem::planner
