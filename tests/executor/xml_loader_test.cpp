#include "executor/xml_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tree_runner.hpp"

namespace tandem::executor::testing {
namespace {

using ::testing::HasSubstr;

std::string load_error(const std::string& xml) {
  TreeLoadResult r = load_tree_xml(xml, "bad.xml");
  EXPECT_FALSE(r.tree) << xml;
  EXPECT_EQ(r.diagnostics.size(), 1u);
  return r.diagnostics.empty() ? "" : r.diagnostics[0].format();
}

TEST(XmlLoader, BothAuthorsTreesLoadUnchanged) {
  for (const char* f : {"tests/fixtures/ros2-tms/0818_155923_ZX200_BT_formed.xml",
                        "tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml"}) {
    TreeLoadResult r = load_tree_file(f);
    ASSERT_TRUE(r.tree) << (r.diagnostics.empty() ? f : r.diagnostics[0].format());
    EXPECT_EQ(r.tree->dialect(), Dialect::kRos2Tms);
    // uids are the pre-order positions, from 1.
    for (std::size_t i = 0; i < r.tree->nodes().size(); ++i) {
      EXPECT_EQ(r.tree->nodes()[i]->uid(), static_cast<int>(i) + 1);
    }
  }
}

TEST(XmlLoader, LocatedErrors) {
  EXPECT_THAT(load_error("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n"
                         "<AlwaysSucess/>\n</Sequence></BehaviorTree></root>"),
              HasSubstr("bad.xml:4: error: M/Sequence/AlwaysSucess: unknown node 'AlwaysSucess'; "
                        "did you mean 'AlwaysSuccess'?"));
  EXPECT_THAT(load_error(v4("<Sequence>\n<Delay><AlwaysSuccess/></Delay></Sequence>")),
              HasSubstr(":2: error: Main/Sequence/Delay: Delay is missing its required port "
                        "'delay_msec'"));
  EXPECT_THAT(load_error(v4("<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>")),
              HasSubstr("Inverter takes 1 child node, found 2"));
  EXPECT_THAT(load_error(v4("<Sequence/>")), HasSubstr("Sequence takes at least 1 child nodes"));
  EXPECT_THAT(load_error(v4("<SubTree ID=\"Nope\"/>")), HasSubstr("SubTree 'Nope' is not defined"));
  EXPECT_THAT(load_error(v4("<Sleep msec=\"1\" msce=\"2\"/>")),
              HasSubstr("Sleep has no port 'msce' (ports: msec)"));
  EXPECT_THAT(load_error(v4("<Script code=\"a := \"/>")),
              HasSubstr("Main/Script: column 6: expected a value"));
  EXPECT_THAT(load_error(v4("<AlwaysSuccess _skipIf=\"(\"/>")), HasSubstr("_skipIf: column 2"));
  EXPECT_THAT(load_error("<root><BehaviorTree ID=\"A\"><SubTree ID=\"A\"/></BehaviorTree></root>"),
              HasSubstr("SubTree 'A' includes itself"));
  EXPECT_THAT(load_error("<root>\n<BehaviorTree ID=\"A\"><Sequence>"), HasSubstr("invalid XML"));
  EXPECT_THAT(load_error("<tree/>"), HasSubstr("the document element must be <root>"));
  EXPECT_THAT(load_error("<root><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
                         "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>"),
              HasSubstr("several BehaviorTrees and no main_tree_to_execute"));
  EXPECT_THAT(load_error(v3("<Action ID=\"LeafNodeZx200\" model_name=\"zx200\" "
                            "record_name=\"initial_pose\" subtask_name=\"subtask_fly\"/>")),
              HasSubstr("unknown subtask_name 'subtask_fly'"));
  EXPECT_THAT(load_error(v3("<Action ID=\"ConditionalExpression\" "
                            "conditional_expression=\"A == \"/>")),
              HasSubstr("conditional_expression 'A == ': expression ends too early"));
}

// Literal port values of the wrong type are refused when the tree loads, not at the
// first tick (a {key} is read when ticked).
TEST(XmlLoader, PortTypesAreCheckedWhenTheTreeLoads) {
  EXPECT_THAT(load_error(v4("<Repeat num_cycles=\"abc\"><AlwaysSuccess/></Repeat>")),
              HasSubstr("a type mismatch at Main/Repeat, port num_cycles: expected int, got "
                        "\"abc\""));
  EXPECT_THAT(load_error(v4("<Sequence>\n<Delay delay_msec=\"-5\"><AlwaysSuccess/></Delay>"
                            "</Sequence>")),
              HasSubstr(":2: error: a type mismatch at Main/Sequence/Delay, port delay_msec: "
                        "expected unsigned"));
  EXPECT_THAT(load_error(v4("<RunOnce then_skip=\"yes\"><AlwaysSuccess/></RunOnce>")),
              HasSubstr("port then_skip: expected bool, got \"yes\""));
  EXPECT_THAT(load_error(v4("<Precondition if=\"a\" else=\"MAYBE\"><AlwaysSuccess/>"
                            "</Precondition>")),
              HasSubstr("port else: expected NodeStatus"));
  for (const char* fine : {"<Repeat num_cycles=\"{n}\"><AlwaysSuccess/></Repeat>",
                           "<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>",
                           "<RunOnce then_skip=\"False\"><AlwaysSuccess/></RunOnce>"}) {
    EXPECT_TRUE(load_tree_xml(v4(fine), "ok.xml").tree) << fine;
  }
}

TEST(XmlLoader, NestedSubTreeRemappingAndAutoremap) {
  TreeRunner r(
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
      "<BehaviorTree ID=\"Main\"><Sequence>"
      "  <Script code=\"value := 10\"/>"
      "  <SubTree ID=\"Outer\" input=\"{value}\" result=\"{answer}\"/>"
      "</Sequence></BehaviorTree>"
      "<BehaviorTree ID=\"Outer\">"
      "  <SubTree ID=\"Inner\" x=\"{input}\" y=\"{result}\" k=\"2\"/>"
      "</BehaviorTree>"
      "<BehaviorTree ID=\"Inner\"><Sequence>"
      "  <Script code=\"y := x * k\"/>"
      "  <SubTree ID=\"Auto\" _autoremap=\"true\"/>"
      "</Sequence></BehaviorTree>"
      "<BehaviorTree ID=\"Auto\"><Script code=\"seen := x; _private := 1\"/></BehaviorTree>"
      "</root>");
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("answer"), Value{20.0});
  // Remapped keys reach the root; the subtrees' own keys do not.
  EXPECT_FALSE(r.tree().blackboard().contains("x"));
  EXPECT_FALSE(r.tree().blackboard().contains("seen"));
  EXPECT_FALSE(r.tree().blackboard().contains("_private"));
}

TEST(XmlLoader, SubstitutionSwapsMatchingNodes) {
  LoadOptions options;
  options.substitutions = {{"LeafNode*", "TestAction:running_ticks=2"}};
  TreeLoadResult r =
      load_tree_file("tests/fixtures/ros2-tms/0818_155923_MST110CR_BT_formed.xml", options);
  ASSERT_TRUE(r.tree);
  int test_actions = 0;
  for (TreeNode* n : r.tree->nodes()) test_actions += n->config().id == "TestAction";
  EXPECT_EQ(test_actions, 4);
}

TEST(XmlLoader, GenericV3TagsAndV4CompactFormBuildTheSameTree) {
  TreeRunner a(
      v3("<Control ID=\"Sequence\"><Action ID=\"AlwaysSuccess\"/>"
         "<Condition ID=\"AlwaysSuccess\"/></Control>"));
  TreeRunner b(v4("<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(a.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(b.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(a.take(), b.take());
}

}  // namespace
}  // namespace tandem::executor::testing
