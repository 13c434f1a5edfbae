// Literal port values against their types, as BehaviorTree.CPP 4.10's convertFromString
// decides (src/basic_types.cpp for scalars and std::vector<T>, loop_node.h for
// SharedQueue<T>), and the loader refusing a mismatch with the node's path and port.
#include "executor/port_types.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "executor/xml_loader.hpp"
#include "tree_runner.hpp"

namespace tandem::executor::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Optional;

TEST(PortTypes, ScalarsConvertAsTheNodesReadThem) {
  EXPECT_EQ(literal_type_error("int", "-3"), std::nullopt);
  EXPECT_THAT(literal_type_error("int", "abc"), Optional(std::string("not an integer")));
  EXPECT_THAT(literal_type_error("unsigned", "-1"), Optional(HasSubstr("non-negative")));
  EXPECT_EQ(literal_type_error("double", "2.5"), std::nullopt);
  EXPECT_THAT(literal_type_error("double", "2.5m"), Optional(HasSubstr("number")));
  // convertFromString<bool>: 0, 1, true/True/TRUE, false/False/FALSE, nothing else.
  for (const char* b : {"0", "1", "true", "True", "TRUE", "false", "False", "FALSE"})
    EXPECT_EQ(literal_type_error("bool", b), std::nullopt) << b;
  EXPECT_TRUE(literal_type_error("bool", "yes").has_value());
  EXPECT_EQ(literal_type_error("NodeStatus", "SKIPPED"), std::nullopt);
  EXPECT_TRUE(literal_type_error("NodeStatus", "DONE").has_value());
  // Text and types of the user's own are the node's business.
  EXPECT_EQ(literal_type_error("std::string", "anything"), std::nullopt);
  EXPECT_EQ(literal_type_error("Pose2D", "1;2;x"), std::nullopt);
}

TEST(PortTypes, VectorsSplitOnSemicolonsOrReadJsonAfterThePrefix) {
  EXPECT_EQ(literal_type_error("std::vector<int>", "1;2;3"), std::nullopt);
  // splitString leaves a trailing empty piece out, but not an inner one.
  EXPECT_EQ(literal_type_error("std::vector<int>", "1;2;"), std::nullopt);
  EXPECT_THAT(literal_type_error("std::vector<int>", "1;;3"),
              Optional(std::string("element 2, '', is not an integer")));
  EXPECT_THAT(literal_type_error("std::vector<double>", "1.5;x"),
              Optional(std::string("element 2, 'x', is not a number")));
  EXPECT_EQ(literal_type_error("std::vector<std::string>", "a;b"), std::nullopt);
  // Groot2 writes demangled names with the allocator.
  EXPECT_THAT(literal_type_error("std::vector<int, std::allocator<int> >", "1;b"),
              Optional(HasSubstr("element 2")));
  EXPECT_EQ(literal_type_error("std::vector<int>", "json:[1, 2, 3]"), std::nullopt);
  EXPECT_EQ(literal_type_error("std::vector<std::string>", "json:[\"a;b\", \"c\"]"), std::nullopt);
  EXPECT_THAT(literal_type_error("std::vector<int>", "json:[1, 2.5]"),
              Optional(std::string("element 2, 2.5, is not an integer")));
  EXPECT_THAT(literal_type_error("std::vector<bool>", "json:[true, 1]"),
              Optional(HasSubstr("element 2, 1, is not a bool")));
  EXPECT_THAT(literal_type_error("std::vector<int>", "json:{\"a\": 1}"),
              Optional(HasSubstr("not an array")));
  EXPECT_THAT(literal_type_error("std::vector<int>", "json:[1,"), Optional(HasSubstr("not JSON")));
}

TEST(PortTypes, QueuesHaveNoJsonForm) {
  EXPECT_EQ(literal_type_error("SharedQueue<int>", "4;5"), std::nullopt);
  EXPECT_EQ(literal_type_error("std::shared_ptr<std::deque<int> >", "4;5"), std::nullopt);
  // convertFromString<SharedQueue<int>> splits "json:[1]" and fails on its first piece.
  EXPECT_THAT(literal_type_error("SharedQueue<int>", "json:[1]"),
              Optional(HasSubstr("element 1, 'json:[1]'")));
  EXPECT_EQ(literal_type_error("SharedQueue<std::string>", "json:[1]"), std::nullopt);
}

std::string load_error(const std::string& xml) {
  TreeLoadResult r = load_tree_xml(xml, "typed.xml");
  EXPECT_FALSE(r.tree) << xml;
  return r.diagnostics.empty() ? "" : r.diagnostics[0].format();
}

TEST(PortTypes, TheLoaderRefusesAQueueElementOfTheWrongType) {
  EXPECT_THAT(load_error(v4("<LoopInt queue=\"1;two;3\" value=\"{v}\"><AlwaysSuccess/>"
                            "</LoopInt>")),
              HasSubstr("a type mismatch at Main/LoopInt, port queue: expected SharedQueue<int>, "
                        "got \"1;two;3\": element 2, 'two', is not an integer"));
  EXPECT_TRUE(load_tree_xml(v4("<LoopDouble queue=\"1;2.5\" value=\"{v}\"><AlwaysSuccess/>"
                               "</LoopDouble>"),
                            "ok.xml")
                  .tree);
}

// A TreeNodesModel's port types are checked as the registered ones are, and the message
// says the type came from the model.
TEST(PortTypes, TheTreeNodesModelsTypesAreCheckedToo) {
  const std::string tree =
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n"
      "<SetBlackboard output_key=\"targets\" value=\"VALUE\"/>\n</BehaviorTree>\n"
      "<TreeNodesModel>\n<Action ID=\"SetBlackboard\">\n"
      "<input_port name=\"value\" type=\"std::vector&lt;int&gt;\"/>\n"
      "<output_port name=\"output_key\" type=\"int\"/>\n</Action>\n</TreeNodesModel>\n</root>";
  auto with = [&](const std::string& value) {
    std::string xml = tree;
    xml.replace(xml.find("VALUE"), 5, value);
    return xml;
  };
  EXPECT_THAT(load_error(with("3;x")),
              HasSubstr("typed.xml:3: error: a type mismatch at Main/SetBlackboard, port value: "
                        "expected std::vector<int> (the type the TreeNodesModel at line 7 "
                        "states), got \"3;x\": element 2, 'x', is not an integer"));
  for (const char* fine : {"3;4", "json:[3, 4]", "{from_elsewhere}"}) {
    EXPECT_TRUE(load_tree_xml(with(fine), "ok.xml").tree) << fine;
  }
}

}  // namespace
}  // namespace tandem::executor::testing
