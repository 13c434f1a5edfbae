// The prompts are filled from the site, never from a scenario, and a template that
// names an unknown placeholder fails before anything is sent.

#include "planner/llm/prompt.hpp"

#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner::llm {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const site::Site& load(const std::string& file) {
  static std::map<std::string, site::Site> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, *site::load_site_file(file).site).first;
  return it->second;
}

TEST(Prompt, TheSystemPromptIsTheSitesOwn) {
  for (const std::string file : {"assets/sites/paper_site.json", "assets/sites/two_trucks.json"}) {
    const site::Site& site = load(file);
    const Prompts p = plan_prompts(builtin_prompts(), site, "Do the work.", FlagMode::kLlm, false);
    for (const site::Machine& m : site.machines)
      EXPECT_THAT(p.system, HasSubstr("- " + m.id + ":"));
    for (const site::Place& pl : site.places)
      EXPECT_THAT(p.system, HasSubstr("- " + pl.name + " ("));
    for (const site::DefaultFlag& f : site.default_flags) EXPECT_THAT(p.system, HasSubstr(f.name));
    EXPECT_THAT(p.system, HasSubstr("excavate_and_release("));
    EXPECT_THAT(p.system, HasSubstr("only while every excavator is in its initial pose"));
    EXPECT_THAT(p.system, Not(HasSubstr("{{")));
    EXPECT_EQ(p.user, "Instruction: Do the work.\n");
  }
}

TEST(Prompt, TheWorkedExampleIsAValidPlanOfTheSite) {
  const site::Site& site = load("assets/sites/two_trucks.json");
  const Prompts p = plan_prompts(builtin_prompts(), site, "x", FlagMode::kLlm, false);
  const std::size_t at = p.system.find("# Example");
  ASSERT_NE(at, std::string::npos);
  const ParseResult parsed = parse_action_sequence(p.system.substr(at), "example");
  ASSERT_TRUE(parsed.sequence);
  EXPECT_GE(parsed.sequence->steps.size(), 4u);
  EXPECT_THAT(p.system, HasSubstr("Load dump_truck_1 with one bucket"));
  // Derive mode shows the task, not flags.
  const Prompts d = plan_prompts(builtin_prompts(), site, "x", FlagMode::kDerive, true);
  EXPECT_THAT(d.system, HasSubstr("\"kind\": \"load\""));
  EXPECT_THAT(d.system, Not(HasSubstr("_FLG=")));
}

TEST(Prompt, FillNamesAPlaceholderWithNoValue) {
  EXPECT_EQ(fill("a {{x}} b", {{"x", "1"}}), "a 1 b");
  try {
    (void)fill("a {{typo}}", {{"x", "1"}});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the prompt's placeholder {{typo}} has no value");
  }
}

TEST(Prompt, ADirectoryOverridesTemplatesByName) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tandem_prompts_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(common::write_file_atomically(dir / "user.txt", "Please: {{instruction}}"));
  const PromptSet set = prompts_with_overrides(dir);
  EXPECT_EQ(
      plan_prompts(set, load("assets/sites/paper_site.json"), "dig", FlagMode::kLlm, false).user,
      "Please: dig");
  ASSERT_TRUE(common::write_file_atomically(dir / "usr.txt", "x"));
  try {
    (void)prompts_with_overrides(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("usr.txt: no prompt is called 'usr'"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tandem::planner::llm
