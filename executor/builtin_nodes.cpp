// The manifests of every built-in node: ports with types, defaults and descriptions.
// ROS2-TMS's family registers itself (executor/ros2tms/ros2tms_catalog.cpp).

#include <stdexcept>

#include "executor/manifest_helpers.hpp"
#include "executor/node_registry.hpp"
#include "executor/nodes/control_nodes.hpp"
#include "executor/nodes/decorator_nodes.hpp"
#include "executor/nodes/leaf_nodes.hpp"
#include "executor/nodes/machine_action_node.hpp"
#include "executor/ros2tms/ros2tms_nodes.hpp"

namespace tandem::executor {
namespace {

using manifest::in;
using manifest::inout;
using manifest::make;
using manifest::optional_in;
using manifest::out;

constexpr int kAny = -1;

void add_controls(NodeRegistry& r) {
  const auto control = [&](std::string id, std::string description, auto factory,
                           std::vector<PortInfo> ports = {}, int min = 1, int max = kAny) {
    r.add({std::move(id), NodeKind::kControl, std::move(ports), std::move(description), min, max,
           std::move(factory)});
  };
  control("Sequence", "Ticks children in order; fails at the first failure and restarts.",
          make<OrderedControlNode>(NodeStatus::kFailure));
  control("AsyncSequence",
          "Sequence that returns RUNNING after each child that completed within its first "
          "tick, so that it can be halted between children.",
          make<OrderedControlNode>(NodeStatus::kFailure, true));
  control("SequenceWithMemory",
          "Ticks children in order; after a failure it resumes at the failed child.",
          make<SequenceWithMemoryNode>());
  control("SequenceStar", "The old name of SequenceWithMemory.", make<SequenceWithMemoryNode>());
  control("ReactiveSequence",
          "Re-ticks every child from the first on each tick; halts the others when one runs.",
          make<ReactiveControlNode>(NodeStatus::kFailure));
  control("Fallback", "Ticks children in order until one succeeds.",
          make<OrderedControlNode>(NodeStatus::kSuccess));
  control("AsyncFallback",
          "Fallback that returns RUNNING after each child that failed within its first tick.",
          make<OrderedControlNode>(NodeStatus::kSuccess, true));
  control("ReactiveFallback", "Fallback that re-ticks from the first child on each tick.",
          make<ReactiveControlNode>(NodeStatus::kSuccess));
  control("Parallel",
          "Ticks all children; succeeds after success_count successes, fails after "
          "failure_count failures (negative counts from the number of children).",
          make<ParallelNode>(),
          {in("success_count", "int", "Successes needed (-1: all)", "-1"),
           in("failure_count", "int", "Failures that fail the node", "1"),
           optional_in("success_threshold", "int", "BehaviorTree.CPP 3.x name of success_count"),
           optional_in("failure_threshold", "int", "BehaviorTree.CPP 3.x name of failure_count")});
  control("ParallelAll", "Ticks all children to completion; fails if max_failures failed.",
          make<ParallelAllNode>(),
          {in("max_failures", "int", "Failures that make the node fail (-1: all)", "1")});
  control("IfThenElse", "If child 1 succeeds tick child 2, else child 3 (or fail).",
          make<IfThenElseNode>(), {}, 2, 3);
  control("WhileDoElse", "Reactive IfThenElse: re-checks the condition every tick.",
          make<WhileDoElseNode>(), {}, 2, 3);
  control("TryCatch",
          "The children but the last as a Sequence; if one fails, the last child runs and "
          "the node fails.",
          make<TryCatchNode>(),
          {in("catch_on_halt", "bool", "Run the catch block when halted during the try block",
              "false")},
          2);
  for (int cases = 2; cases <= 6; ++cases) {
    std::vector<PortInfo> ports = {
        optional_in("variable", "std::string", "Value compared with each case")};
    for (int k = 1; k <= cases; ++k)
      ports.push_back(optional_in("case_" + std::to_string(k), "std::string",
                                  "Ticks child " + std::to_string(k) + " when it equals variable"));
    control("Switch" + std::to_string(cases),
            "Ticks the child of the case equal to variable, else the last (default) child.",
            make<SwitchNode>(static_cast<std::size_t>(cases)), std::move(ports), cases + 1,
            cases + 1);
  }
}

void add_decorators(NodeRegistry& r) {
  const auto decorator = [&](std::string id, std::string description, auto factory,
                             std::vector<PortInfo> ports = {}) {
    r.add({std::move(id), NodeKind::kDecorator, std::move(ports), std::move(description), 1, 1,
           std::move(factory)});
  };
  decorator("Inverter", "Swaps SUCCESS and FAILURE.", make<InverterNode>());
  decorator("ForceSuccess", "SUCCESS whenever the child completes.",
            make<ForceStatusNode>(NodeStatus::kSuccess));
  decorator("ForceFailure", "FAILURE whenever the child completes.",
            make<ForceStatusNode>(NodeStatus::kFailure));
  decorator("Repeat", "Repeats a succeeding child num_cycles times (-1: forever).",
            make<RepeatNode>(), {in("num_cycles", "int", "Repetitions, -1 for forever")});
  decorator("RetryUntilSuccessful",
            "Retries a failing child up to num_attempts times (-1: forever). In ROS2-TMS "
            "trees it waits inside the tick, as BehaviorTree.CPP 3.8 does.",
            make<RetryNode>(), {in("num_attempts", "int", "Attempts, -1 for forever")});
  decorator("KeepRunningUntilFailure", "RUNNING while the child succeeds; FAILURE when it fails.",
            make<KeepRunningUntilFailureNode>());
  decorator("Timeout", "Halts the child and fails when it runs longer than msec.",
            make<TimeoutNode>(), {in("msec", "unsigned", "Time limit in milliseconds")});
  decorator("Delay", "Waits delay_msec, then ticks the child.", make<DelayNode>(),
            {in("delay_msec", "unsigned", "Delay in milliseconds")});
  decorator(
      "RunOnce", "Ticks the child until it completes once; then SKIPPED or its result.",
      make<RunOnceNode>(),
      {in("then_skip", "bool", "After the first completion: SKIPPED, else the result", "true")});
  decorator("Precondition", "Ticks the child while the script `if` holds, else returns `else`.",
            make<PreconditionNode>(),
            {in("if", "std::string", "Script condition"),
             in("else", "NodeStatus", "Status returned when the condition is false", "FAILURE")});
  decorator("SkipUnlessUpdated",
            "Ticks the child when entry was set since the node last looked; else SKIPPED.",
            make<EntryUpdatedDecorator>(NodeStatus::kSkipped),
            {in("entry", "AnyTypeAllowed", "Entry to check")});
  decorator("WaitValueUpdate",
            "Ticks the child when entry was set since the node last looked; else RUNNING.",
            make<EntryUpdatedDecorator>(NodeStatus::kRunning),
            {in("entry", "AnyTypeAllowed", "Entry to check")});
  // BehaviorTree.CPP 3.8's checks (ROS2-TMS trees); 4.x replaced them by Precondition.
  const std::pair<const char*, BlackboardCheckNode::Type> checks[] = {
      {"Int", BlackboardCheckNode::Type::kInt},
      {"Double", BlackboardCheckNode::Type::kDouble},
      {"String", BlackboardCheckNode::Type::kString},
      {"Bool", BlackboardCheckNode::Type::kBool}};
  for (const auto& [suffix, type] : checks) {
    decorator(std::string("BlackboardCheck") + suffix,
              "BehaviorTree.CPP 3.8: ticks the child while value_A equals value_B, else "
              "returns return_on_mismatch.",
              make<BlackboardCheckNode>(type),
              {in("value_A", "AnyTypeAllowed", "First value"),
               in("value_B", "AnyTypeAllowed", "Second value"),
               in("return_on_mismatch", "NodeStatus", "Status when they differ", "FAILURE")});
  }
  const std::pair<const char*, LoopNode::Element> loops[] = {
      {"Int", LoopNode::Element::kInt},
      {"Bool", LoopNode::Element::kBool},
      {"Double", LoopNode::Element::kDouble},
      {"String", LoopNode::Element::kString}};
  for (const auto& [suffix, element] : loops) {
    const std::string type = element == LoopNode::Element::kInt      ? "int"
                             : element == LoopNode::Element::kBool   ? "bool"
                             : element == LoopNode::Element::kDouble ? "double"
                                                                     : "std::string";
    decorator(std::string("Loop") + suffix,
              "Ticks the child once per element of queue (\"1;2;3\"), each in value, until "
              "the queue is empty (if_empty) or the child fails.",
              make<LoopNode>(element),
              {inout("queue", "SharedQueue<" + type + ">", "Elements separated by ';'"),
               in("if_empty", "NodeStatus", "Status when the queue is empty", "SUCCESS"),
               out("value", type, "The element being looped over")});
  }
  r.add({"SubTree",
         NodeKind::kSubTree,
         {in("_autoremap", "bool", "Look up keys not remapped in the parent", "false")},
         "Includes another BehaviorTree; other attributes remap its ports ({key}) or set "
         "them (literals).",
         0,
         0,
         make<SubTreeNode>()});
}

void add_leaves(NodeRegistry& r) {
  const auto leaf = [&](std::string id, NodeKind kind, std::string description, auto factory,
                        std::vector<PortInfo> ports = {}) {
    r.add(
        {std::move(id), kind, std::move(ports), std::move(description), 0, 0, std::move(factory)});
  };
  leaf("AlwaysSuccess", NodeKind::kAction, "Returns SUCCESS.",
       make<ConstantNode>(NodeStatus::kSuccess));
  leaf("AlwaysFailure", NodeKind::kAction, "Returns FAILURE.",
       make<ConstantNode>(NodeStatus::kFailure));
  leaf("Script", NodeKind::kAction, "Runs a script; SUCCESS.", make<ScriptNode>(false),
       {in("code", "std::string", "Script to run")});
  leaf("ScriptCondition", NodeKind::kCondition, "SUCCESS when the script is true.",
       make<ScriptNode>(true), {in("code", "std::string", "Boolean script")});
  leaf("SetBlackboard", NodeKind::kAction, "Writes value to the entry output_key.",
       make<SetBlackboardNode>(),
       {in("value", "AnyTypeAllowed", "Value to write"),
        inout("output_key", "AnyTypeAllowed", "Entry to write")});
  leaf("UnsetBlackboard", NodeKind::kAction, "Removes the entry key; SUCCESS.",
       make<UnsetBlackboardNode>(), {in("key", "std::string", "Key of the entry to remove")});
  leaf("WasEntryUpdated", NodeKind::kAction,
       "SUCCESS when entry was set since the node last looked, else FAILURE.",
       make<WasEntryUpdatedNode>(), {in("entry", "AnyTypeAllowed", "Entry to check")});
  leaf("Sleep", NodeKind::kAction, "RUNNING for msec, then SUCCESS.", make<SleepNode>(),
       {in("msec", "unsigned", "Duration in milliseconds")});
  leaf("TestAction", NodeKind::kAction,
       "RUNNING for running_ticks ticks, then result (substitute for real actions).",
       make<TestActionNode>(),
       {in("running_ticks", "int", "Ticks spent RUNNING", "0"),
        in("result", "NodeStatus", "Final status", "SUCCESS")});

  leaf("MachineCommand", NodeKind::kAction,
       "Sends a command built from a site record to a machine; RUNNING until it ends.",
       make<MachineActionNode>(false),
       {in("model_name", "std::string", "Machine model_name"),
        in("record_name", "std::string", "Parameter record in the site database"),
        in("command", "std::string",
           "change_pose, excavate, release_bucket, follow_waypoints, swing, set_vessel_angle, "
           "stop"),
        in("plan_only", "bool", "Only check that the command can be carried out", "false")});
}

}  // namespace

void NodeRegistry::add(NodeManifest manifest) {
  if (find(manifest.id) != nullptr)
    throw std::logic_error("node " + manifest.id + " registered twice");
  manifests_.push_back(std::move(manifest));
}

const NodeManifest* NodeRegistry::find(std::string_view id) const {
  for (const NodeManifest& m : manifests_) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

std::vector<std::string> NodeRegistry::ids() const {
  std::vector<std::string> out;
  for (const NodeManifest& m : manifests_) out.push_back(m.id);
  return out;
}

const NodeRegistry& builtin_registry() {
  static const NodeRegistry kRegistry = [] {
    NodeRegistry r;
    add_controls(r);
    add_decorators(r);
    add_leaves(r);
    ros2tms::add_nodes(r);
    return r;
  }();
  return kRegistry;
}

}  // namespace tandem::executor
