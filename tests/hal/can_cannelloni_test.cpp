// cannelloni's UDP framing, byte for byte as its documentation gives it, and every
// way a packet can be broken named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hal/can/cannelloni.hpp"

namespace tandem::hal::can {
namespace {

using ::testing::HasSubstr;

TEST(CanCannelloni, PacketsAreFramedAsCannelloniVersion2) {
  CanFrame a;
  a.id = 0x0C102001u;
  a.size = 3;
  a.data = {0xAA, 0xBB, 0xCC};
  CanFrame b;
  b.extended = false;
  b.id = 0x123;
  b.size = 0;
  const std::vector<std::uint8_t> p = encode_cannelloni(7, {a, b});
  const std::vector<std::uint8_t> expected = {2,    0,    7,    0,    2,  // header
                                              0x8C, 0x10, 0x20, 0x01, 3,    0xAA, 0xBB,
                                              0xCC, 0x00, 0x00, 0x01, 0x23, 0};
  EXPECT_EQ(p, expected);
  std::string error;
  const auto back = decode_cannelloni(p.data(), p.size(), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->sequence, 7);
  ASSERT_EQ(back->frames.size(), 2u);
  EXPECT_EQ(back->frames[0], a);
  EXPECT_EQ(back->frames[1], b);
}

TEST(CanCannelloni, BrokenPacketsAreNamed) {
  const std::vector<std::uint8_t> good = encode_cannelloni(1, {CanFrame{}});
  const auto error_of = [](std::vector<std::uint8_t> p) {
    std::string e;
    EXPECT_FALSE(decode_cannelloni(p.data(), p.size(), e));
    return e;
  };
  EXPECT_THAT(error_of({2, 0}), HasSubstr("shorter than the 5-byte header"));
  auto v = good;
  v[0] = 1;
  EXPECT_THAT(error_of(v), HasSubstr("version 1"));
  v = good;
  v[1] = 1;
  EXPECT_THAT(error_of(v), HasSubstr("not DATA"));
  v = good;
  v[4] = 2;
  EXPECT_THAT(error_of(v), HasSubstr("cut off"));
  v = good;
  v[9] = 0x88;
  EXPECT_THAT(error_of(v), HasSubstr("CAN FD"));
  v = good;
  v.push_back(0);
  EXPECT_THAT(error_of(v), HasSubstr("after the last"));
}

}  // namespace
}  // namespace tandem::hal::can
