#pragma once
// The scenario-6 plan with the truck's own arrival flag taken out, as the coarse
// verifier's normalize once produced it: the excavator releases as soon as sensing sees
// the truck in the zone, while it still drives in. Compiled to the ros2-tms dialect its
// trees finish, with the truck driving near the working excavator.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planner/compile/bt_compiler.hpp"
#include "planner/sequence/action_sequence_parser.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "rehearsal/rehearsal.hpp"

namespace tandem::rehearsal::test_plans {

inline std::vector<TreeSource> sensed_arrival_trees(const site::Site& site) {
  const planner::ParseResult parsed = planner::parse_action_sequence(
      "1. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
      "2. move(dump_truck, loading_site) depends_on EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "3. excavate_and_release(excavator, mound, dump_truck) depends_on "
      "SENSING_ARRIVAL_FLG==true on_start EXCAVATOR_INITIAL_POSE_FLG=false\n"
      "4. initial_pose(excavator) on_done EXCAVATOR_INITIAL_POSE_FLG=true\n"
      "5. move(dump_truck, dumping_site) depends_on SENSING_LOADED_FLG==true and "
      "EXCAVATOR_INITIAL_POSE_FLG==true\n"
      "6. dump_soil(dump_truck)\n\n"
      "EXCAVATOR_INITIAL_POSE_FLG: True when the excavator is in its initial pose; False "
      "otherwise.\n",
      "plan.txt");
  EXPECT_TRUE(parsed.sequence);
  if (!parsed.sequence) return {};
  planner::CompileOptions options;
  options.dialect = planner::TreeDialect::kRos2Tms;
  const planner::CompileResult trees = planner::compile_trees(
      planner::check_plan(*parsed.sequence, site).explicit_sequence, site, options);
  std::vector<TreeSource> sources;
  for (const planner::CompiledTree& t : trees.trees) sources.push_back({t.machine + ".xml", t.xml});
  return sources;
}

}  // namespace tandem::rehearsal::test_plans
