// Stage 1 with a model behind a real HTTP server: replies in prose and fences, in
// structured JSON and as a task; a plan that deadlocks is sent back with its
// counter-example and repaired; a reply that never passes is an error, never a plan.

#include "planner/llm/llm_planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mock_llm_server.hpp"
#include "planner/llm/structured_plan.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner::llm {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

const site::Site& paper_site() {
  static const site::Site s = *site::load_site_file("assets/sites/paper_site.json").site;
  return s;
}

// A plan that passes: what the offline planner writes for one load and a trip.
std::string good_plan() {
  const OfflinePlan p = plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  return print_action_sequence(*p.sequence);
}

// Each machine waits for the other to go first.
constexpr const char* kDeadlock =
    "1. initial_pose(excavator) depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true on_done "
    "EXCAVATOR_INITIAL_POSE_FLG=true\n"
    "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
    "DUMPTRUCK_AT_LOADING_SITE_FLG=true\n\n"
    "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose.\n"
    "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site.\n";

// The task of one bucket loaded and carried to the dumping site, as a model writes it.
Task one_trip() {
  Task task;
  task.steps = {{TaskStep::Kind::kLoad, "dump_truck", "", 1, ""},
                {TaskStep::Kind::kTransport, "dump_truck", "dumping_site", 1, ""}};
  return task;
}

struct Fixture {
  testing::MockLlmServer server;
  CurlTransport transport;
  ChatSettings settings;
  explicit Fixture(Api api = Api::kOpenAi) {
    settings.api = api;
    settings.base_url = server.base_url();
    settings.model = "mock";
  }
  /// `structured`: the client asks for JSON in the mode's schema, else for text.
  LlmPlan plan(LlmOptions options, bool structured = true) {
    if (structured) settings.schema = schema_for(options.flags);
    ChatClient client(settings, transport, {}, [](double) {});
    return plan_with_llm("Load the truck once and send it to dump.", paper_site(), client, options);
  }
};

TEST(LlmPlanner, ATextReplyInProseAndAFencePasses) {
  Fixture f;
  f.server.push(
      {200,
       testing::openai_reply("Sure! Here it is:\r\n```\r\n" + good_plan() + "```\r\nLet me know."),
       {}});
  LlmOptions o;
  const LlmPlan p = f.plan(o, false);
  ASSERT_TRUE(p.sequence) << p.error;
  EXPECT_EQ(p.rounds.size(), 1u);
  EXPECT_EQ(p.prompt_tokens, 100);
  EXPECT_EQ(p.completion_tokens, 50);
  const json sent = json::parse(f.server.received().at(0).body);
  EXPECT_EQ(sent["messages"][0]["role"], "system");
  EXPECT_THAT(sent["messages"][1]["content"].get<std::string>(), HasSubstr("Load the truck once"));
  EXPECT_FALSE(sent.contains("response_format"));
}

TEST(LlmPlanner, ADeadlockIsSentBackWithItsCounterExampleAndRepaired) {
  Fixture f;
  f.server.push({200, testing::openai_reply(kDeadlock), {}});
  f.server.push({200, testing::openai_reply(good_plan()), {}});
  LlmOptions o;
  const LlmPlan p = f.plan(o, false);
  ASSERT_TRUE(p.sequence) << p.error;
  ASSERT_EQ(p.rounds.size(), 2u);
  ASSERT_FALSE(p.rounds[0].findings.empty());
  EXPECT_THAT(p.rounds[0].findings[0], HasSubstr("deadlock"));
  EXPECT_TRUE(p.rounds[1].findings.empty());
  // The second request carries the conversation: the bad reply and the findings.
  const json second = json::parse(f.server.received().at(1).body);
  ASSERT_EQ(second["messages"].size(), 4u);
  EXPECT_EQ(second["messages"][2]["role"], "assistant");
  EXPECT_THAT(second["messages"][3]["content"].get<std::string>(), HasSubstr("deadlock"));
  EXPECT_EQ(p.prompt_tokens, 200);
}

TEST(LlmPlanner, AReplyThatNeverPassesIsAnErrorWithEveryRound) {
  Fixture f;
  for (int i = 0; i < 3; ++i) f.server.push({200, testing::openai_reply(kDeadlock), {}});
  LlmOptions o;
  o.repair_rounds = 2;
  const LlmPlan p = f.plan(o, false);
  EXPECT_FALSE(p.sequence);
  EXPECT_EQ(p.rounds.size(), 3u);
  EXPECT_THAT(p.error, HasSubstr("no plan passed after 3 rounds"));
  EXPECT_THAT(p.error, HasSubstr("deadlock"));
}

TEST(LlmPlanner, AnUnknownSkillIsALocatedFinding) {
  Fixture f;
  f.server.push({200, testing::openai_reply("1. fly(excavator, mound)\n"), {}});
  LlmOptions o;
  o.repair_rounds = 0;
  const LlmPlan p = f.plan(o, false);
  EXPECT_FALSE(p.sequence);
  ASSERT_EQ(p.rounds.size(), 1u);
  EXPECT_THAT(p.rounds[0].findings.at(0), HasSubstr("reply:1:"));
  EXPECT_THAT(p.rounds[0].findings.at(0), HasSubstr("fly"));
}

TEST(LlmPlanner, AnthropicStructuredOutputThroughAForcedTool) {
  Fixture f(Api::kAnthropic);
  const OfflinePlan good = plan_offline(
      "Excavate the soil once and transport it to the dumping site using a dump truck.",
      paper_site());
  f.server.push({200, testing::anthropic_reply("", sequence_to_json(*good.sequence)), {}});
  const LlmPlan p = f.plan({});
  ASSERT_TRUE(p.sequence) << p.error;
  const json sent = json::parse(f.server.received().at(0).body);
  EXPECT_EQ(sent["tool_choice"]["name"], "action_sequence");
  EXPECT_EQ(p.prompt_tokens, 120);
}

TEST(LlmPlanner, DeriveModeCoordinatesTheModelsTask) {
  Fixture f;
  f.server.push({200, testing::openai_reply(task_to_json(one_trip()).dump()), {}});
  LlmOptions o;
  o.flags = FlagMode::kDerive;
  const LlmPlan p = f.plan(o);
  ASSERT_TRUE(p.sequence) << p.error;
  EXPECT_FALSE(p.sequence->flags.empty());  // the flags are planner/sync's
  const json sent = json::parse(f.server.received().at(0).body);
  EXPECT_EQ(sent["response_format"]["json_schema"]["schema"], task_schema());
  // What was understood of the model's task, as the offline planner says it of its own.
  ASSERT_EQ(p.restatement.size(), 1u);
  EXPECT_THAT(p.restatement[0], HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound"));
}

TEST(LlmPlanner, APersonSeesWhatTheTaskWasUnderstoodToDo) {
  Fixture f;
  f.server.push({200, testing::openai_reply(task_to_json(one_trip()).dump()), {}});
  LlmOptions o;
  o.flags = FlagMode::kDerive;
  std::string shown;
  o.review = [&](const std::string& plan, const std::vector<std::string>&) {
    shown = plan;
    return std::string();
  };
  const LlmPlan p = f.plan(o);
  ASSERT_TRUE(p.sequence) << p.error;
  EXPECT_THAT(shown, HasSubstr("move(dump_truck, loading_site)"));
  EXPECT_THAT(shown, HasSubstr("understood:\n  dump_truck: 1 trip"));
}

TEST(LlmPlanner, ModelsOwnFlagsStateNoTask) {
  Fixture f;
  f.server.push({200, testing::openai_reply(good_plan()), {}});
  const LlmPlan p = f.plan({}, false);
  ASSERT_TRUE(p.sequence) << p.error;
  EXPECT_TRUE(p.restatement.empty());
}

TEST(LlmPlanner, APersonsFeedbackStartsAnotherRound) {
  Fixture f;
  f.server.push({200, testing::openai_reply(good_plan()), {}});
  f.server.push({200, testing::openai_reply(good_plan()), {}});
  LlmOptions o;
  int asked = 0;
  o.review = [&](const std::string& plan, const std::vector<std::string>& findings) {
    EXPECT_TRUE(findings.empty());
    EXPECT_THAT(plan, HasSubstr("excavate_and_release"));
    return ++asked == 1 ? std::string("Use the other truck path.") : std::string();
  };
  const LlmPlan p = f.plan(o, false);
  ASSERT_TRUE(p.sequence) << p.error;
  ASSERT_EQ(p.rounds.size(), 2u);
  EXPECT_EQ(p.rounds[0].feedback, "Use the other truck path.");
  const json second = json::parse(f.server.received().at(1).body);
  EXPECT_THAT(second["messages"][3]["content"].get<std::string>(),
              HasSubstr("A person says: Use the other truck path."));
}

TEST(LlmPlanner, AnApiErrorEndsThePlanWithItsMessage) {
  Fixture f;
  f.server.push({401, R"({"error":{"message":"Incorrect API key provided"}})", {}});
  const LlmPlan p = f.plan({});
  EXPECT_FALSE(p.sequence);
  EXPECT_EQ(p.error, "round 1: HTTP 401: Incorrect API key provided");
}

}  // namespace
}  // namespace tandem::planner::llm
