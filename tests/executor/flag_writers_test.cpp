// Who may write which flag, from the trees: a machine writes what its own tree writes,
// with the values written there; default flags stay their owner's, and writers with no
// tree keep the site's rules.

#include "executor/flag_writers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/global_blackboard.hpp"
#include "executor/xml_loader.hpp"
#include "site/site_loader.hpp"

namespace tandem::executor {
namespace {

using ::testing::HasSubstr;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

std::unique_ptr<Tree> tree_of(const std::string& xml) {
  TreeLoadResult r = load_tree_xml(xml, "tree.xml");
  EXPECT_TRUE(r.tree) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
  return std::move(r.tree);
}

std::vector<common::FlagValue> values_of(const TreeFlagWrites& w, const std::string& flag) {
  for (const site::WriteRule& r : w.rules) {
    if (r.patterns == std::vector<std::string>{flag}) {
      EXPECT_TRUE(r.values) << flag;
      return r.values.value_or(std::vector<common::FlagValue>{});
    }
  }
  ADD_FAILURE() << flag << " is not written";
  return {};
}

TEST(FlagWriters, TheAuthorsExcavatorTreeWritesTwoFlags) {
  // The real ZX200 tree of the authors' experiment resets the carrier's arrival flag
  // and sets and clears its own initial-pose flag; nothing else.
  TreeLoadResult loaded = load_tree_file("tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml");
  for (const auto& d : loaded.diagnostics) ADD_FAILURE() << d.format();
  ASSERT_TRUE(loaded.tree);
  const auto& tree = loaded.tree;
  const TreeFlagWrites w = flag_writes(*tree, "excavator");
  EXPECT_TRUE(w.unnamed.empty());
  ASSERT_EQ(w.rules.size(), 2u);
  for (const site::WriteRule& r : w.rules) EXPECT_EQ(r.writer, "excavator");
  EXPECT_THAT(values_of(w, "ZX200_INITIAL_POSE_FLG"),
              ::testing::UnorderedElementsAre(common::FlagValue{false}, common::FlagValue{true}));
  EXPECT_THAT(values_of(w, "MST110CR_ARRIVAL_FLG"),
              ::testing::ElementsAre(common::FlagValue{false}));
}

constexpr const char* kTruckTree = R"(<root BTCPP_format="4" main_tree_to_execute="T">
  <BehaviorTree ID="T"><Sequence>
    <DBWriter input_value="true" mongo_param_name="DUMPTRUCK1_AT_LOADING_SITE_FLG"
              mongo_record_name="GLOBAL_BLACKBOARD"/>
    <DBWriter input_value="{level}" mongo_param_name="BED_LEVEL"
              mongo_record_name="GLOBAL_BLACKBOARD"/>
  </Sequence></BehaviorTree></root>)";

TEST(FlagWriters, AMachineWritesWhatItsTreeWritesAndNothingElse) {
  const auto truck = tree_of(kTruckTree);
  ASSERT_TRUE(truck);
  std::map<std::string, TreeFlagWrites> writes{{"dump_truck", flag_writes(*truck, "dump_truck")}};
  const TreeFlagWrites& w = writes["dump_truck"];
  ASSERT_EQ(w.rules.size(), 2u);
  EXPECT_FALSE(w.rules[1].values);  // its value comes from the blackboard: any value
  const auto permissions = with_tree_writers(paper_site(), writes);
  MemoryGlobalBlackboard bb(permissions.get());
  // A name the site's patterns (DUMPTRUCK_*) do not cover, written by its tree.
  EXPECT_FALSE(bb.write("DUMPTRUCK1_AT_LOADING_SITE_FLG", true, "dump_truck", 1));
  EXPECT_FALSE(bb.write("BED_LEVEL", 0.5, "dump_truck", 1));
  // What its tree never writes: a value, a flag the site's patterns would have let it
  // write, a default flag.
  EXPECT_THAT(bb.write("DUMPTRUCK1_AT_LOADING_SITE_FLG", false, "dump_truck", 2).value_or(""),
              HasSubstr("not the value false"));
  EXPECT_THAT(bb.write("DUMPTRUCK_AT_LOADING_SITE_FLG", true, "dump_truck", 2).value_or(""),
              HasSubstr("no write rule lets 'dump_truck' write DUMPTRUCK_AT_LOADING_SITE_FLG"));
  EXPECT_THAT(bb.write("SENSING_LOADED_FLG", true, "dump_truck", 2).value_or(""),
              HasSubstr("a default flag owned by 'sensing'"));
  // Writers with no tree keep the site's rules: the excavator its EXCAVATOR_*, sensing
  // its default flags, the operator everything.
  EXPECT_FALSE(bb.write("EXCAVATOR_LOADED_FLG", true, "excavator", 3));
  EXPECT_FALSE(bb.write("SENSING_LOADED_FLG", true, "sensing", 3));
  EXPECT_FALSE(bb.write("DUMPTRUCK_AT_LOADING_SITE_FLG", true, "operator", 3));
}

TEST(FlagWriters, AFlagNamedFromTheBlackboardKeepsTheSitesRules) {
  const auto tree = tree_of(R"(<root BTCPP_format="4" main_tree_to_execute="T">
    <BehaviorTree ID="T"><DBWriter input_value="true" mongo_param_name="{which}"
      mongo_record_name="GLOBAL_BLACKBOARD"/></BehaviorTree></root>)");
  ASSERT_TRUE(tree);
  std::map<std::string, TreeFlagWrites> writes{{"dump_truck", flag_writes(*tree, "dump_truck")}};
  ASSERT_EQ(writes["dump_truck"].unnamed.size(), 1u);
  EXPECT_THAT(writes["dump_truck"].unnamed[0], HasSubstr("DBWriter"));
  const auto permissions = with_tree_writers(paper_site(), writes);
  MemoryGlobalBlackboard bb(permissions.get());
  EXPECT_FALSE(bb.write("DUMPTRUCK_AT_LOADING_SITE_FLG", true, "dump_truck", 1));
  EXPECT_TRUE(bb.write("EXCAVATOR_LOADED_FLG", true, "dump_truck", 1));
}

}  // namespace
}  // namespace tandem::executor
