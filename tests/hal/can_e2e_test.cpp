// End-to-end protection: the CRC is SAE J1850's (its check value), and the receiver
// takes a message once, in order, intact and under its own identifier.

#include <gtest/gtest.h>

#include "hal/can/e2e.hpp"

namespace tandem::hal::can {
namespace {

TEST(CanE2e, TheCrcIsSaeJ1850) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8_j1850(check, sizeof check), 0x4B);  // the catalogued check value
}

TEST(CanE2e, CorruptedRepeatedAndStaleMessagesAreRejectedAndCounted) {
  E2eReceiver rx(2);
  std::vector<std::uint8_t> m = {1, 2, 3, 4, 5, 6, 0, 0};
  protect(m, 0x10, 0);
  EXPECT_EQ(rx.check(0x20, 0x10, m), E2eVerdict::kOk);
  EXPECT_EQ(rx.check(0x20, 0x10, m), E2eVerdict::kRepeated);
  std::vector<std::uint8_t> flipped = m;
  protect(flipped, 0x10, 1);
  flipped[2] ^= 0x04;
  EXPECT_EQ(rx.check(0x20, 0x10, flipped), E2eVerdict::kBadCrc);
  // Under another message's identifier the same bytes fail the CRC.
  std::vector<std::uint8_t> next = m;
  protect(next, 0x10, 1);
  EXPECT_EQ(rx.check(0x20, 0x11, next), E2eVerdict::kBadCrc);
  EXPECT_EQ(rx.check(0x20, 0x10, next), E2eVerdict::kOk);
  // Two lost (counter 2 and 3), then 4 arrives: taken, and the loss counted.
  std::vector<std::uint8_t> later = m;
  protect(later, 0x10, 4);
  EXPECT_EQ(rx.check(0x20, 0x10, later), E2eVerdict::kOk);
  EXPECT_EQ(rx.stats().lost, 2);
  // Counter 3 after 4: older than the last taken.
  std::vector<std::uint8_t> old = m;
  protect(old, 0x10, 3);
  EXPECT_EQ(rx.check(0x20, 0x10, old), E2eVerdict::kStale);
  // Another sender has counters of its own.
  EXPECT_EQ(rx.check(0x21, 0x10, old), E2eVerdict::kOk);
  // After a reset (the sender's link was lost), anything intact starts afresh.
  rx.reset(0x20);
  EXPECT_EQ(rx.check(0x20, 0x10, old), E2eVerdict::kOk);
  EXPECT_EQ(rx.stats().bad_crc, 2);
  EXPECT_EQ(rx.stats().repeated, 1);
  EXPECT_EQ(rx.stats().stale, 1);
  EXPECT_EQ(rx.check(0x20, 0x10, {1}), E2eVerdict::kTooShort);
}

}  // namespace
}  // namespace tandem::hal::can
