#pragma once
// Canonical text of an Action Sequence. print(parse(text)) is a fixed point: parsing
// the printed text and printing again gives the same text.

#include <string>

#include "planner/sequence/action_sequence.hpp"

namespace tandem::planner {

/// Steps, one per line, in the paper's format plus explicit effects; a blank line;
/// then `NAME: description` lines.
[[nodiscard]] std::string print_action_sequence(const ActionSequence& sequence);
[[nodiscard]] std::string print_step(const Step& step);
/// `A==true and (B==false or not C)`: minimal parentheses, comparisons without spaces.
[[nodiscard]] std::string print_expr(const FlagExpr& expr);
/// `true`, `3`, `0.5`, or a double-quoted string.
[[nodiscard]] std::string print_value(const common::FlagValue& value);

}  // namespace tandem::planner
