#include "common/flag_value.hpp"

#include <gtest/gtest.h>

namespace tandem::common {
namespace {

TEST(FlagValue, ParsesAsMongoValueWriterTypesIt) {
  EXPECT_EQ(parse_flag_value("true"), FlagValue{true});
  EXPECT_EQ(parse_flag_value("false"), FlagValue{false});
  EXPECT_EQ(parse_flag_value("42"), FlagValue{std::int64_t{42}});
  EXPECT_EQ(parse_flag_value("-3"), FlagValue{std::int64_t{-3}});
  EXPECT_EQ(parse_flag_value("0.5"), FlagValue{0.5});
  EXPECT_EQ(parse_flag_value("True"), FlagValue{std::string("True")});
  EXPECT_EQ(parse_flag_value("1.2.3"), FlagValue{std::string("1.2.3")});
  EXPECT_EQ(parse_flag_value(""), FlagValue{std::string()});
  EXPECT_EQ(to_string(FlagValue{2.0}), "2.0");
  EXPECT_EQ(parse_flag_value(to_string(FlagValue{2.0})), FlagValue{2.0});
}

}  // namespace
}  // namespace tandem::common
