// Sensing flags that go stale read as unknown, on an injected clock.

#include "executor/fresh_flags.hpp"

#include <gtest/gtest.h>

#include "hal/clock.hpp"

namespace tandem::executor {
namespace {

TEST(FreshFlags, AGuardedFlagIsUnknownUntilConfirmedAndAgainOnceTooOld) {
  MemoryGlobalBlackboard store;
  ASSERT_FALSE(store.write("SENSING_ARRIVAL_FLG", Value{true}, "sensing", 0));
  ASSERT_FALSE(store.write("TRUCK_DONE_FLG", Value{true}, "dump_truck", 0));
  hal::ManualClock clock;
  FreshFlags flags(store, clock, {{"SENSING_ARRIVAL_FLG", 5.5}});
  EXPECT_FALSE(flags.read("SENSING_ARRIVAL_FLG")) << "never confirmed: unknown";
  EXPECT_TRUE(flags.read("TRUCK_DONE_FLG")) << "a plan's own flag does not go stale";
  flags.confirm("SENSING_ARRIVAL_FLG", 0.0);
  ASSERT_TRUE(flags.read("SENSING_ARRIVAL_FLG"));
  EXPECT_EQ(std::get<bool>(flags.read("SENSING_ARRIVAL_FLG")->value), true);
  clock.set(5.5);
  EXPECT_TRUE(flags.read("SENSING_ARRIVAL_FLG")) << "at the bound, still fresh";
  clock.set(5.6);
  EXPECT_FALSE(flags.read("SENSING_ARRIVAL_FLG")) << "sensing fell silent";
  EXPECT_TRUE(flags.stale("SENSING_ARRIVAL_FLG"));
  // An older confirmation arriving late changes nothing; a newer one revives it.
  flags.confirm("SENSING_ARRIVAL_FLG", -1.0);
  EXPECT_TRUE(flags.stale("SENSING_ARRIVAL_FLG"));
  flags.confirm("SENSING_ARRIVAL_FLG", 5.0);
  EXPECT_FALSE(flags.stale("SENSING_ARRIVAL_FLG"));
  // Writes go through, audited by the store.
  EXPECT_FALSE(flags.write("SENSING_ARRIVAL_FLG", Value{false}, "sensing", 5.6));
  EXPECT_EQ(std::get<bool>(store.read("SENSING_ARRIVAL_FLG")->value), false);
  EXPECT_EQ(flags.audit().size(), store.audit().size());
}

}  // namespace
}  // namespace tandem::executor
