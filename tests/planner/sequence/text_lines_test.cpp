#include "planner/sequence/text_lines.hpp"

#include <gtest/gtest.h>

namespace tandem::planner {
namespace {

TEST(TextLines, SplitsOnEveryLineEnding) {
  const auto lines = split_and_fold_lines("a\r\nb\rc\nd");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1].text, "b");
  EXPECT_EQ(lines[3].number, 4);
  EXPECT_EQ(split_and_fold_lines("a\n").size(), 1u);
  EXPECT_EQ(split_and_fold_lines("").size(), 1u);
}

TEST(TextLines, FoldsTypographyAndKeepsOriginalColumns) {
  // “x” — y\t¬z
  const auto lines = split_and_fold_lines("\xE2\x80\x9Cx\xE2\x80\x9D \xE2\x80\x94 y\t\xC2\xACz");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].text, "\"x\" - y !z");
  EXPECT_EQ(lines[0].column_at(0), 1);
  EXPECT_EQ(lines[0].column_at(2), 3);   // closing quote is the 3rd character
  EXPECT_EQ(lines[0].column_at(4), 5);   // the dash
  EXPECT_EQ(lines[0].column_at(9), 10);  // z
  EXPECT_EQ(lines[0].invalid_utf8_column, 0);
}

TEST(TextLines, DropsZeroWidthAndByteOrderMark) {
  EXPECT_EQ(split_and_fold_lines("\xEF\xBB\xBF"
                                 "a\xE2\x80\x8B"
                                 "b")[0]
                .text,
            "ab");
}

TEST(TextLines, KeepsOtherUnicodeAndFlagsMalformedBytes) {
  const auto ok = split_and_fold_lines("待機");
  EXPECT_EQ(ok[0].text, "待機");
  EXPECT_EQ(ok[0].column_at(3), 2);
  const auto bad = split_and_fold_lines(
      "ab\xFF"
      "c\xE2\x82");
  EXPECT_EQ(bad[0].invalid_utf8_column, 3);
  const auto overlong = split_and_fold_lines("\xC0\xAF");
  EXPECT_EQ(overlong[0].invalid_utf8_column, 1);
}

}  // namespace
}  // namespace tandem::planner
