// The multi-frame transport: any size from 9 to 1785 bytes comes back whole; a packet
// out of sequence, a new announcement mid-way or a gap past T1 drops the message.

#include <gtest/gtest.h>

#include "hal/can/multi_frame.hpp"

namespace tandem::hal::can {
namespace {

std::vector<std::uint8_t> bytes(std::size_t n) {
  std::vector<std::uint8_t> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = static_cast<std::uint8_t>(k * 37 + 11);
  return out;
}

TEST(CanMultiFrame, EverySizeComesBackWhole) {
  for (std::size_t n : {9u, 13u, 14u, 15u, 100u, 1784u, 1785u}) {
    const J1939Id from{3, 0x13, 0x20, 0x01};
    const std::vector<CanFrame> frames = segment(from, bytes(n));
    ASSERT_EQ(frames.size(), 1 + (n + 6) / 7) << n;
    Reassembler r;
    std::optional<Reassembled> done;
    for (const CanFrame& f : frames) {
      EXPECT_FALSE(done) << "complete before the last packet";
      done = r.feed(f, 0.0);
    }
    ASSERT_TRUE(done) << n;
    EXPECT_EQ(done->bytes, bytes(n));
    EXPECT_EQ(done->pdu_format, 0x13);
    EXPECT_EQ(done->source, 0x01);
    EXPECT_EQ(done->destination, 0x20);
  }
  EXPECT_TRUE(segment({3, 0x13, 0x20, 0x01}, bytes(8)).empty());
  EXPECT_TRUE(segment({3, 0x13, 0x20, 0x01}, bytes(1786)).empty());
}

TEST(CanMultiFrame, BrokenSequencesAreDroppedAndCounted) {
  const J1939Id from{3, 0x13, 0x20, 0x01};
  const std::vector<CanFrame> frames = segment(from, bytes(30));  // 5 packets
  Reassembler r;
  // Packet 3 lost.
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (k != 3) {
      EXPECT_FALSE(r.feed(frames[k], 0.0));
    }
  }
  EXPECT_EQ(r.stats().out_of_sequence, 1);
  // A gap longer than T1.
  EXPECT_FALSE(r.feed(frames[0], 0.0));
  EXPECT_FALSE(r.feed(frames[1], 0.5));
  EXPECT_FALSE(r.feed(frames[2], 1.4));
  EXPECT_EQ(r.stats().timed_out, 1);
  // Announced again mid-way: the new message wins, whole.
  EXPECT_FALSE(r.feed(frames[0], 2.0));
  EXPECT_FALSE(r.feed(frames[1], 2.0));
  std::optional<Reassembled> done;
  for (const CanFrame& f : frames) done = r.feed(f, 2.0);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->bytes, bytes(30));
  EXPECT_EQ(r.stats().interrupted, 1);
  // A malformed announcement is ignored.
  CanFrame bad = frames[0];
  bad.data[3] = 99;
  EXPECT_FALSE(r.feed(bad, 3.0));
  EXPECT_EQ(r.stats().malformed, 1);
}

}  // namespace
}  // namespace tandem::hal::can
