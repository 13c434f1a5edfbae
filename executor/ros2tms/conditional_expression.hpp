#pragma once
// The expression language of ROS2-TMS's ConditionalExpression node: comparisons of
// local blackboard keys with literals, joined by `and` / `or` (also && ||) and
// parentheses. One grammar and one parser serve the executor's node, which evaluates
// it, and the verifier's tree lifter, which reads a gate's flags from it.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "executor/blackboard.hpp"

namespace tandem::executor::ros2tms {

/// A parsed expression. `A == true and (B != 3 or C)`: kAnd{kCompare{A,true},
/// kOr{kCompare{B,3}, kOperand{C}}}.
struct ConditionalExpression {
  enum class Kind { kOr, kAnd, kCompare, kOperand };
  Kind kind = Kind::kOperand;
  std::string op;                            ///< kCompare: == != < > <= >=
  bool is_key = false;                       ///< kOperand: a blackboard key, else a literal
  std::string text;                          ///< kOperand: the key, or the literal's text
  std::vector<ConditionalExpression> parts;  ///< kOr, kAnd: operands; kCompare: left, right
};

/// Throws std::invalid_argument saying what is wrong (unterminated string, missing ')',
/// an operator where a key or value belongs, ...). `True`/`False` read as true/false.
[[nodiscard]] ConditionalExpression parse_conditional_expression(std::string_view text);

/// ROS2-TMS's evaluation: a key that is not on the blackboard reads as ""; values
/// compare as numbers when both sides are numbers, else as text, so a flag stored as
/// the boolean true equals the literal `true`; a bare operand holds when it reads "true".
[[nodiscard]] bool holds(const ConditionalExpression& expr, const Blackboard& blackboard);

}  // namespace tandem::executor::ros2tms
