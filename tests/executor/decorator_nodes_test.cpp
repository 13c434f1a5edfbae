// Conformance of decorators and leaves with BehaviorTree.CPP 4.x, tick by tick.

#include <gtest/gtest.h>

#include "tree_runner.hpp"

namespace tandem::executor::testing {
namespace {

TEST(Inverter, SwapsCompletionAndPassesRunning) {
  TreeRunner r(v4("<Inverter><TestAction running_ticks=\"1\"/></Inverter>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  TreeRunner f(v4("<Inverter><AlwaysFailure/></Inverter>"));
  EXPECT_EQ(f.tick(), NodeStatus::kSuccess);
}

TEST(ForceStatus, ForcesOnlyCompletion) {
  TreeRunner s(
      v4("<ForceSuccess><TestAction running_ticks=\"1\" result=\"FAILURE\"/></ForceSuccess>"));
  EXPECT_EQ(s.tick(), NodeStatus::kRunning);
  EXPECT_EQ(s.tick(), NodeStatus::kSuccess);
  TreeRunner f(v4("<ForceFailure><AlwaysSuccess/></ForceFailure>"));
  EXPECT_EQ(f.tick(), NodeStatus::kFailure);
}

TEST(Repeat, StopsAtTheFirstFailure) {
  TreeRunner r(
      v4("<Repeat num_cycles=\"5\"><ScriptCondition code=\"n := n + 1; n &lt; 3\"/>"
         "</Repeat>"));
  r.tree().blackboard().set("n", std::int64_t{0});
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  EXPECT_EQ(r.tree().blackboard().get("n"), Value{3.0});
}

TEST(Repeat, AsynchronousChildDoesNotYieldBetweenCycles) {
  // The child was RUNNING before it succeeded, so 4.x loops on in the same tick.
  TreeRunner r(v4("<Repeat num_cycles=\"2\"><TestAction running_ticks=\"1\"/></Repeat>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "1:RUNNING 2:RUNNING");
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);  // cycle 1 ends, cycle 2 starts at once
  EXPECT_EQ(r.take(), "2:SUCCESS 2:IDLE 2:RUNNING");
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
}

TEST(KeepRunningUntilFailure, RunsUntilTheChildFails) {
  TreeRunner r(
      v4("<KeepRunningUntilFailure><ScriptCondition code=\"ok\"/>"
         "</KeepRunningUntilFailure>"));
  r.tree().blackboard().set("ok", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.tree().blackboard().set("ok", false);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
}

// Deliberate difference: BehaviorTree.CPP halts the child from its timer thread the
// moment the time is up; here the deadline is checked at the next tick on the
// injected clock, which under a fixed tick rate is the tick BehaviorTree.CPP's
// wake-up would also produce, and keeps runs deterministic.
TEST(Timeout, HaltsAChildThatRunsTooLong) {
  TreeRunner r(v4("<Timeout msec=\"250\"><TestAction running_ticks=\"10\"/></Timeout>"));
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);  // t = 0
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);  // t = 0.1
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);  // t = 0.2
  r.take();
  EXPECT_EQ(r.tick(0.1), NodeStatus::kFailure);  // t = 0.3 > 0.25
  EXPECT_EQ(r.take(), "H:2 2:IDLE 1:FAILURE 1:IDLE");
  TreeRunner quick(v4("<Timeout msec=\"250\"><TestAction running_ticks=\"1\"/></Timeout>"));
  EXPECT_EQ(quick.tick(), NodeStatus::kRunning);
  EXPECT_EQ(quick.tick(), NodeStatus::kSuccess);
}

TEST(Delay, WaitsOnTheClockThenTicksTheChild) {
  TreeRunner r(v4("<Delay delay_msec=\"300\"><AlwaysSuccess/></Delay>"));
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(0.1), NodeStatus::kSuccess);  // t = 0.3
  // Once it has completed, the next run waits again.
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
}

TEST(RunOnce, SkipsAfterTheFirstCompletionOrRepeatsTheResult) {
  TreeRunner skip(v4("<Sequence><RunOnce><AlwaysFailure/></RunOnce><AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(skip.tick(), NodeStatus::kFailure);
  EXPECT_EQ(skip.tick(), NodeStatus::kSuccess);  // RunOnce SKIPPED now
  TreeRunner keep(v4("<RunOnce then_skip=\"false\"><AlwaysFailure/></RunOnce>"));
  EXPECT_EQ(keep.tick(), NodeStatus::kFailure);
  EXPECT_EQ(keep.take(), "1:RUNNING 2:FAILURE 2:IDLE 1:FAILURE 1:IDLE");
  EXPECT_EQ(keep.tick(), NodeStatus::kFailure);
  EXPECT_EQ(keep.take(), "1:FAILURE 1:IDLE");  // the child is not ticked again
}

TEST(Precondition, TicksTheChildOnlyWhileTheScriptHolds) {
  TreeRunner r(v4("<Precondition if=\"armed\" else=\"SKIPPED\"><AlwaysSuccess/></Precondition>"));
  r.tree().blackboard().set("armed", false);
  EXPECT_EQ(r.tick(), NodeStatus::kSkipped);
  r.tree().blackboard().set("armed", true);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  // A status that is none is refused when the tree loads (xml_loader_test: port types).
  const TreeLoadResult bad = load_tree_xml(
      v4("<Precondition if=\"true\" else=\"MAYBE\"><AlwaysSuccess/></Precondition>"), "t.xml");
  EXPECT_FALSE(bad.tree);
}

TEST(SetBlackboard, WritesTypedValuesAndCopiesEntries) {
  TreeRunner r(
      v4("<Sequence><SetBlackboard value=\"3\" output_key=\"n\"/>"
         "<SetBlackboard value=\"{n}\" output_key=\"{m}\"/>"
         "<ScriptCondition code=\"m + 1 == 4\"/></Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("m"), Value{std::int64_t{3}});
}

TEST(Sleep, RunsForItsDuration) {
  TreeRunner r(v4("<Sleep msec=\"200\"/>"));
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(0.1), NodeStatus::kSuccess);
  TreeRunner zero(v4("<Sleep msec=\"0\"/>"));
  EXPECT_EQ(zero.tick(), NodeStatus::kSuccess);
}

TEST(TestAction, RunsThenReturnsItsResult) {
  TreeRunner r(v4("<TestAction running_ticks=\"2\" result=\"SKIPPED\"/>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kSkipped);
  TreeRunner bad(v4("<TestAction result=\"RUNNING\"/>"));
  EXPECT_THROW(bad.tick(), RuntimeError);
}

TEST(InputPorts, MissingBlackboardEntryIsARuntimeErrorNamingTheNode) {
  TreeRunner r(v4("<Sleep msec=\"{duration}\"/>"));
  try {
    r.tick();
    FAIL();
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("Main/Sleep (uid 1): input port 'msec' has no value"),
              std::string::npos)
        << e.what();
  }
}

// Deliberate difference: a 3.8 RetryUntilSuccessful with a huge finite count spins
// inside one tick in BehaviorTree.CPP; here it yields after 1000 attempts in a tick
// so that a bad tree cannot hang a rehearsal.
TEST(Dialects38, HugeFiniteRetryYieldsInsteadOfHanging) {
  TreeRunner r(
      v3("<RetryUntilSuccessful num_attempts=\"1000000000\"><AlwaysFailure/>"
         "</RetryUntilSuccessful>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_TRUE(r.tree().waiting());
}

}  // namespace
}  // namespace tandem::executor::testing
