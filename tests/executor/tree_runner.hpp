#pragma once
// Test helper: loads XML, ticks it on a manual clock, and returns the trace as
// BehaviorTree.CPP-style lines.

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "executor/trace.hpp"
#include "executor/xml_loader.hpp"
#include "hal/clock.hpp"

namespace tandem::executor::testing {

class TreeRunner {
 public:
  explicit TreeRunner(const std::string& xml, LoadOptions options = {}) {
    TreeLoadResult r = load_tree_xml(xml, "test.xml", options);
    for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
    tree_ = std::move(r.tree);
    if (!tree_) return;
    trace_ = std::make_unique<TraceRecorder>("t", tree_->context());
    tree_->context().clock = &clock;
    tree_->context().observer = trace_.get();
  }

  /// One tick, then the clock moves on by `dt`.
  NodeStatus tick(double dt = 0.1) {
    const NodeStatus s = tree_->tick();
    clock.advance(dt);
    return s;
  }

  /// Trace lines since the last call, e.g. "3 2 Main/Sequence/A IDLE -> RUNNING".
  std::vector<std::string> take_lines() {
    std::vector<std::string> out;
    for (const TraceEvent& e : trace_->events()) out.push_back(format_trace_line(e));
    trace_->clear();
    return out;
  }

  /// Status changes since the last call as "uid:NEW" (halts as "H:uid"), compactly.
  std::string take() {
    std::string out;
    for (const TraceEvent& e : trace_->events()) {
      if (!out.empty()) out += ' ';
      out += e.halted ? "H:" + std::to_string(e.uid)
                      : std::to_string(e.uid) + ":" + std::string(to_string(e.to));
    }
    trace_->clear();
    return out;
  }

  [[nodiscard]] Tree& tree() const { return *tree_; }
  hal::ManualClock clock;

 private:
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<TraceRecorder> trace_;
};

/// Wraps nodes in a v4 document with one tree "Main".
inline std::string v4(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}
/// Wraps nodes in a ROS2-TMS (BehaviorTree.CPP 3.8) document.
inline std::string v3(const std::string& body) {
  return "<root BTCPP_format=\"3\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">" +
         body + "</BehaviorTree><TreeNodesModel/></root>";
}

}  // namespace tandem::executor::testing
