// The same tree in both dialects, where BehaviorTree.CPP 3.8 and 4.x differ (DESIGN.md,
// "Two semantics that decide whether real trees work").

#include <gtest/gtest.h>

#include "tree_runner.hpp"

namespace tandem::executor::testing {
namespace {

// A gate over a flag, reactive over a long action, as the paper's template builds it.
constexpr const char* kGate =
    "<ReactiveSequence>"
    "<RetryUntilSuccessful num_attempts=\"-1\"><ScriptCondition code=\"ready\"/>"
    "</RetryUntilSuccessful>"
    "<TestAction running_ticks=\"3\"/>"
    "</ReactiveSequence>";

TEST(Dialects, RetryForeverYieldsRunningEachTickIn4x) {
  TreeRunner r(v4(kGate));
  r.tree().blackboard().set("ready", false);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_FALSE(r.tree().waiting());
  r.take();
  r.tree().blackboard().set("ready", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "3:SUCCESS 3:IDLE 2:SUCCESS 4:RUNNING 2:IDLE");
}

TEST(Dialects, RetryForeverIsABlockingWaitIn38) {
  TreeRunner r(v3(kGate));
  r.tree().blackboard().set("ready", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_TRUE(r.tree().waiting());
  r.take();
  // Each later tick polls the condition again and nothing else: the tick is still
  // "inside" the retry loop.
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "3:FAILURE 3:IDLE");
  r.tree().blackboard().set("ready", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_FALSE(r.tree().waiting());
  EXPECT_EQ(r.take(), "3:SUCCESS 3:IDLE 2:SUCCESS 4:RUNNING");
}

// The gate turns false while its own action runs.
TEST(Dialects, FalsifiedGateHaltsTheActionIn4x) {
  TreeRunner r(v4(kGate));
  r.tree().blackboard().set("ready", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.take();
  r.tree().blackboard().set("ready", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  // 4.x: the retry returns RUNNING, and the ReactiveSequence halts its running action.
  EXPECT_EQ(r.take(), "2:RUNNING 3:FAILURE 3:IDLE H:4 4:IDLE");
}

TEST(Dialects, FalsifiedGateBlocksTheTreeButHaltsNothingIn38) {
  TreeRunner r(v3(kGate));
  r.tree().blackboard().set("ready", true);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.take();
  r.tree().blackboard().set("ready", false);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_TRUE(r.tree().waiting());
  const std::string trace = r.take();
  EXPECT_EQ(trace.find("H:"), std::string::npos) << trace;
  // The action is still RUNNING (its machine goes on), but it is never ticked again.
  EXPECT_EQ(r.tree().nodes()[3]->status(), NodeStatus::kRunning);
}

TEST(Dialects, FiniteRetryLoopsInsideOneTickIn38) {
  TreeRunner r(
      v3("<RetryUntilSuccessful num_attempts=\"3\"><AlwaysFailure/>"
         "</RetryUntilSuccessful>"));
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  TreeRunner r4(
      v4("<RetryUntilSuccessful num_attempts=\"3\"><AlwaysFailure/>"
         "</RetryUntilSuccessful>"));
  EXPECT_EQ(r4.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r4.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r4.tick(), NodeStatus::kFailure);
}

TEST(Dialects, RepeatYieldsBetweenSynchronousCyclesIn4x) {
  TreeRunner r4(v4("<Repeat num_cycles=\"3\"><AlwaysSuccess/></Repeat>"));
  EXPECT_EQ(r4.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r4.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r4.tick(), NodeStatus::kSuccess);
  TreeRunner r3(v3("<Repeat num_cycles=\"3\"><AlwaysSuccess/></Repeat>"));
  EXPECT_EQ(r3.tick(), NodeStatus::kSuccess);
}

TEST(Dialects, ReactiveSequenceIn38HaltsOnlyLaterChildren) {
  const char* body =
      "<ReactiveSequence><TestAction running_ticks=\"1\"/><TestAction running_ticks=\"5\"/>"
      "</ReactiveSequence>";
  TreeRunner r(v3(body));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);  // child 1 running
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);  // child 1 done, child 2 running
  // 3.8 keeps child 1's SUCCESS; 4.x would reset it to IDLE.
  EXPECT_EQ(r.tree().nodes()[1]->status(), NodeStatus::kSuccess);
  TreeRunner r4(v4(body));
  r4.tick();
  r4.tick();
  EXPECT_EQ(r4.tree().nodes()[1]->status(), NodeStatus::kIdle);
}

TEST(Dialects, DetectedFromTheDocument) {
  EXPECT_EQ(detect_dialect(v4("<AlwaysSuccess/>")), Dialect::kBtcpp4);
  EXPECT_EQ(detect_dialect(v3("<AlwaysSuccess/>")), Dialect::kRos2Tms);
  EXPECT_EQ(detect_dialect("<root><BehaviorTree ID=\"A\"><Action ID=\"AlwaysSuccess\"/>"
                           "</BehaviorTree></root>"),
            Dialect::kRos2Tms);
  EXPECT_EQ(detect_dialect("<root><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>"),
            Dialect::kBtcpp4);
}

}  // namespace
}  // namespace tandem::executor::testing
