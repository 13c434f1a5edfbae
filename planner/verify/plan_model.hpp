#pragma once
// The abstract site the verifier explores: machines with a place (or a move under way),
// an excavator's pose, truck loads and soil delivered to places; one ordered list of
// steps per machine, each a skill with a gate over flags and flag writes. Built from an
// Action Sequence (plan_model.cpp) or lifted from behavior trees (tree_lifter.cpp).

#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "site/site.hpp"

namespace tandem::planner {

enum class ModelSkill {
  kInitialPose,
  kExcavateAndRelease,
  kLevel,
  kGather,
  kMove,
  kDumpSoil,
  kOther
};

/// What a tree does when a running step's reactive gate turns false.
enum class GateSemantics {
  kHalt,   ///< BehaviorTree.CPP 4.x: the gate's RetryUntilSuccessful yields, the
           ///< ReactiveSequence halts the action (the machine stops where it is), and
           ///< the action starts over once the gate holds again
  kBlock,  ///< BehaviorTree.CPP 3.8 (ROS2-TMS): the retry waits inside the tick; the
           ///< action is not halted (the machine goes on) and its end is seen only once
           ///< the gate holds again
};

struct ModelStep {
  int number = 0;       ///< the plan's step number, or the block's position in a tree
  std::string label;    ///< "move(dump_truck, loading_site)" for messages
  std::string machine;  ///< site id
  ModelSkill skill = ModelSkill::kOther;
  std::string place;          ///< move: destination; excavate: where it digs; level/gather: where
  std::string release_place;  ///< excavate_and_release: a place name
  std::string release_truck;  ///< excavate_and_release: a truck id, when it names one
  std::optional<FlagExpr> gate;
  /// A gate re-checked while the step runs (ReactiveSequence), not only at its start.
  bool reactive_gate = true;
  GateSemantics semantics = GateSemantics::kHalt;
  std::vector<Effect> on_start, on_done;
  SourceLocation location;
};

struct PlanModel {
  std::vector<ModelStep> steps;  ///< in plan order; each machine runs its own in order
  /// Writes every tree makes as it starts, before its first gate or action (its flags'
  /// initial values): applied before any step, as trees start together.
  std::vector<Effect> initial_writes;
  std::string source;  ///< file, for messages
};

/// The model of an Action Sequence whose effects are explicit (PlanCheck's
/// explicit_sequence), as trees of `semantics` would run it. Steps the site cannot
/// place are reported, not guessed.
[[nodiscard]] PlanModel model_of_plan(const ActionSequence& sequence, const site::Site& site,
                                      const std::string& source,
                                      std::vector<common::Diagnostic>& diagnostics,
                                      GateSemantics semantics = GateSemantics::kHalt);

/// The model with `flag` taken out of every gate (as a conjunct) and every write;
/// nullopt when a gate tests it under `or` or `not`, where it cannot be taken out.
[[nodiscard]] std::optional<PlanModel> model_without_flag(const PlanModel& model,
                                                          const std::string& flag);

}  // namespace tandem::planner
