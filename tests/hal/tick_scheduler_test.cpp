// The wall-clock tick scheduler on a manual clock: the "sleep" moves the clock, so the
// tests never wait.

#include "hal/tick_scheduler.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

#include "hal/clock.hpp"
#include "hal/steady_clock.hpp"

namespace tandem::hal {
namespace {

TEST(TickScheduler, KeepsThePeriodWhenTheWorkFits) {
  ManualClock clock;
  double wake_late = 0.001;
  TickScheduler ticks(
      clock, [&](double t) { clock.set(t + wake_late); }, 0.1);
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(ticks.wait(), 0.1 * k);
    clock.advance(0.03);  // the tick's work
  }
  EXPECT_TRUE(ticks.overruns().empty());
  ASSERT_EQ(ticks.lateness().size(), 5u);
  // The first tick is due at once (the clock reads 0): not late.
  EXPECT_DOUBLE_EQ(ticks.lateness()[0], 0);
  EXPECT_NEAR(ticks.lateness()[3], wake_late, 1e-12);
}

// Work of 0.35 s in a 0.1 s period: the three ticks passed are skipped, not run in a
// burst, and the overrun is reported with its length.
TEST(TickScheduler, SkipsTheTicksAnOverrunPassedAndReportsIt) {
  ManualClock clock;
  TickScheduler ticks(
      clock, [&](double t) { clock.set(t); }, 0.1);
  EXPECT_DOUBLE_EQ(ticks.wait(), 0.0);
  clock.advance(0.35);
  EXPECT_NEAR(ticks.wait(), 0.3, 1e-12) << "the latest tick passed, at once";
  ASSERT_EQ(ticks.overruns().size(), 1u);
  EXPECT_NEAR(ticks.overruns()[0].due_s, 0.1, 1e-12);
  EXPECT_NEAR(ticks.overruns()[0].late_s, 0.25, 1e-12);
  EXPECT_EQ(ticks.overruns()[0].skipped, 2);
  EXPECT_NEAR(ticks.wait(), 0.4, 1e-12) << "then on the period again";
  EXPECT_NEAR(clock.now(), 0.4, 1e-12);
  // Late by less than a period: kept late, no overrun.
  clock.set(0.55);
  EXPECT_NEAR(ticks.wait(), 0.5, 1e-12);
  EXPECT_EQ(ticks.overruns().size(), 1u);
}

TEST(TickScheduler, RefusesANonPositivePeriod) {
  ManualClock clock;
  EXPECT_THROW(TickScheduler(
                   clock, [](double) {}, 0),
               std::invalid_argument);
  EXPECT_THROW(SteadyClock(0), std::invalid_argument);
}

// The steady clock runs `speed` times faster, and sleeping until a time returns no
// earlier than that time (an event bound, not a fixed sleep: the assertion is on order).
TEST(SteadyClock, RunsAtItsSpeedAndSleepsUntilATime) {
  const SteadyClock fast(50);
  const auto wall = std::chrono::steady_clock::now();
  fast.sleep_until(1.0);  // 20 ms of wall time
  EXPECT_GE(fast.now(), 1.0);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  EXPECT_GE(elapsed, 0.019);
  EXPECT_LT(elapsed, 5.0) << "generous: a loaded machine";
}

}  // namespace
}  // namespace tandem::hal
