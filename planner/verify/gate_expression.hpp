#pragma once
// A tree's gate, read back for the verifier with the executor's own grammar: the
// ConditionalExpression text over local keys becomes a flag expression over the
// global flags its readers copy in. What the model cannot express (ordering
// comparisons, key-to-key comparisons, constants, keys no reader fills) is a reason,
// never a guess, so the lifter refuses the tree instead of verifying another program.

#include <map>
#include <string>
#include <string_view>
#include <variant>

#include "planner/sequence/action_sequence.hpp"

namespace tandem::planner::internal {

/// `readers`: local key -> global flag, from the gate's reader nodes. Returns the
/// expression, or why it cannot be modelled.
[[nodiscard]] std::variant<FlagExpr, std::string> gate_expression(
    std::string_view text, const std::map<std::string, std::string>& readers);

}  // namespace tandem::planner::internal
