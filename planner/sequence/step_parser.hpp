#pragma once
// The grammar of one step, over the tokens of its line and continuation lines:
//   step    := INT "." skill "(" [arg {"," arg}] ")" {clause} [comment]
//   clause  := "depends_on" expr | "on_start" effects | "on_done" effects
//   effects := effect {("," | "and") effect}      effect := FLAG "=" value
//   expr    := and {("or" | "||") and}            and := unary {("and" | "&&") unary}
//   unary   := ("not" | "!") unary | "(" expr ")" | FLAG [("==" | "!=") value]
// Internal to the parser.

#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"
#include "planner/sequence/text_lines.hpp"

namespace tandem::planner {

/// `lines[0]` holds the step from byte `starts[0]`; the others are continuations.
[[nodiscard]] std::optional<Step> parse_step(const std::vector<const TextLine*>& lines,
                                             const std::vector<std::size_t>& starts,
                                             const std::string& file,
                                             std::vector<common::Diagnostic>& diagnostics);

}  // namespace tandem::planner
