// Stage 2 by a model (--bt-stage llm): the trees are taken only when the executor
// loads them, the verifier proves them safe and they do the plan's work. The trees the
// compiler writes pass; a node the executor lacks, a machine left out, a gate dropped
// or a dump left out are findings, sent back to the model behind a real HTTP server.

#include "planner/llm/tree_stage.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mock_llm_server.hpp"
#include "planner/compile/bt_compiler.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner::llm {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

// The checked plan for one load carried to the dumping site.
const ActionSequence& plan() {
  static const ActionSequence p = [] {
    const OfflinePlan offline = plan_offline(
        "Excavate the soil once and transport it to the dumping site using a dump truck.",
        paper_site());
    return check_plan(*offline.sequence, paper_site(), "plan").explicit_sequence;
  }();
  return p;
}

// The compiler's trees for the plan: machine -> XML.
std::map<std::string, std::string> compiled(TreeDialect dialect = TreeDialect::kBtcpp4) {
  CompileOptions o;
  o.dialect = dialect;
  std::map<std::string, std::string> out;
  for (const CompiledTree& t : compile_trees(plan(), paper_site(), o).trees) out[t.machine] = t.xml;
  return out;
}

std::string as_json(const std::map<std::string, std::string>& trees) {
  json list = json::array();
  for (const auto& [machine, xml] : trees) list.push_back({{"machine", machine}, {"xml", xml}});
  return json{{"trees", list}}.dump();
}

std::vector<std::string> judge(const std::string& reply, bool structured,
                               const std::string& dialect = "btcpp4") {
  std::vector<WrittenTree> trees;
  std::optional<VerifyReport> report;
  return judge_trees(reply, structured, plan(), paper_site(), dialect,
                     plan_work(plan(), paper_site(), dialect), trees, report);
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(TreeStage, TheCompilersTreesPassAsJsonAndAsText) {
  EXPECT_THAT(judge(as_json(compiled()), true), ::testing::IsEmpty());
  const auto trees = compiled();
  const std::string text = "Here are the trees.\n```xml\n" + trees.at("excavator") +
                           "\n```\nand\n```xml\n" + trees.at("dump_truck") + "\n```\n";
  std::vector<WrittenTree> taken;
  std::optional<VerifyReport> report;
  EXPECT_THAT(judge_trees(text, false, plan(), paper_site(), "btcpp4",
                          plan_work(plan(), paper_site(), "btcpp4"), taken, report),
              ::testing::IsEmpty());
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0].machine, "excavator");  // named by the machine the tree drives
  EXPECT_EQ(taken[1].machine, "dump_truck");
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->ok());
}

TEST(TreeStage, WhatTheExecutorCannotLoadOrTheVerifierRefusesIsAFinding) {
  auto trees = compiled();
  // A node the executor does not have.
  auto unknown = trees;
  unknown["dump_truck"] = replaced(unknown["dump_truck"], "<DBWriter input_value=\"false\"",
                                   "<Teleport/><DBWriter input_value=\"false\"");
  const auto f1 = judge(as_json(unknown), true);
  ASSERT_FALSE(f1.empty());
  EXPECT_THAT(f1[0], HasSubstr("Teleport"));
  // A machine with steps in the plan and no tree.
  auto missing = trees;
  missing.erase("dump_truck");
  EXPECT_THAT(judge(as_json(missing), true),
              ::testing::Contains(HasSubstr("no tree for dump_truck")));
  // A tree named for one machine that drives another.
  auto misnamed = json::parse(as_json(trees));
  misnamed["trees"][0]["machine"] = misnamed["trees"][1]["machine"];
  EXPECT_THAT(judge(misnamed.dump(), true), ::testing::Contains(HasSubstr("is named for")));
  // The truck drives in without waiting for the excavator's initial pose.
  auto ungated = trees;
  ungated["dump_truck"] = replaced(ungated["dump_truck"],
                                   "conditional_expression=\"EXCAVATOR_INITIAL_POSE_FLG == true\"",
                                   "conditional_expression=\"true == true\"");
  const auto f2 = judge(as_json(ungated), true);
  EXPECT_FALSE(f2.empty());
  // The truck never dumps: other work than the plan's.
  auto no_dump = trees;
  no_dump["dump_truck"] =
      replaced(no_dump["dump_truck"],
               "<MachineCommand model_name=\"mst110cr_2\" record_name=\"release_angle_1\" "
               "command=\"set_vessel_angle\"/>\n        <MachineCommand model_name=\"mst110cr_2\" "
               "record_name=\"release_angle_2\" command=\"set_vessel_angle\"/>",
               "<AlwaysSuccess/>");
  EXPECT_THAT(judge(as_json(no_dump), true), ::testing::Contains(HasSubstr("work")));
  // Trees of the other dialect than the one asked for.
  EXPECT_THAT(judge(as_json(compiled(TreeDialect::kRos2Tms)), true),
              ::testing::Contains(HasSubstr("not written in the btcpp4 dialect")));
  EXPECT_THAT(judge(as_json(compiled(TreeDialect::kRos2Tms)), true, "ros2-tms"),
              ::testing::IsEmpty());
  EXPECT_THAT(judge("I cannot do that.", false), ::testing::Contains(HasSubstr("holds no tree")));
}

struct Fixture {
  testing::MockLlmServer server;
  CurlTransport transport;
  ChatSettings settings;
  Fixture() {
    settings.base_url = server.base_url();
    settings.model = "mock";
    settings.schema = trees_schema();
    settings.schema_name = "trees";
  }
  LlmTrees run(int repair_rounds, TreeStageOptions o = {}) {
    ChatClient client(settings, transport, {}, [](double) {});
    o.repair_rounds = repair_rounds;
    o.inputs.catalog = "- MachineCommand (Action): ...";
    o.inputs.example_sequence = "(example)";
    o.inputs.example_trees = "(example trees)";
    return trees_with_llm(plan(), paper_site(), client, o);
  }
};

TEST(TreeStage, ABadTreeIsSentBackAndRepaired) {
  Fixture f;
  auto missing = compiled();
  missing.erase("excavator");
  f.server.push({200, testing::openai_reply(as_json(missing)), {}});
  f.server.push({200, testing::openai_reply(as_json(compiled())), {}});
  const LlmTrees t = f.run(2);
  ASSERT_EQ(t.trees.size(), 2u) << t.error;
  ASSERT_EQ(t.rounds.size(), 2u);
  EXPECT_THAT(t.rounds[0].findings, ::testing::Contains(HasSubstr("no tree for excavator")));
  ASSERT_TRUE(t.verified);
  EXPECT_TRUE(t.verified->ok());
  const json first = json::parse(f.server.received().at(0).body);
  EXPECT_EQ(first["response_format"]["json_schema"]["schema"], trees_schema());
  EXPECT_THAT(first["messages"][0]["content"].get<std::string>(), HasSubstr("BTCPP_format"));
  EXPECT_THAT(first["messages"][1]["content"].get<std::string>(),
              HasSubstr("move(dump_truck, loading_site)"));  // the plan is in the prompt
  const json second = json::parse(f.server.received().at(1).body);
  EXPECT_THAT(second["messages"][3]["content"].get<std::string>(),
              HasSubstr("no tree for excavator"));
  EXPECT_EQ(t.prompt_tokens, 200);
}

TEST(TreeStage, APersonsFeedbackOnTheTreesStartsAnotherRound) {
  Fixture f;
  for (int i = 0; i < 2; ++i) f.server.push({200, testing::openai_reply(as_json(compiled())), {}});
  TreeStageOptions o;
  int asked = 0;
  o.review = [&](const std::string& reply, const std::vector<std::string>& findings) {
    EXPECT_TRUE(findings.empty());
    EXPECT_THAT(reply, HasSubstr("BehaviorTree"));
    return ++asked == 1 ? std::string("Name the trees after the machines.") : std::string();
  };
  const LlmTrees t = f.run(2, o);
  ASSERT_EQ(t.trees.size(), 2u) << t.error;
  ASSERT_EQ(t.rounds.size(), 2u);
  const json second = json::parse(f.server.received().at(1).body);
  EXPECT_THAT(second["messages"][3]["content"].get<std::string>(),
              HasSubstr("A person says: Name the trees after the machines."));
}

TEST(TreeStage, TreesThatNeverPassAreAnErrorNotTrees) {
  Fixture f;
  auto missing = compiled();
  missing.erase("excavator");
  for (int i = 0; i < 2; ++i) f.server.push({200, testing::openai_reply(as_json(missing)), {}});
  const LlmTrees t = f.run(1);
  EXPECT_TRUE(t.trees.empty());
  EXPECT_EQ(t.rounds.size(), 2u);
  EXPECT_THAT(t.error, HasSubstr("no trees passed after 2 rounds"));
}

}  // namespace
}  // namespace tandem::planner::llm
