#pragma once
// Splits an instruction into lower-case words and punctuation marks, with contractions
// spelt out ("don't" -> "do not", "let's" -> "let us", "I'd" -> "I would") and
// possessive 's dropped. Internal to the offline planner.

#include <string>
#include <string_view>
#include <vector>

namespace tandem::planner::offline {

struct Token {
  std::string text;  ///< lower case; a punctuation token holds its mark
  bool punct = false;
};

[[nodiscard]] std::vector<Token> tokenize(std::string_view instruction);

}  // namespace tandem::planner::offline
