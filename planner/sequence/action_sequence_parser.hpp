#pragma once
// Parses an Action Sequence from untrusted text: a file a person wrote or an LLM's
// reply. Tolerates what models wrap around a sequence (code fences, prose before and
// after, Markdown bullets and bold around flag names, CRLF, tabs, curly quotes and
// dashes); anything else inside the sequence is an error located by line and column.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "planner/sequence/action_sequence.hpp"

namespace tandem::planner {

struct ParseResult {
  std::optional<ActionSequence> sequence;  ///< set when there were no errors
  std::vector<common::Diagnostic> diagnostics;
};

/// `file` names the text in diagnostics.
[[nodiscard]] ParseResult parse_action_sequence(std::string_view text,
                                                const std::string& file = "");

}  // namespace tandem::planner
