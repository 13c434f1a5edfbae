// The control nodes of BehaviorTree.CPP 4.10's library added after the first ones:
// AsyncSequence and AsyncFallback, SequenceStar, Switch2..Switch6 and TryCatch, with the
// semantics of its src/controls/*.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/executor/tree_runner.hpp"

namespace tandem::executor {
namespace {

using testing::TreeRunner;
using testing::v4;

TEST(AsyncSequence, HandsBackTheFlowAfterEachChildThatCompletedAtOnce) {
  TreeRunner r(
      v4("<AsyncSequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/>"
         "</AsyncSequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "1:RUNNING 2:SUCCESS");
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "3:SUCCESS");
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.take(), "4:SUCCESS 2:IDLE 3:IDLE 4:IDLE 1:SUCCESS 1:IDLE");
  // A plain Sequence runs the three in one tick.
  TreeRunner plain(v4("<Sequence><AlwaysSuccess/><AlwaysSuccess/><AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(plain.tick(), NodeStatus::kSuccess);
}

TEST(AsyncSequence, AConditionThatTurnsFalseBetweenChildrenStopsIt) {
  TreeRunner r(
      v4("<ReactiveSequence><ScriptCondition code=\"go\"/>"
         "<AsyncSequence><Script code=\"n += 1\"/><Script code=\"n += 10\"/>"
         "</AsyncSequence></ReactiveSequence>"));
  r.tree().blackboard().set("go", true);
  r.tree().blackboard().set("n", std::int64_t{0});
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  r.tree().blackboard().set("go", false);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  EXPECT_EQ(r.tree().blackboard().get("n"), Value{1.0})
      << "the second never ran (scripts compute in doubles)";
}

TEST(AsyncFallback, HandsBackTheFlowAfterEachChildThatFailedAtOnce) {
  TreeRunner r(v4("<AsyncFallback><AlwaysFailure/><AlwaysSuccess/></AsyncFallback>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "1:RUNNING 2:FAILURE");
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
}

TEST(SequenceStar, IsSequenceWithMemory) {
  TreeRunner r(
      v4("<SequenceStar><Script code=\"n += 1\"/><ScriptCondition code=\"ok\"/>"
         "</SequenceStar>"));
  r.tree().blackboard().set("n", std::int64_t{0});
  r.tree().blackboard().set("ok", false);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "the wake-up rule, as SequenceWithMemory";
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
  r.tree().blackboard().set("ok", true);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("n"), Value{1.0}) << "resumed at the failure";
}

// Switch3 with its cases 1, 42 and 666: which child ran, by the script each sets.
std::string chosen_for(const std::optional<Value>& variable) {
  TreeRunner r(
      v4("<Switch3 variable=\"{v}\" case_1=\"1\" case_2=\"42\" case_3=\"666\">"
         "<Script code=\"hit := 'one'\"/><Script code=\"hit := 'forty-two'\"/>"
         "<Script code=\"hit := 'six'\"/><Script code=\"hit := 'default'\"/></Switch3>"));
  if (variable) r.tree().blackboard().set("v", *variable);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  const std::optional<Value> hit = r.tree().blackboard().get("hit");
  return hit ? common::to_string(*hit) : "nothing";
}

TEST(Switch, ChoosesTheCaseAsTextIntegerOrNumberElseTheDefault) {
  EXPECT_EQ(chosen_for(Value{std::string("42")}), "forty-two");
  EXPECT_EQ(chosen_for(Value{std::int64_t{666}}), "six");
  EXPECT_EQ(chosen_for(Value{1.0}), "one") << "1.0 equals case 1 as a number";
  EXPECT_EQ(chosen_for(Value{std::string("42abc")}), "default") << "trailing text never matches";
  EXPECT_EQ(chosen_for(Value{std::string("7")}), "default");
  EXPECT_EQ(chosen_for(std::nullopt), "default") << "no variable: the default";
}

TEST(Switch, HaltsTheChildThatIsNoLongerChosen) {
  TreeRunner r(
      v4("<Switch2 variable=\"{v}\" case_1=\"a\" case_2=\"b\">"
         "<TestAction running_ticks=\"5\"/><TestAction running_ticks=\"5\"/>"
         "<AlwaysFailure/></Switch2>"));
  r.tree().blackboard().set("v", std::string("a"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  // Unlike the other controls, Switch's status follows its child's.
  EXPECT_EQ(r.take(), "2:RUNNING 1:RUNNING");
  r.tree().blackboard().set("v", std::string("b"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.take(), "H:2 2:IDLE 3:RUNNING");
  r.tree().blackboard().set("v", std::string("z"));
  EXPECT_EQ(r.tick(), NodeStatus::kFailure);
}

TEST(Switch, TheNumberOfChildrenIsTheCasesAndTheDefault) {
  const TreeLoadResult r = load_tree_xml(
      v4("<Switch3 variable=\"{v}\" case_1=\"1\"><AlwaysSuccess/><AlwaysSuccess/></Switch3>"),
      "switch.xml");
  EXPECT_FALSE(r.tree);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_THAT(r.diagnostics.front().format(), ::testing::HasSubstr("Switch3"));
}

TEST(TryCatch, AFailureInTheTryBlockRunsTheCatchBlockAndFails) {
  TreeRunner r(
      v4("<TryCatch><Script code=\"a := 1\"/><AlwaysFailure/><Script code=\"b := 1\"/>"
         "<TestAction running_ticks=\"1\" result=\"SUCCESS\"/></TryCatch>"));
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "the catch block runs for a tick";
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "whatever the catch block returned";
  EXPECT_FALSE(r.tree().blackboard().get("b")) << "the try block stopped at its failure";
}

TEST(TryCatch, ATryBlockThatSucceedsNeverRunsTheCatchBlock) {
  TreeRunner r(
      v4("<TryCatch><AlwaysSuccess/><AlwaysSuccess/><Script code=\"caught := true\"/>"
         "</TryCatch>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_FALSE(r.tree().blackboard().get("caught"));
}

TEST(TryCatch, CatchOnHaltRunsTheCatchBlockWhenTheTryBlockIsHalted) {
  for (const bool catch_on_halt : {false, true}) {
    TreeRunner r(v4(std::string("<ReactiveSequence><ScriptCondition code=\"go\"/>") +
                    "<TryCatch catch_on_halt=\"" + (catch_on_halt ? "true" : "false") +
                    "\"><TestAction running_ticks=\"5\"/><Script code=\"caught := true\"/>"
                    "</TryCatch></ReactiveSequence>"));
    r.tree().blackboard().set("go", true);
    EXPECT_EQ(r.tick(), NodeStatus::kRunning);
    r.tree().blackboard().set("go", false);
    EXPECT_EQ(r.tick(), NodeStatus::kFailure);
    EXPECT_EQ(r.tree().blackboard().get("caught").has_value(), catch_on_halt) << catch_on_halt;
  }
}

}  // namespace
}  // namespace tandem::executor
