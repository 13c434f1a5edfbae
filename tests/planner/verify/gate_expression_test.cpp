#include "planner/verify/gate_expression.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner::internal {
namespace {

using ::testing::HasSubstr;

const std::map<std::string, std::string> kReaders = {
    {"A", "A_FLG"}, {"B", "B_FLG"}, {"arrived", "SENSING_ARRIVAL_FLG"}};

std::string read(std::string_view text) {
  auto r = gate_expression(text, kReaders);
  if (auto* why = std::get_if<std::string>(&r)) return "refused: " + *why;
  return print_expr(std::get<FlagExpr>(r));
}

// The executor's grammar: and binds tighter than or, && and || are the same words,
// parentheses group, True/False and quoted strings are values, the key may stand on
// either side of the comparison.
TEST(GateExpression, ReadsWhatTheExecutorEvaluates) {
  EXPECT_EQ(read("A == true and B == false"), "A_FLG==true and B_FLG==false");
  EXPECT_EQ(read("A == True || arrived != 'true'"), "A_FLG==true or SENSING_ARRIVAL_FLG!=true");
  EXPECT_EQ(read("(A == true or B == true) and arrived == true"),
            "(A_FLG==true or B_FLG==true) and SENSING_ARRIVAL_FLG==true");
  EXPECT_EQ(read("3 == A"), "A_FLG==3");
  EXPECT_EQ(read("arrived"), "SENSING_ARRIVAL_FLG");
}

// What the model cannot express is refused with the reason, never approximated.
TEST(GateExpression, RefusesWhatTheModelCannotExpress) {
  EXPECT_THAT(read("A < 3"), HasSubstr("'A < 3' orders values"));
  EXPECT_THAT(read("A == B"), HasSubstr("'A == B' does not compare one key with one value"));
  EXPECT_THAT(read("true"), HasSubstr("the constant 'true' stands alone"));
  EXPECT_THAT(read("C == true"), HasSubstr("local key 'C', which no reader in the gate fills"));
  EXPECT_THAT(read("A == "), HasSubstr("it does not parse: expression ends too early"));
  EXPECT_THAT(read("(A == true"), HasSubstr("it does not parse: missing ')'"));
  EXPECT_THAT(read(""), HasSubstr("it does not parse: empty expression"));
}

}  // namespace
}  // namespace tandem::planner::internal
