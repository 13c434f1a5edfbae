#pragma once
// Behavior trees back into the verifier's model: each flag-gated block of a tree
// (ReactiveSequence[RetryUntilSuccessful[readers..., ConditionalExpression], body]),
// and each run of ungated actions, becomes one step of its machine; leaf actions map
// to skills through the site's records (the excavate record names the place dug, a
// release pose the place released at, a waypoint record the path's destination).
// Works on our trees and on ROS2-TMS's, so trees written by hand or by an LLM are
// checked like plans.

#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/verify/plan_model.hpp"
#include "site/site.hpp"

namespace tandem::planner {

struct TreeSource {
  std::string file;  ///< for messages
  std::string xml;
};

/// One model of all the trees together (one tree per machine). Problems (a tree the
/// executor would not load: bad XML, a node or port not in its catalog; a tree whose
/// machine cannot be told; a gate that does not parse) are diagnostics.
[[nodiscard]] PlanModel lift_trees(const std::vector<TreeSource>& trees, const site::Site& site,
                                   std::vector<common::Diagnostic>& diagnostics);

}  // namespace tandem::planner
