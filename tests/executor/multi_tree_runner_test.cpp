// The multi-tree runner ticks each tree once per period, at the tree's own phase.

#include "executor/multi_tree_runner.hpp"

#include <gtest/gtest.h>

#include "executor/xml_loader.hpp"
#include "hal/clock.hpp"

namespace tandem::executor {
namespace {

std::unique_ptr<Tree> running_tree(int ticks) {
  TreeLoadResult r = load_tree_xml(
      "<root BTCPP_format='4' main_tree_to_execute='T'><BehaviorTree ID='T'>"
      "<TestAction running_ticks='" +
          std::to_string(ticks) + "'/></BehaviorTree></root>",
      "t.xml");
  EXPECT_TRUE(r.tree);
  return std::move(r.tree);
}

// When each tree's root turned RUNNING and SUCCESS, per tree.
std::map<std::string, std::vector<double>> change_times(const MultiTreeRunner& runner) {
  std::map<std::string, std::vector<double>> out;
  for (const TraceEvent& e : runner.trace()) {
    if (e.to == NodeStatus::kRunning || e.to == NodeStatus::kSuccess)
      out[std::string(e.tree)].push_back(e.time);
  }
  return out;
}

TEST(MultiTreeRunner, EachTreeTicksOncePerPeriodAtItsOwnPhase) {
  hal::ManualClock clock;
  MultiTreeRunner runner(clock, 10.0);
  runner.add("a", running_tree(2), {});
  runner.add("b", running_tree(2), {}, 0.04);
  int steps = 0;
  while (!runner.step() && steps < 1000) {
    clock.advance(0.01);
    ++steps;
  }
  ASSERT_TRUE(runner.finished());
  const auto times = change_times(runner);
  // IDLE -> RUNNING at the first tick, RUNNING -> SUCCESS two ticks later.
  ASSERT_EQ(times.at("a").size(), 2u);
  ASSERT_EQ(times.at("b").size(), 2u);
  EXPECT_NEAR(times.at("a")[0], 0.0, 1e-9);
  EXPECT_NEAR(times.at("a")[1], 0.2, 1e-9);
  EXPECT_NEAR(times.at("b")[0], 0.04, 1e-9);
  EXPECT_NEAR(times.at("b")[1], 0.24, 1e-9);
}

TEST(MultiTreeRunner, APhaseOutsideOnePeriodIsRefused) {
  hal::ManualClock clock;
  MultiTreeRunner runner(clock, 10.0);
  EXPECT_THROW(runner.add("a", running_tree(1), {}, 0.1), std::invalid_argument);
  EXPECT_THROW(runner.add("a", running_tree(1), {}, -0.01), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::executor
