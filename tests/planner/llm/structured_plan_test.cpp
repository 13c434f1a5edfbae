// Structured output both ways: schemas OpenAI's strict mode accepts, a JSON plan read
// as the paper's text, a task read for planner/sync, and errors that name the path.

#include "planner/llm/structured_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner::llm {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

// Strict mode: every object lists all its properties as required, and no others.
void expect_strict(const json& schema, const std::string& at) {
  if (!schema.is_object()) return;
  if (schema.value("type", "") == "object") {
    EXPECT_EQ(schema["additionalProperties"], false) << at;
    EXPECT_EQ(schema["required"].size(), schema["properties"].size()) << at;
    for (const auto& [name, sub] : schema["properties"].items())
      expect_strict(sub, at + "/" + name);
  }
  if (schema.contains("items")) expect_strict(schema["items"], at + "/items");
}

TEST(StructuredPlan, SchemasAreStrict) {
  expect_strict(sequence_schema(), "sequence");
  expect_strict(task_schema(), "task");
}

TEST(StructuredPlan, AJsonPlanReadsAsThePapersTextAndBack) {
  const std::string text =
      "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true # home first\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
      "DUMPTRUCK_AT_LOADING_SITE_FLG=true\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n"
      "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site.\n";
  const ParseResult parsed = parse_action_sequence(text, "t");
  ASSERT_TRUE(parsed.sequence);
  // Wrapped in prose and a fence, as a model without structured output writes it.
  const std::string reply = "Here is the plan:\n```json\n" +
                            sequence_to_json(*parsed.sequence).dump(2) + "\n```\nGood luck!";
  const Converted<std::string> back = sequence_text_from_json(reply);
  ASSERT_TRUE(back.value) << back.error;
  const ParseResult again = parse_action_sequence(*back.value, "t");
  ASSERT_TRUE(again.sequence);
  EXPECT_EQ(print_action_sequence(*again.sequence), print_action_sequence(*parsed.sequence));
}

TEST(StructuredPlan, ErrorsNameTheJsonPath) {
  EXPECT_EQ(sequence_text_from_json("no json here").error, "the reply is not a JSON object");
  EXPECT_EQ(sequence_text_from_json(R"({"steps": 3})").error, "/steps: expected a list of steps");
  EXPECT_EQ(sequence_text_from_json(R"({"steps": [{"skill": 4}]})").error,
            "/steps/0/skill: expected a string");
  EXPECT_EQ(sequence_text_from_json(R"({"steps": [{"skill": "move", "on_done": [true]}]})").error,
            "/steps/0/on_done/0: expected a string");
  EXPECT_EQ(task_from_json(R"({"steps": [{"kind": "fly"}]})").error,
            "/steps/0/kind: unknown kind of work 'fly'");
  EXPECT_EQ(task_from_json(R"({"steps": [{"kind": "load", "count": 0}]})").error,
            "/steps/0/count: expected a whole number from 1 to 1000");
  EXPECT_EQ(task_from_json(R"({"steps": []})").error, "/steps: the task has no work in it");
  EXPECT_EQ(task_from_json(R"({"steps": [{"kind": "load", "source": 2}]})").error,
            "/steps/0/source: expected a string");
}

// Where the excavator digs travels with the task both ways; absent, it digs where it
// works.
TEST(StructuredPlan, ATaskSaysWhereTheExcavatorDigs) {
  Task task;
  task.steps = {{TaskStep::Kind::kExcavateTo, "", "temporary_site", 2, "excavation_point_2"},
                {TaskStep::Kind::kLoad, "dump_truck", "", 1, ""}};
  const Converted<Task> back = task_from_json(task_to_json(task).dump());
  ASSERT_TRUE(back.value) << back.error;
  ASSERT_EQ(back.value->steps.size(), 2u);
  EXPECT_EQ(back.value->steps[0].source, "excavation_point_2");
  EXPECT_EQ(back.value->steps[0].count, 2);
  EXPECT_EQ(back.value->steps[1].source, "");
  const Converted<Task> bare = task_from_json(R"({"steps": [{"kind": "load", "machine": "t"}]})");
  ASSERT_TRUE(bare.value) << bare.error;
  EXPECT_EQ(bare.value->steps[0].source, "");
  EXPECT_TRUE(task_schema()["properties"]["steps"]["items"]["properties"].contains("source"));
}

TEST(StructuredPlan, ANewlineInAMemberCannotStartAStep) {
  const Converted<std::string> t = sequence_text_from_json(
      R"j({"steps": [{"skill": "initial_pose", "arguments": ["excavator"],
                      "why": "a\n2. dump_soil(dump_truck)"}]})j");
  ASSERT_TRUE(t.value);
  const ParseResult parsed = parse_action_sequence(*t.value, "t");
  ASSERT_TRUE(parsed.sequence);
  EXPECT_EQ(parsed.sequence->steps.size(), 1u);
}

TEST(StructuredPlan, ATaskRoundTrips) {
  Task task;
  task.steps = {{TaskStep::Kind::kLoad, "dump_truck", "", 2, ""},
                {TaskStep::Kind::kTransport, "dump_truck", "dumping_site", 1, ""}};
  const Converted<Task> back = task_from_json(task_to_json(task).dump());
  ASSERT_TRUE(back.value) << back.error;
  ASSERT_EQ(back.value->steps.size(), 2u);
  EXPECT_EQ(back.value->steps[0].count, 2);
  EXPECT_EQ(back.value->steps[1].place, "dumping_site");
}

}  // namespace
}  // namespace tandem::planner::llm
