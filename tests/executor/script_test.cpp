#include "executor/script.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tandem::executor {
namespace {

using ::testing::HasSubstr;

Value run(const std::string& code, Blackboard& bb, const EnumTable& enums = {}) {
  return Script::parse(code).evaluate(bb, enums);
}

TEST(Script, AssignmentArithmeticAndPrecedence) {
  Blackboard bb;
  EXPECT_EQ(run("a:=1; b:=a+2*3", bb), Value{7.0});
  EXPECT_EQ(bb.get("a"), Value{std::int64_t{1}});
  EXPECT_EQ(run("(a + 2) * 3", bb), Value{9.0});
  EXPECT_EQ(run("b -= 1; b", bb), Value{6.0});
  EXPECT_EQ(run("b *= 2", bb), Value{12.0});
  EXPECT_EQ(run("b /= 4", bb), Value{3.0});
  EXPECT_EQ(run("-b + 1", bb), Value{-2.0});
  EXPECT_EQ(run("10 / 4", bb), Value{2.5});
  EXPECT_EQ(run("0x10 | 1", bb), Value{std::int64_t{17}});
  EXPECT_EQ(run("6 & 3 ^ 1", bb), Value{std::int64_t{3}});  // & binds tighter than ^
  EXPECT_EQ(run("~0", bb), Value{std::int64_t{-1}});
  EXPECT_EQ(run("1.5e2", bb), Value{150.0});
}

TEST(Script, ComparisonsLogicAndTernary) {
  Blackboard bb;
  bb.set("x", std::int64_t{3});
  bb.set("s", std::string("abc"));
  EXPECT_EQ(run("x > 2 && x <= 3", bb), Value{true});
  EXPECT_EQ(run("x == 3.0", bb), Value{true});
  EXPECT_EQ(run("!(x != 3) || false", bb), Value{true});
  EXPECT_EQ(run("s == 'abc'", bb), Value{true});
  EXPECT_EQ(run("s < 'abd'", bb), Value{true});
  EXPECT_EQ(run("x > 5 ? 'big' : 'small'", bb), Value{std::string("small")});
  // && short-circuits: the unknown key on the right is never read.
  EXPECT_EQ(run("false && missing", bb), Value{false});
}

TEST(Script, StringsConcatenateWithDotDotAndPlus) {
  Blackboard bb;
  bb.set("n", std::int64_t{2});
  EXPECT_EQ(run("'truck_' .. n", bb), Value{std::string("truck_2")});
  EXPECT_EQ(run("\"a\" + 'b'", bb), Value{std::string("ab")});
}

TEST(Script, StringsThatReadAsNumbersAreNumbers) {
  Blackboard bb;
  bb.set("count", std::string("4"));  // SetBlackboard from XML text
  EXPECT_EQ(run("count + 1", bb), Value{5.0});
}

TEST(Script, EnumsAndRootKeys) {
  Blackboard root;
  Blackboard child(&root);
  root.set("g", std::int64_t{5});
  const EnumTable enums = {{"RED", 1}, {"GREEN", 2}};
  EXPECT_EQ(run("c := GREEN; c == 2", child, enums), Value{true});
  EXPECT_EQ(run("@g + 1", child), Value{6.0});
  EXPECT_EQ(run("@h := 3", child), Value{std::int64_t{3}});
  EXPECT_EQ(root.get("h"), Value{std::int64_t{3}});
}

TEST(Script, RuntimeErrors) {
  Blackboard bb;
  EXPECT_THROW(run("nope + 1", bb), ScriptError);
  try {
    run("y = 1", bb);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_THAT(e.what(), HasSubstr("use ':=' to create it"));
  }
  bb.set("s", std::string("abc"));
  EXPECT_THROW(run("s * 2", bb), ScriptError);
  EXPECT_THROW(run("s && true", bb), ScriptError);
  EXPECT_THROW((void)Script::parse("s").evaluate_bool(bb, {}), ScriptError);
}

struct BadScript {
  const char* code;
  int column;
  const char* message;
};

class ScriptParseErrors : public ::testing::TestWithParam<BadScript> {};

TEST_P(ScriptParseErrors, Located) {
  try {
    (void)Script::parse(GetParam().code);
    FAIL() << GetParam().code;
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.column(), GetParam().column) << GetParam().code;
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScriptParseErrors,
    ::testing::Values(BadScript{"", 1, "empty script"}, BadScript{"a := ", 6, "expected a value"},
                      BadScript{"(1 + 2", 7, "expected ')'"},
                      BadScript{"'abc", 1, "unterminated string"},
                      BadScript{"a $ b", 3, "unexpected character '$'"},
                      BadScript{"1 2", 3, "expected ';'"}, BadScript{"c ? 1", 6, "expected ':'"},
                      BadScript{"99999999999999999999", 1, "integer out of range"}));

// A parsed script caches where its names live; on another blackboard it must look
// them up again.
TEST(Script, OneScriptOnSeveralBlackboards) {
  const Script s = Script::parse("n := n + 1");
  Blackboard one, two;
  one.set("n", std::int64_t{10});
  two.set("n", std::int64_t{20});
  (void)s.evaluate(one, {});
  (void)s.evaluate(two, {});
  (void)s.evaluate(one, {});
  EXPECT_EQ(one.get("n"), Value{12.0});
  EXPECT_EQ(two.get("n"), Value{21.0});
  // A key created after the first evaluation is found by later ones.
  const Script late = Script::parse("m := 1; k := m + 1");
  Blackboard three;
  EXPECT_EQ(late.evaluate(three, {}), Value{2.0});
  EXPECT_EQ(late.evaluate(three, {}), Value{2.0});
}

TEST(Script, DeepNestingIsAnErrorNotACrash) {
  EXPECT_THROW((void)Script::parse(std::string(100000, '(') + "1"), ScriptError);
  EXPECT_THROW((void)Script::parse(std::string(100000, '!') + "1"), ScriptError);
}

}  // namespace
}  // namespace tandem::executor
