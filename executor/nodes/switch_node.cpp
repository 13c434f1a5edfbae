#include <charconv>
#include <cmath>
#include <limits>

#include "executor/nodes/control_nodes.hpp"

namespace tandem::executor {
namespace {

// A whole text as a number of type T, or an enum's value: nothing may trail it.
template <typename T>
bool parse_whole(const std::string& text, const EnumTable& enums, T& out) {
  if (const auto e = enums.find(text); e != enums.end()) {
    out = static_cast<T>(e->second);
    return true;
  }
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, out);
  return error == std::errc() && ptr == end;
}

// BehaviorTree.CPP's case comparison: as text, then as integers, then as numbers.
bool same_case(const std::string& a, const std::string& b, const EnumTable& enums) {
  if (a == b) return true;
  long long ia = 0, ib = 0;
  if (parse_whole(a, enums, ia) && parse_whole(b, enums, ib) && ia == ib) return true;
  double da = 0, db = 0;
  return parse_whole(a, enums, da) && parse_whole(b, enums, db) &&
         std::abs(da - db) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

}  // namespace

std::size_t SwitchNode::chosen() const {
  const std::optional<Value> variable = input("variable");
  if (!variable) return cases_;  // no variable: the default
  const std::string v = common::to_string(*variable);
  for (std::size_t i = 0; i < cases_; ++i) {
    const std::optional<Value> c = input("case_" + std::to_string(i + 1));
    if (c && same_case(v, common::to_string(*c), context().enums)) return i;
  }
  return cases_;
}

// Unlike the other controls, BehaviorTree.CPP's Switch does not set RUNNING before it
// ticks the chosen child: its status changes after the child's.
// (The loader holds it to cases + 1 children: the manifest's minimum and maximum.)
NodeStatus SwitchNode::tick() {
  const std::size_t match = chosen();
  if (running_ >= 0 && static_cast<std::size_t>(running_) != match)
    halt_child(static_cast<std::size_t>(running_));
  const NodeStatus s = child(match).execute_tick();
  if (suspended()) return NodeStatus::kRunning;
  if (s == NodeStatus::kSkipped) {
    running_ = -1;
    return s;
  }
  if (s == NodeStatus::kRunning) {
    running_ = static_cast<int>(match);
  } else {
    reset_children();
    running_ = -1;
  }
  return s;
}

void SwitchNode::halt() {
  running_ = -1;
  ControlNode::halt();
}

}  // namespace tandem::executor
