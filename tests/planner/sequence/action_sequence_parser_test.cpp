#include "planner/sequence/action_sequence_parser.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/file_io.hpp"
#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner {
namespace {

using ::testing::HasSubstr;

// The paper's Fig. 3, verbatim.
constexpr const char* kFig3 =
    "1. initial_pose(excavator) # Return excavator to initial pose.\n"
    "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true # Move dump "
    "truck next to excavator.\n"
    "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
    "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true # Excavate and load the "
    "soil.\n"
    "\n"
    "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose; False "
    "otherwise.\n"
    "DUMPTRUCK_AT_LOADING_SITE_FLG: True when the dump truck is at the loading site; False "
    "otherwise.\n";

ActionSequence parse_ok(const std::string& text) {
  ParseResult r = parse_action_sequence(text, "plan.txt");
  for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
  EXPECT_TRUE(r.sequence.has_value());
  return r.sequence.value_or(ActionSequence{});
}

// The single error the text must produce, formatted.
std::string parse_error(const std::string& text) {
  ParseResult r = parse_action_sequence(text, "plan.txt");
  EXPECT_FALSE(r.sequence.has_value()) << text;
  EXPECT_FALSE(r.diagnostics.empty());
  return r.diagnostics.empty() ? "" : r.diagnostics.front().format();
}

TEST(ActionSequenceParser, PaperFigure3Verbatim) {
  const ActionSequence seq = parse_ok(kFig3);
  ASSERT_EQ(seq.steps.size(), 3u);
  const Step& s3 = seq.steps[2];
  EXPECT_EQ(s3.number, 3);
  EXPECT_EQ(s3.skill, "excavate_and_release");
  ASSERT_EQ(s3.arguments.size(), 3u);
  EXPECT_EQ(s3.machine(), "excavator");
  EXPECT_EQ(s3.arguments[1].value, "mound");
  EXPECT_EQ(s3.arguments[2].value, "dump_truck");
  ASSERT_TRUE(s3.depends_on);
  EXPECT_EQ(s3.depends_on->kind, FlagExpr::Kind::kAnd);
  ASSERT_EQ(s3.depends_on->operands.size(), 2u);
  EXPECT_EQ(s3.depends_on->operands[0].flag, "DUMPTRUCK_AT_LOADING_SITE_FLG");
  EXPECT_EQ(s3.depends_on->operands[0].value, common::FlagValue{true});
  EXPECT_EQ(s3.reasoning, "Excavate and load the soil.");
  EXPECT_TRUE(s3.on_start.empty());
  EXPECT_FALSE(seq.steps[0].depends_on);
  ASSERT_EQ(seq.flags.size(), 2u);
  EXPECT_EQ(seq.flags[1].flag, "DUMPTRUCK_AT_LOADING_SITE_FLG");
  EXPECT_EQ(seq.flags[1].text, "True when the dump truck is at the loading site; False otherwise.");
  EXPECT_EQ(seq.flags[1].location.line, 6);
  EXPECT_EQ(seq.steps[1].skill_location.column, 4);
}

TEST(ActionSequenceParser, ExplicitEffectsAsInTheDesign) {
  const ActionSequence seq = parse_ok(
      "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true # Return.\n"
      "2. excavate_and_release(excavator, mound, dump_truck) depends_on A==true and "
      "SENSING_ARRIVAL_FLG==true on_start EXCAVATOR_INITIAL_POSE_FLG=false, B=1 on_done "
      "C=\"done\" and D=0.5 # Load.\n");
  const Step& s2 = seq.steps[1];
  ASSERT_EQ(s2.on_start.size(), 2u);
  EXPECT_EQ(s2.on_start[0].value, common::FlagValue{false});
  EXPECT_EQ(s2.on_start[1].value, common::FlagValue{std::int64_t{1}});
  ASSERT_EQ(s2.on_done.size(), 2u);
  EXPECT_EQ(s2.on_done[0].value, common::FlagValue{std::string("done")});
  EXPECT_EQ(s2.on_done[1].value, common::FlagValue{0.5});
  EXPECT_EQ(seq.steps[0].on_done[0].flag, "EXCAVATOR_INITIAL_POSE_FLG");
}

TEST(ActionSequenceParser, ExpressionsWithPrecedenceNotAndParentheses) {
  const ActionSequence seq =
      parse_ok("1. dump_soil(dump_truck) depends_on A or B and not (C==false or D!=true) and E\n");
  const FlagExpr& e = *seq.steps[0].depends_on;
  ASSERT_EQ(e.kind, FlagExpr::Kind::kOr);
  ASSERT_EQ(e.operands.size(), 2u);
  EXPECT_EQ(e.operands[0].kind, FlagExpr::Kind::kFlag);
  const FlagExpr& conj = e.operands[1];
  ASSERT_EQ(conj.kind, FlagExpr::Kind::kAnd);
  ASSERT_EQ(conj.operands.size(), 3u);
  EXPECT_EQ(conj.operands[1].kind, FlagExpr::Kind::kNot);
  EXPECT_EQ(conj.operands[1].operands[0].operands[1].equal, false);
  EXPECT_EQ(print_expr(e), "A or B and not (C==false or D!=true) and E");
}

TEST(ActionSequenceParser, ToleratesWhatLlmsWrapAroundTheSequence) {
  const std::string reply =
      "\xEF\xBB\xBFSure! Here is the Action Sequence for your instruction:\r\n"
      "\r\n"
      "```text\r\n"
      "1) initial_pose(excavator)\t# Return the excavator \xE2\x80\x94 first.\r\n"
      "**2.** move(dump_truck, \xE2\x80\x9Cloading_site\xE2\x80\x9D) DEPENDS_ON "
      "EXCAVATOR_INITIAL_POSE_FLG == True   # Move it\r\n"
      "3. excavate_and_release(excavator, mound, dump_truck)\r\n"
      "     depends_on DUMPTRUCK_AT_LOADING_SITE_FLG==true\r\n"
      "     AND SENSING_ARRIVAL_FLG==TRUE  # Load.\r\n"
      "```\r\n"
      "\r\n"
      "Generated flags:\r\n"
      "- **EXCAVATOR_INITIAL_POSE_FLG**: True when the excavator is in its initial pose.\r\n"
      "- `DUMPTRUCK_AT_LOADING_SITE_FLG` \xE2\x80\x93 True when the dump truck is at the\r\n"
      "  loading site.\r\n"
      "\r\n"
      "NOTE: Let me know if you want changes.\r\n";
  const ActionSequence seq = parse_ok(reply);
  ASSERT_EQ(seq.steps.size(), 3u);
  EXPECT_EQ(seq.steps[0].reasoning, "Return the excavator - first.");
  EXPECT_EQ(seq.steps[1].number, 2);
  EXPECT_EQ(seq.steps[1].arguments[1].value, "loading_site");
  EXPECT_EQ(seq.steps[1].depends_on->value, common::FlagValue{true});
  EXPECT_EQ(seq.steps[2].depends_on->operands.size(), 2u);
  EXPECT_EQ(seq.steps[2].reasoning, "Load.");
  ASSERT_EQ(seq.flags.size(), 2u);
  EXPECT_EQ(seq.flags[0].flag, "EXCAVATOR_INITIAL_POSE_FLG");
  EXPECT_EQ(seq.flags[0].text, "True when the excavator is in its initial pose.");
  EXPECT_EQ(seq.flags[1].text, "True when the dump truck is at the loading site.");
  // Same plan as the clean text, once printed.
  EXPECT_EQ(print_step(seq.steps[2]),
            "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
            "DUMPTRUCK_AT_LOADING_SITE_FLG==true and SENSING_ARRIVAL_FLG==true # Load.");
}

TEST(ActionSequenceParser, KeywordArgumentsAndQuotedNames) {
  const ActionSequence seq = parse_ok("1. move(machine=dump_truck, destination='dumping_site')\n");
  EXPECT_EQ(seq.steps[0].arguments[1].keyword, "destination");
  EXPECT_EQ(seq.steps[0].arguments[1].value, "dumping_site");
}

TEST(ActionSequenceParser, FullWidthAndLogicSymbolsFold) {
  const ActionSequence seq = parse_ok(
      "1\xEF\xBC\x8E move\xEF\xBC\x88"
      "dump_truck, dumping_site\xEF\xBC\x89 depends_on A "
      "\xE2\x88\xA7 B \xE2\x89\xA0 true\n");
  EXPECT_EQ(print_expr(*seq.steps[0].depends_on), "A and B!=true");
}

struct ErrorCase {
  const char* name;
  std::string text;
  std::string expected;  // substring of the formatted diagnostic, with line:col
};

class ParserErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParserErrors, LocatedMessage) {
  EXPECT_THAT(parse_error(GetParam().text), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    EveryErrorClass, ParserErrors,
    ::testing::Values(
        ErrorCase{"NoSteps", "Here is my plan: excavate.\n",
                  "plan.txt:1:1: error: no Action Sequence steps found"},
        ErrorCase{"UnclosedArguments", "1. move(dump_truck, loading_site depends_on X\n",
                  "plan.txt:1:34: error: expected ',' or ')' in the arguments of move"},
        ErrorCase{"DoubleEqualsInEffect", "1. initial_pose(excavator) on_done F==true\n",
                  "1:37: error: effects assign with '=', not '=='"},
        ErrorCase{"SingleEqualsInCondition", "1. dump_soil(dump_truck) depends_on F=true\n",
                  "1:38: error: conditions compare with '==', not '='"},
        ErrorCase{"UnterminatedString", "1. move(dump_truck, \"loading_site)\n",
                  "1:21: error: unterminated string"},
        ErrorCase{"StrayCharacter", "1. move(dump_truck; loading_site)\n",
                  "1:19: error: unexpected character ';'"},
        ErrorCase{"UnicodeCountsAsOneColumn",
                  "1. move(\xE2\x80\x9C"
                  "dump_truck\xE2\x80\x9D; x)\n",
                  "1:21: error: unexpected character ';'"},
        ErrorCase{"NumberedLineWithoutCall",
                  "1. initial_pose(excavator)\n2. then load the truck\n3. dump_soil(dump_truck)\n",
                  "2:1: error: step 2 has no skill call"},
        ErrorCase{"BrokenLastStep", "1. initial_pose(excavator)\n2. dump the soil\n",
                  "2:1: error: step 2 has no skill call"},
        ErrorCase{"ProseBetweenSteps",
                  "1. initial_pose(excavator)\nThen the truck goes.\n2. dump_soil(dump_truck)\n",
                  "2:1: error: unexpected text between steps"},
        ErrorCase{"DescriptionBetweenSteps",
                  "1. initial_pose(excavator)\nA_FLG: x\n2. dump_soil(dump_truck)\n",
                  "2:1: error: flag description between steps"},
        ErrorCase{"TwoDependsOn", "1. dump_soil(dump_truck) depends_on A depends_on B\n",
                  "1:39: error: depends_on given twice"},
        ErrorCase{"EffectTwice", "1. dump_soil(dump_truck) on_done A=true, A=false\n",
                  "1:42: error: A is set twice in on_done"},
        ErrorCase{"MissingFlag", "1. dump_soil(dump_truck) depends_on (A and )\n",
                  "1:44: error: expected a flag name in the condition, found ')'"},
        ErrorCase{"UnclosedParen", "1. dump_soil(dump_truck) depends_on (A and B\n",
                  "1:45: error: expected ')' to close the '(' at column 37"},
        ErrorCase{"JunkAfterCondition", "1. dump_soil(dump_truck) depends_on A B\n",
                  "1:39: error: expected and, or, depends_on, on_start, on_done or '#'"},
        ErrorCase{"BadValue", "1. dump_soil(dump_truck) on_done A=maybe\n",
                  "1:36: error: expected true, false, a number or a quoted string"},
        ErrorCase{"InvalidUtf8", "1. dump_soil(dump_truck) # caf\xC3\n",
                  "1:31: error: malformed UTF-8"},
        ErrorCase{"InvalidUtf8InDescriptionContinuation",
                  "1. dump_soil(dump_truck)\n\nA_FLG: x\n  y\xC3\n", "4:4: error: malformed UTF-8"},
        ErrorCase{"DeepNesting",
                  "1. dump_soil(dump_truck) depends_on " + std::string(5000, '(') + "A" +
                      std::string(5000, ')') + "\n",
                  "error: condition nested too deeply"},
        ErrorCase{"HugeStepNumber", "99999999999. dump_soil(dump_truck)\n",
                  "1:1: error: step number out of range"}),
    [](const ::testing::TestParamInfo<ErrorCase>& p) { return p.param.name; });

TEST(ActionSequenceParser, ReportsAnErrorInEachBrokenStep) {
  ParseResult r = parse_action_sequence(
      "1. move(dump_truck loading_site)\n2. initial_pose(excavator)\n3. level(excavator,)\n", "p");
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].line, 1);
  EXPECT_EQ(r.diagnostics[1].line, 3);
}

TEST(ActionSequenceParser, TheExamplePlanFileParses) {
  auto text = common::read_text_file("assets/plans/paper_fig3.plan");
  ASSERT_TRUE(text);
  const ActionSequence from_file = parse_ok(*text);
  EXPECT_EQ(from_file, parse_ok(kFig3));
}

}  // namespace
}  // namespace tandem::planner
