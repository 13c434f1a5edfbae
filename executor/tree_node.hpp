#pragma once
// The base of every node: status, ports, the pre/post-condition attributes, halting,
// and the notifications a trace observes. Mirrors BehaviorTree.CPP 4.x TreeNode.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "executor/blackboard.hpp"
#include "executor/node_status.hpp"
#include "executor/script.hpp"

namespace tandem::hal {
class Clock;
}

namespace tandem::executor {

class TreeNode;
struct ExecutorServices;

/// Receives every status change and halt, in the order they happen.
class TreeObserver {
 public:
  virtual ~TreeObserver() = default;
  virtual void on_status_change(const TreeNode& node, NodeStatus previous, NodeStatus next) = 0;
  virtual void on_halted(const TreeNode& node) = 0;
};

/// State shared by all nodes of one tree.
struct TreeContext {
  const hal::Clock* clock = nullptr;
  Dialect dialect = Dialect::kBtcpp4;
  EnumTable enums;
  TreeObserver* observer = nullptr;
  ExecutorServices* services = nullptr;  ///< flags, machines, site; null in bare trees
  /// Set by a BehaviorTree.CPP 3.8 RetryUntilSuccessful(-1) whose child failed: 3.8
  /// loops inside the tick, so the tick must not go on. Every ancestor returns at
  /// once, remembering where it was, and the next tick resumes at that node.
  TreeNode* suspended_at = nullptr;
  /// Ticks since the tree started, and the clock time of the current tick, for traces.
  std::uint64_t tick_count = 0;
  double tick_time = 0;
};

/// An error while ticking (bad input value, script failure): ends the run with a
/// message naming the node.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class PortDirection { kInput, kOutput, kInOut };

struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::kInput;
  std::string type = "std::string";
  std::optional<std::string> default_value;
  std::string description;
  bool required = false;  ///< absent without default: a load error
};

struct NodeConfig {
  std::string id;    ///< registration ID ("Sequence", "LeafNodeZx200")
  std::string name;  ///< instance name (the `name` attribute, else the ID)
  std::string path;  ///< "MainTree/Sequence/..." for traces and errors
  int uid = 0;       ///< pre-order number from 1, as BehaviorTree.CPP numbers nodes
  NodeKind kind = NodeKind::kAction;
  std::map<std::string, std::string> ports;  ///< attribute values as written
  const std::vector<PortInfo>* port_info = nullptr;
  Blackboard* blackboard = nullptr;
  TreeContext* context = nullptr;
  /// Parsed _skipIf.. and _onSuccess.. attributes.
  std::array<std::optional<Script>, 4> preconditions;   // failureIf, successIf, skipIf, while
  std::array<std::optional<Script>, 4> postconditions;  // onHalted, onFailure, onSuccess, post
};

enum class PreCondition { kFailureIf, kSuccessIf, kSkipIf, kWhile };
enum class PostCondition { kOnHalted, kOnFailure, kOnSuccess, kPost };

class TreeNode {
 public:
  explicit TreeNode(NodeConfig config) : config_(std::move(config)) {}
  virtual ~TreeNode() = default;
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Ticks the node: preconditions, tick(), postconditions, status update.
  NodeStatus execute_tick();
  /// Halts a RUNNING node (halt(), then _onHalted) and reports it.
  void halt_node();
  /// Back to IDLE.
  void reset_status() { set_status(NodeStatus::kIdle); }

  [[nodiscard]] NodeStatus status() const { return status_; }
  [[nodiscard]] const NodeConfig& config() const { return config_; }
  [[nodiscard]] const std::string& name() const { return config_.name; }
  [[nodiscard]] const std::string& path() const { return config_.path; }
  [[nodiscard]] int uid() const { return config_.uid; }
  [[nodiscard]] virtual std::vector<TreeNode*> children() const { return {}; }

  /// The port's value: a `{key}` reference read from the blackboard, else the literal
  /// text, else the port's default. nullopt when none of them exists.
  [[nodiscard]] std::optional<Value> input(const std::string& port) const;
  /// input() as text, or a RuntimeError naming the node and port.
  [[nodiscard]] std::string input_string(const std::string& port) const;
  [[nodiscard]] double input_number(const std::string& port) const;
  [[nodiscard]] std::int64_t input_integer(const std::string& port) const;
  [[nodiscard]] bool input_bool(const std::string& port) const;
  /// Writes to the key an output port names (`{key}`, or the bare text as the key).
  void set_output(const std::string& port, Value value);

 protected:
  virtual NodeStatus tick() = 0;
  /// Stops whatever the node has under way; called only while RUNNING.
  virtual void halt() {}
  /// After the node's own status is set in a tick (BehaviorTree.CPP's
  /// DecoratorNode::executeTick resets a completed child here).
  virtual void after_tick() {}
  void set_status(NodeStatus status);
  [[nodiscard]] TreeContext& context() const { return *config_.context; }
  [[nodiscard]] Blackboard& blackboard() const { return *config_.blackboard; }
  [[nodiscard]] double now() const;
  [[nodiscard]] bool suspended() const { return config_.context->suspended_at != nullptr; }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  [[nodiscard]] std::optional<NodeStatus> check_preconditions();
  [[nodiscard]] std::optional<NodeStatus> evaluate_preconditions();
  void run_postconditions(NodeStatus status);
  void run_script(const Script& script) const;

  NodeConfig config_;
  NodeStatus status_ = NodeStatus::kIdle;
};

/// A node with any number of children.
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  void add_child(TreeNode* child) { children_.push_back(child); }
  [[nodiscard]] std::vector<TreeNode*> children() const override { return children_; }

 protected:
  void halt() override { reset_children(); }
  /// Halts every RUNNING child and resets all to IDLE.
  void reset_children();
  void halt_child(std::size_t index);
  [[nodiscard]] std::size_t child_count() const { return children_.size(); }
  [[nodiscard]] TreeNode& child(std::size_t i) const { return *children_[i]; }

 private:
  std::vector<TreeNode*> children_;
};

/// A node with exactly one child.
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  void set_child(TreeNode* child) { child_ = child; }
  [[nodiscard]] std::vector<TreeNode*> children() const override { return {child_}; }

 protected:
  void halt() override { reset_child(); }
  void after_tick() override;
  void reset_child();
  [[nodiscard]] TreeNode& child() const { return *child_; }

 private:
  TreeNode* child_ = nullptr;
};

}  // namespace tandem::executor
