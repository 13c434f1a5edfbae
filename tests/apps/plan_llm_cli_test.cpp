// `tandem plan --planner openai|anthropic` against a real HTTP server on 127.0.0.1, as
// a user runs it: the plan files, the model's rounds in plan.json, no key anywhere,
// record then replay with no server, and the usage errors.

#include <cstdlib>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../planner/llm/mock_llm_server.hpp"
#include "cli_run.hpp"
#include "common/file_io.hpp"

namespace {

using tandem::cli_test::tandem;
using tandem::planner::llm::testing::anthropic_reply;
using tandem::planner::llm::testing::MockLlmServer;
using tandem::planner::llm::testing::openai_reply;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kPlan =
    "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
    "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true on_done "
    "DUMPTRUCK_AT_LOADING_SITE_FLG=true\n"
    "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
    "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true on_start "
    "EXCAVATOR_INITIAL_POSE_FLG=false\n"
    "4. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
    "5. move(dump_truck, dumping_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true and "
    "SENSING_LOADED_FLG==true on_start DUMPTRUCK_AT_LOADING_SITE_FLG=false\n"
    "6. dump_soil(dump_truck)\n\n"
    "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose; False otherwise.\n"
    "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site; False "
    "otherwise.\n";

std::string dir(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / ("tandem_llm_cli_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

// Everything under `root`, concatenated: to look for what must never be written.
std::string all_files(const std::string& root) {
  std::string out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out += *tandem::common::read_text_file(e.path());
  }
  return out;
}

TEST(PlanLlmCli, OpenAiCompatibleServerWritesThePlanAndItsRoundsAndReplays) {
  MockLlmServer server;
  server.push({200, openai_reply("```\n" + std::string(kPlan) + "```", "stop", 1200, 300), {}});
  const std::string out = dir("openai");
  const auto run = tandem(
      "plan \"Load the truck once and take it to dump.\" --planner openai "
      "--no-structured --base-url " +
      server.base_url() + " --model local-model -o " + out + " --record " + out + "/cassettes");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("round 1: 1200 + 300 tokens"));
  const nlohmann::json plan =
      nlohmann::json::parse(*tandem::common::read_text_file(out + "/plan.json"));
  EXPECT_EQ(plan["planner"], "openai");
  EXPECT_EQ(plan["tokens"], 1500);
  EXPECT_EQ(plan["llm"]["model"], "local-model");
  EXPECT_EQ(plan["llm"]["rounds"].size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(out + "/bt/excavator.xml"));

  // Replayed with the server gone: the same plan, offline.
  const std::string again = dir("replay");
  const auto replayed = tandem(
      "plan \"Load the truck once and take it to dump.\" --planner openai "
      "--no-structured --base-url http://127.0.0.1:9/v1 --model local-model"
      " -o " +
      again + " --replay " + out + "/cassettes");
  ASSERT_EQ(replayed.exit_code, 0) << replayed.output;
  EXPECT_EQ(*tandem::common::read_text_file(again + "/action_sequence.txt"),
            *tandem::common::read_text_file(out + "/action_sequence.txt"));
}

TEST(PlanLlmCli, TheKeyFromTheEnvironmentIsSentAndNeverWritten) {
  MockLlmServer server;
  server.push({200, anthropic_reply(kPlan), {}});
  const std::string out = dir("anthropic");
  ::setenv("ANTHROPIC_API_KEY", "sk-ant-cli-secret", 1);  // the child inherits it
  const auto run = tandem(
      "plan \"Load the truck once.\" --planner anthropic --no-structured --base-url " +
      server.base_url() + " --model claude-mock -o " + out + " --record " + out + "/cassettes");
  ::unsetenv("ANTHROPIC_API_KEY");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(server.received().size(), 1u);
  EXPECT_EQ(server.received()[0].headers.at("x-api-key"), "sk-ant-cli-secret");
  EXPECT_THAT(run.output, Not(HasSubstr("sk-ant-cli-secret")));
  EXPECT_THAT(all_files(out), Not(HasSubstr("sk-ant-cli-secret")));
  EXPECT_THAT(all_files(out), HasSubstr("\"claude-mock\""));
}

// Stage 2 by the model: its trees are written when they verify and do the plan's work;
// trees that never pass leave no directory behind (the compiler's trees there would
// pass for the model's).
TEST(PlanLlmCli, BtStageLlmWritesTheModelsTreesOnlyWhenTheyPass) {
  const std::string instruction =
      "\"Excavate the soil once and transport it to the dumping site using a dump truck.\"";
  const std::string compiled = dir("bt_compiled");
  ASSERT_EQ(tandem("plan " + instruction + " -o " + compiled).exit_code, 0);
  nlohmann::json trees = nlohmann::json::array();
  for (const char* machine : {"excavator", "dump_truck"}) {
    trees.push_back(
        {{"machine", machine},
         {"xml", *tandem::common::read_text_file(compiled + "/bt/" + machine + ".xml")}});
  }
  MockLlmServer server;
  server.push({200, openai_reply(nlohmann::json{{"trees", trees}}.dump()), {}});
  const std::string out = dir("bt_llm");
  const auto run = tandem("plan " + instruction + " --bt-stage llm --base-url " +
                          server.base_url() + " --model tree-model -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("stage 2: the model writes the trees"));
  EXPECT_THAT(run.output, HasSubstr("trees by the model"));
  const nlohmann::json plan =
      nlohmann::json::parse(*tandem::common::read_text_file(out + "/plan.json"));
  EXPECT_EQ(plan["planner"], "offline");
  EXPECT_EQ(plan["bt_stage"], "llm");
  EXPECT_EQ(plan["bt_llm"]["model"], "tree-model");
  EXPECT_EQ(plan["bt_llm"]["rounds"].size(), 1u);
  EXPECT_EQ(plan["tokens"], 150);
  EXPECT_EQ(plan["tree_verification"]["ok"], true);
  EXPECT_EQ(*tandem::common::read_text_file(out + "/bt/dump_truck.xml"),
            trees[1]["xml"].get<std::string>());
  const nlohmann::json sent = nlohmann::json::parse(server.received().at(0).body);
  EXPECT_EQ(sent["response_format"]["json_schema"]["name"], "trees");

  trees.erase(1);  // the truck's tree left out, every round
  for (int i = 0; i < 2; ++i)
    server.push({200, openai_reply(nlohmann::json{{"trees", trees}}.dump()), {}});
  const std::string failed = dir("bt_llm_failed");
  const auto refused = tandem("plan " + instruction + " --bt-stage llm --repair 1 --base-url " +
                              server.base_url() + " --model tree-model -o " + failed);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("no trees passed after 2 rounds"));
  EXPECT_THAT(refused.output, HasSubstr("no tree for dump_truck"));
  EXPECT_FALSE(std::filesystem::exists(failed));
  EXPECT_EQ(tandem("plan " + instruction + " --bt-stage llm").exit_code, 2);  // no --model
}

TEST(PlanLlmCli, BadOptionsAreUsageErrors) {
  EXPECT_EQ(tandem("plan \"x\" --planner openai").exit_code, 2);  // no --model
  EXPECT_THAT(tandem("plan \"x\" --planner openai").output, HasSubstr("needs --model"));
  EXPECT_EQ(tandem("plan \"x\" --planner gpt").exit_code, 2);
  EXPECT_EQ(tandem("plan \"x\" --planner openai --model m --record a --replay /tmp").exit_code, 2);
}

}  // namespace
