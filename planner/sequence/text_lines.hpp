#pragma once
// Splits untrusted text (an LLM reply, a file) into lines and folds the typography
// that models and editors produce into plain ASCII, keeping for every character the
// column it came from so that diagnostics point into the original text.

#include <string>
#include <string_view>
#include <vector>

namespace tandem::planner {

struct TextLine {
  int number = 0;               ///< 1-based line number in the original text
  std::string text;             ///< folded text: curly quotes, dashes, odd spaces made ASCII
  std::vector<int> columns;     ///< columns[i]: 1-based original column of text[i]
  int invalid_utf8_column = 0;  ///< column of the first malformed UTF-8 sequence, or 0

  /// Original column of folded position `i` (one past the end maps past the last).
  [[nodiscard]] int column_at(std::size_t i) const;
};

/// Splits on LF, CRLF or lone CR. Folds: tabs and Unicode spaces to ' ', zero-width
/// characters and BOM removed, curly quotes and primes to ' and ", hyphens, dashes
/// and minus to '-', full-width ASCII forms to ASCII, and the logic symbols
/// ∧ ∨ ¬ ≠ to `&&`, `||`, `!`, `!=`. Other non-ASCII is kept as UTF-8.
[[nodiscard]] std::vector<TextLine> split_and_fold_lines(std::string_view text);

}  // namespace tandem::planner
