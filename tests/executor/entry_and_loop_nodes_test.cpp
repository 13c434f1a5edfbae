// The nodes of BehaviorTree.CPP 4.10's library that look at blackboard entries
// (UnsetBlackboard, WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate) and loop over
// queues (LoopInt, LoopBool, LoopDouble, LoopString).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/executor/tree_runner.hpp"

namespace tandem::executor {
namespace {

using testing::TreeRunner;
using testing::v4;

TEST(UnsetBlackboard, TheEntryIsAbsentUntilSetAgain) {
  TreeRunner r(v4("<Sequence><Script code=\"x := 1\"/><UnsetBlackboard key=\"x\"/></Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_FALSE(r.tree().blackboard().contains("x"));
  EXPECT_FALSE(r.tree().blackboard().sequence("x"));
  EXPECT_THAT(r.tree().blackboard().local_keys(), ::testing::IsEmpty());
  // A script that assigns it with ':=' brings it back; '=' finds nothing to assign.
  TreeRunner again(
      v4("<Sequence><Script code=\"x := 1\"/><UnsetBlackboard key=\"x\"/>"
         "<Script code=\"x := 7\"/></Sequence>"));
  EXPECT_EQ(again.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(again.tree().blackboard().get("x"), Value{std::int64_t{7}});
  TreeRunner assign(
      v4("<Sequence><Script code=\"x := 1\"/><UnsetBlackboard key=\"x\"/>"
         "<Script code=\"x = 7\"/></Sequence>"));
  EXPECT_THROW(assign.tick(), RuntimeError);
}

TEST(WasEntryUpdated, SaysWhetherTheEntryWasSetSinceItLastLooked) {
  TreeRunner r(v4("<WasEntryUpdated entry=\"{x}\"/>"));
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "no entry yet";
  r.tree().blackboard().set("x", std::int64_t{1});
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tick(), NodeStatus::kFailure) << "not set since";
  r.tree().blackboard().set("x", std::int64_t{1});
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess) << "set again, even to the same value";
}

TEST(WasEntryUpdated, AScriptsAssignmentIsAnUpdate) {
  TreeRunner r(
      v4("<Sequence><Script code=\"x := 0\"/><WasEntryUpdated entry=\"x\"/>"
         "<Script code=\"x += 1\"/><WasEntryUpdated entry=\"{x}\"/></Sequence>"));
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
}

TEST(SkipUnlessUpdated, TicksTheChildOnlyAfterAnUpdate) {
  TreeRunner r(
      v4("<SkipUnlessUpdated entry=\"{x}\"><Script code=\"n += 1\"/></SkipUnlessUpdated>"));
  r.tree().blackboard().set("n", std::int64_t{0});
  EXPECT_EQ(r.tick(), NodeStatus::kSkipped) << "no entry";
  r.tree().blackboard().set("x", true);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tick(), NodeStatus::kSkipped);
  EXPECT_EQ(r.tree().blackboard().get("n"), Value{1.0});
}

TEST(WaitValueUpdate, RunsUntilTheEntryIsUpdatedThenKeepsARunningChild) {
  TreeRunner r(
      v4("<WaitValueUpdate entry=\"{x}\"><TestAction running_ticks=\"1\"/>"
         "</WaitValueUpdate>"));
  r.tree().blackboard().set("x", std::int64_t{0});
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "x existed before: the first look counts";
  EXPECT_EQ(r.take(), "2:RUNNING 1:RUNNING") << "its status follows its child's";
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess) << "a running child is ticked on, updated or not";
  EXPECT_EQ(r.tick(), NodeStatus::kRunning) << "waiting for the next update";
  // Its own tick does not reset the child, but BehaviorTree.CPP's
  // DecoratorNode::executeTick does, after the decorator's change (recorded from it:
  // tests/executor/conformance/wait_value_update.trace).
  EXPECT_EQ(r.take(), "2:SUCCESS 1:SUCCESS 2:IDLE 1:IDLE 1:RUNNING");
}

TEST(LoopInt, TicksTheChildOncePerElementThenReturnsIfEmpty) {
  TreeRunner r(v4("<LoopInt queue=\"1;2;3\" value=\"{v}\"><Script code=\"sum += v\"/></LoopInt>"));
  r.tree().blackboard().set("sum", std::int64_t{0});
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.tick(), NodeStatus::kRunning) << k;
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(r.tree().blackboard().get("sum"), Value{6.0});
  EXPECT_EQ(r.tree().blackboard().get("v"), Value{std::int64_t{3}});
  TreeRunner empty(v4("<LoopInt queue=\"\" if_empty=\"FAILURE\"><AlwaysSuccess/></LoopInt>"));
  EXPECT_EQ(empty.tick(), NodeStatus::kFailure);
}

TEST(LoopString, AQueueOnTheBlackboardIsCopiedAndLeftAsItWas) {
  TreeRunner r(
      v4("<LoopString queue=\"{q}\" value=\"{v}\"><Script code=\"all := all + v\"/>"
         "</LoopString>"));
  r.tree().blackboard().set("q", std::string("ab;cd;"));
  r.tree().blackboard().set("all", std::string());
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kRunning);
  EXPECT_EQ(r.tick(), NodeStatus::kSuccess) << "the trailing ';' adds no element";
  EXPECT_EQ(r.tree().blackboard().get("all"), Value{std::string("abcd")});
  EXPECT_EQ(r.tree().blackboard().get("q"), Value{std::string("ab;cd;")});
}

TEST(LoopBoolAndLoopDouble, ConvertTheirElements) {
  TreeRunner b(v4("<LoopBool queue=\"true;0\" value=\"{v}\"><AlwaysSuccess/></LoopBool>"));
  EXPECT_EQ(b.tick(), NodeStatus::kRunning);
  EXPECT_EQ(b.tree().blackboard().get("v"), Value{true});
  EXPECT_EQ(b.tick(), NodeStatus::kRunning);
  EXPECT_EQ(b.tree().blackboard().get("v"), Value{false});
  TreeRunner d(v4("<LoopDouble queue=\"0.5\" value=\"{v}\"><AlwaysFailure/></LoopDouble>"));
  EXPECT_EQ(d.tick(), NodeStatus::kFailure) << "a failing child fails the loop";
  EXPECT_EQ(d.tree().blackboard().get("v"), Value{0.5});
  // A literal queue is checked when the tree loads (port_types_test.cpp); one read from an
  // entry when the node starts.
  TreeRunner bad(v4("<LoopInt queue=\"{q}\" value=\"{v}\"><AlwaysSuccess/></LoopInt>"));
  bad.tree().blackboard().set("q", Value{std::string("1;x")});
  try {
    (void)bad.tick();
    FAIL() << "a queue element that is not an integer was taken";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("queue element 'x' is not an integer"));
  }
}

}  // namespace
}  // namespace tandem::executor
