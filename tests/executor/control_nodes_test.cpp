// Conformance of control nodes with BehaviorTree.CPP 4.x, tick by tick. Expected
// traces are written as "uid:STATUS" in the order BehaviorTree.CPP emits them; uids
// count from 1 in pre-order.

#include <gtest/gtest.h>

#include "tree_runner.hpp"

namespace tandem::executor::testing {
namespace {

TEST(Sequence, TicksChildrenInOrderAndResetsThem) {
  TreeRunner r(v4("<Sequence><AlwaysSuccess/><TestAction running_ticks=\"1\"/></Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "1:RUNNING 2:SUCCESS 3:RUNNING");
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  // A running Sequence does not re-tick its completed first child.
  EXPECT_EQ(r.take(), "3:SUCCESS 2:IDLE 3:IDLE 1:SUCCESS 1:IDLE");
}

TEST(Sequence, FailureResetsAndRestartsFromTheFirstChild) {
  TreeRunner r(
      v4("<Sequence><AlwaysSuccess/><TestAction running_ticks=\"1\" result=\"FAILURE\"/>"
         "</Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.take();
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  EXPECT_EQ(r.take(), "3:FAILURE 2:IDLE 3:IDLE 1:FAILURE 1:IDLE");
}

TEST(SequenceWithMemory, ResumesAtTheFailedChild) {
  TreeRunner r(
      v4("<SequenceWithMemory><Script code=\"n := (n == 0) ? 1 : 2\"/>"
         "<ScriptCondition code=\"ok\"/></SequenceWithMemory>"));
  r.tree().blackboard().set("n", std::int64_t{0});
  r.tree().blackboard().set("ok", false);
  // 4.10's wake-up rule: the Script started and succeeded within the tick, so the node
  // hands back the flow before the next child.
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  r.tree().blackboard().set("ok", true);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  // The Script ran once: the third tick began at the ScriptCondition.
  EXPECT_EQ(r.tree().blackboard().get("n"), Value{std::int64_t{1}});
}

TEST(ReactiveSequence, HaltsTheRunningActionWhenAnEarlierConditionTurnsFalse) {
  TreeRunner r(
      v4("<ReactiveSequence><ScriptCondition code=\"go\"/>"
         "<TestAction running_ticks=\"5\"/></ReactiveSequence>"));
  r.tree().blackboard().set("go", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  // 4.x resets the other children when one is RUNNING: the condition goes back to IDLE.
  EXPECT_EQ(r.take(), "1:RUNNING 2:SUCCESS 3:RUNNING 2:IDLE");
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "2:SUCCESS 2:IDLE");
  r.tree().blackboard().set("go", false);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  // Children are reset in order: the condition first, then the halted action.
  EXPECT_EQ(r.take(), "2:FAILURE 2:IDLE H:3 3:IDLE 1:FAILURE 1:IDLE");
}

TEST(Fallback, StopsAtTheFirstSuccess) {
  TreeRunner r(v4("<Fallback><AlwaysFailure/><AlwaysSuccess/><AlwaysFailure/></Fallback>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.take(), "1:RUNNING 2:FAILURE 3:SUCCESS 2:IDLE 3:IDLE 1:SUCCESS 1:IDLE");
}

TEST(ReactiveFallback, RechecksEarlierChildrenAndHaltsTheRunningOne) {
  TreeRunner r(
      v4("<ReactiveFallback><ScriptCondition code=\"done\"/>"
         "<TestAction running_ticks=\"5\"/></ReactiveFallback>"));
  r.tree().blackboard().set("done", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.take();
  r.tree().blackboard().set("done", true);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.take(), "2:SUCCESS 2:IDLE H:3 3:IDLE 1:SUCCESS 1:IDLE");
}

TEST(Parallel, SucceedsAtSuccessCountAndHaltsTheRest) {
  TreeRunner r(
      v4("<Parallel success_count=\"1\" failure_count=\"2\">"
         "<TestAction running_ticks=\"1\"/><TestAction running_ticks=\"3\"/></Parallel>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.take(), "1:RUNNING 2:RUNNING 3:RUNNING 2:SUCCESS 2:IDLE H:3 3:IDLE 1:SUCCESS 1:IDLE");
}

TEST(Parallel, DefaultNeedsAllAndFailsAtOneFailure) {
  TreeRunner all(v4("<Parallel><AlwaysSuccess/><TestAction running_ticks=\"1\"/></Parallel>"));
  EXPECT_EQ(all.tick(), NodeStatus::kRunning);
  EXPECT_EQ(all.tick(), NodeStatus::kSuccess);
  TreeRunner one(v4("<Parallel><AlwaysFailure/><TestAction running_ticks=\"9\"/></Parallel>"));
  EXPECT_EQ(one.tick(), NodeStatus::kFailure);
}

TEST(Parallel, V3ThresholdNames) {
  TreeRunner r(
      v3("<Parallel success_threshold=\"1\" failure_threshold=\"1\"><AlwaysSuccess/>"
         "<Action ID=\"TestAction\" running_ticks=\"9\"/></Parallel>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
}

TEST(ParallelAll, WaitsForEveryChild) {
  TreeRunner r(
      v4("<ParallelAll max_failures=\"2\"><AlwaysFailure/>"
         "<TestAction running_ticks=\"2\"/></ParallelAll>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);  // one failure < max_failures
}

TEST(IfThenElse, ChoosesOnceAndRunsTheBranchToTheEnd) {
  TreeRunner r(
      v4("<IfThenElse><ScriptCondition code=\"c\"/><TestAction running_ticks=\"1\"/>"
         "<AlwaysFailure/></IfThenElse>"));
  r.tree().blackboard().set("c", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.tree().blackboard().set("c", false);  // not re-checked
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);  // now false: the else branch
}

TEST(WhileDoElse, SwitchesBranchWhenTheConditionChanges) {
  TreeRunner r(
      v4("<WhileDoElse><ScriptCondition code=\"c\"/><TestAction running_ticks=\"9\"/>"
         "<TestAction running_ticks=\"9\"/></WhileDoElse>"));
  r.tree().blackboard().set("c", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.take();
  r.tree().blackboard().set("c", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "2:FAILURE H:3 3:IDLE 4:RUNNING");
}

TEST(PreAndPostConditions, SkipIfSuccessIfWhileAndPost) {
  TreeRunner r(
      v4("<Sequence>"
         "<AlwaysFailure _skipIf=\"skip\"/>"
         "<AlwaysFailure _successIf=\"true\" _onSuccess=\"s := 1\"/>"
         "<TestAction running_ticks=\"3\" _while=\"keep\" _onHalted=\"h := 1\"/>"
         "</Sequence>"));
  r.tree().blackboard().set("skip", true);
  r.tree().blackboard().set("keep", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  // A skipped node stays IDLE: no status change is reported for uid 2.
  EXPECT_EQ(r.take(), "1:RUNNING 3:SUCCESS 4:RUNNING");
  EXPECT_EQ(r.tree().blackboard().get("s"), Value{std::int64_t{1}});
  r.tree().blackboard().set("keep", false);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("h"), Value{std::int64_t{1}});
}

TEST(PreAndPostConditions, AllChildrenSkippedSkipsTheSequence) {
  TreeRunner r(v4("<Sequence _onFailure=\"f := 1\"><AlwaysSuccess _skipIf=\"true\"/></Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSkipped);
  EXPECT_FALSE(r.tree().blackboard().contains("f"));
}

TEST(PreAndPostConditions, FailureIfAndPostRunOnCompletion) {
  TreeRunner r(v4("<AlwaysSuccess _failureIf=\"x &gt; 2\" _post=\"p := 'done'\"/>"));
  r.tree().blackboard().set("x", std::int64_t{3});
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  EXPECT_EQ(r.tree().blackboard().get("p"), Value{std::string("done")});
}

}  // namespace
}  // namespace tandem::executor::testing
