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
  // ... and, once the action runs, the gate is reset (3.8.7 halts every other child).
  EXPECT_EQ(r.take(), "3:SUCCESS 3:IDLE 2:SUCCESS 4:RUNNING 2:IDLE");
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

// 3.8.0 to 3.8.5 halted only the children after the running one, 3.8.6 only those
// before it; 3.8.7 (ROS 2 Humble's from mid-2024) and 4.x every other child, as
// recorded in tests/executor/conformance/v3_reactive_*.trace.
TEST(Dialects, ReactiveSequenceHaltsEveryOtherChildIn387And4x) {
  const char* body =
      "<ReactiveSequence><TestAction running_ticks=\"1\"/><TestAction running_ticks=\"5\"/>"
      "</ReactiveSequence>";
  for (const std::string& xml : {v3(body), v4(body)}) {
    TreeRunner r(xml);
    EXPECT_EQ(r.tick(), NodeStatus::kRunning);  // child 1 running
    EXPECT_EQ(r.tick(), NodeStatus::kRunning);  // child 1 done, child 2 running
    EXPECT_EQ(r.tree().nodes()[1]->status(), NodeStatus::kIdle) << xml;
  }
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

TEST(Dialects, TheChoiceSaysWhyAndATreeNodesModelDecidesNothing) {
  const DialectChoice tagged = choose_dialect(
      "<root>\n<BehaviorTree ID=\"A\">\n<Action ID=\"AlwaysSuccess\"/></BehaviorTree></root>");
  EXPECT_EQ(tagged.dialect, Dialect::kRos2Tms);
  EXPECT_EQ(tagged.reason, "<Action ID=...> at line 3");
  EXPECT_EQ(choose_dialect(v3("<AlwaysSuccess/>")).reason, "BTCPP_format=\"3\"");
  // Groot2 writes a model of the nodes, in v3 style, into 4.x files too.
  const DialectChoice modelled = choose_dialect(
      "<root><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree><TreeNodesModel>"
      "<Action ID=\"Mine\"/></TreeNodesModel></root>");
  EXPECT_EQ(modelled.dialect, Dialect::kBtcpp4);
  const DialectChoice plus =
      choose_dialect("<root><BehaviorTree ID=\"A\"><SubTreePlus ID=\"B\"/></BehaviorTree></root>");
  EXPECT_EQ(plus.dialect, Dialect::kRos2Tms);
  EXPECT_EQ(plus.reason, "SubTreePlus (BehaviorTree.CPP 3.x) at line 1");
}

// <SubTree ID="Inner" x="outer"/>: in 3.x the value is the parent's key, so what the
// subtree writes to x lands in `outer`; in 4.x it is a literal, and `outer` is untouched.
TEST(Dialects, ASubTreeAttributeIsAKeyIn3xAndALiteralIn4x) {
  const std::string trees =
      "<BehaviorTree ID=\"Main\"><Sequence><SetBlackboard value=\"7\" output_key=\"outer\"/>"
      "<SubTree ID=\"Inner\" x=\"outer\"/></Sequence></BehaviorTree>"
      "<BehaviorTree ID=\"Inner\"><SetBlackboard value=\"9\" output_key=\"x\"/></BehaviorTree>";
  TreeRunner r3("<root BTCPP_format=\"3\" main_tree_to_execute=\"Main\">" + trees + "</root>");
  EXPECT_EQ(r3.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(common::to_string(*r3.tree().blackboard().get("outer")), "9");
  TreeRunner r4("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">" + trees + "</root>");
  EXPECT_EQ(r4.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(common::to_string(*r4.tree().blackboard().get("outer")), "7");
}

}  // namespace
}  // namespace tandem::executor::testing
