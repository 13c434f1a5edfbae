#include "planner/sequence/action_sequence_printer.hpp"

#include <gtest/gtest.h>

#include "planner/sequence/action_sequence_parser.hpp"

namespace tandem::planner {
namespace {

std::string reprint(const std::string& text) {
  ParseResult r = parse_action_sequence(text);
  EXPECT_TRUE(r.sequence) << text << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
  return r.sequence ? print_action_sequence(*r.sequence) : "";
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

// print(parse(x)) is a fixed point, and parsing it gives the same sequence.
TEST_P(RoundTrip, PrintedTextIsStable) {
  const std::string once = reprint(GetParam());
  const std::string twice = reprint(once);
  EXPECT_EQ(once, twice);
  EXPECT_EQ(*parse_action_sequence(GetParam()).sequence, *parse_action_sequence(once).sequence);
}

INSTANTIATE_TEST_SUITE_P(
    Sequences, RoundTrip,
    ::testing::Values(
        "1. initial_pose(excavator) # Return.\n\nA_FLG: True when so.\n",
        "1. move(dump_truck, loading_site) depends_on (A==true or B) and not C "
        "on_start X=false on_done Y=true, Z=3 # r\n",
        "1. dump_soil(dump_truck) depends_on not (A and B) or not not C on_done "
        "S=\"a \\\"q\\\"\"\n",
        "1. dump_soil(dump_truck) depends_on A and (B and C) or (D or E)\n",
        "1. move(machine=dump_truck, destination=dumping_site) on_done F=-2.5\n",
        "```\n1) gather(excavator, mound)  #  spaced   out  \n```\nG_FLG - x\n",
        // Found by the fuzzer: doubles print with exponents, which must parse back.
        "1. dump_soil(dump_truck) on_done X=2.0000000081759363e-08, Y=1E+300, Z=-3e2\n",
        // Found by the fuzzer: an empty description continued on the next line.
        "1. dump_soil(dump_truck)\n\nA_FLG:\n  text # here\n",
        // Found by the fuzzer: a quoted argument that is no plain name stays quoted.
        "1. move(dump_truck, 'dum1. initial_pose(x) # y')\n"));

TEST(Printer, CanonicalForm) {
  EXPECT_EQ(reprint("1.   move( dump_truck ,loading_site )depends_on A == true   on_done B = "
                    "True#  go\n"),
            "1. move(dump_truck, loading_site) depends_on A==true on_done B=true # go\n");
  EXPECT_EQ(reprint("1. dump_soil(dump_truck) depends_on A || B && !C\n"),
            "1. dump_soil(dump_truck) depends_on A or B and not C\n");
}

TEST(Printer, ValuesRoundTripTheirType) {
  EXPECT_EQ(print_value(common::FlagValue{2.0}), "2.0");
  EXPECT_EQ(print_value(common::FlagValue{std::int64_t{2}}), "2");
  EXPECT_EQ(print_value(common::FlagValue{std::string("x\\y")}), "\"x\\\\y\"");
}

}  // namespace
}  // namespace tandem::planner
