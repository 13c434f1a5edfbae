// Where BehaviorTree.CPP 4.10's sources decide a detail our first version did otherwise:
// Precondition's status follows its child's and its script is not checked again while
// the child runs; Parallel counts skipped children in each tick alone; TestAction reads
// its ports when it starts. (SequenceWithMemory's wake-up rule: control_nodes_test.)

#include <gtest/gtest.h>

#include "tests/executor/tree_runner.hpp"

namespace tandem::executor {
namespace {

using testing::TreeRunner;
using testing::v4;

TEST(Precondition410, ItsStatusFollowsTheChildsAndTheScriptIsCheckedAtTheStart) {
  TreeRunner r(
      v4("<Precondition if=\"go\" else=\"FAILURE\"><TestAction running_ticks=\"2\"/>"
         "</Precondition>"));
  r.tree().blackboard().set("go", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "2:RUNNING 1:RUNNING");
  r.tree().blackboard().set("go", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "a running child goes on";
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "the next start checks the script again";
}

TEST(Precondition410, AHaltMakesTheNextStartCheckTheScript) {
  TreeRunner r(
      v4("<ReactiveSequence><ScriptCondition code=\"outer\"/>"
         "<Precondition if=\"go\" else=\"FAILURE\"><TestAction running_ticks=\"5\"/>"
         "</Precondition></ReactiveSequence>"));
  r.tree().blackboard().set("outer", true);
  r.tree().blackboard().set("go", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.tree().blackboard().set("outer", false);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);  // the Precondition is halted
  r.tree().blackboard().set("outer", true);
  r.tree().blackboard().set("go", false);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "checked again after the halt";
}

TEST(Parallel410, SkippedChildrenCountInTheirTickAlone) {
  TreeRunner r(
      v4("<Parallel success_count=\"-1\"><AlwaysSuccess _skipIf=\"skip\"/>"
         "<Sequence><TestAction running_ticks=\"1\"/><Script code=\"done := true\"/>"
         "</Sequence></Parallel>"));
  r.tree().blackboard().set("skip", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  // Counted across ticks, the two skips would end the node before its second child
  // finishes; counted per tick, the second child runs to its end.
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("done"), Value{true});
}

TEST(TestAction410, ReadsItsPortsWhenItStarts) {
  TreeRunner r(v4("<TestAction running_ticks=\"{k}\" result=\"{how}\"/>"));
  r.tree().blackboard().set("k", std::int64_t{2});
  r.tree().blackboard().set("how", std::string("FAILURE"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.tree().blackboard().set("k", std::int64_t{0});
  r.tree().blackboard().set("how", std::string("SUCCESS"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "still the 2 ticks it started with";
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "and the result it started with";
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess) << "the next start reads the new ports";
}

}  // namespace
}  // namespace tandem::executor
