#pragma once
// Tokens of one Action Sequence line. Internal to the parser; exposed for tests.

#include <string>
#include <vector>

#include "planner/sequence/action_sequence.hpp"
#include "planner/sequence/text_lines.hpp"

namespace tandem::planner {

struct Token {
  enum class Kind {
    kIdent,
    kInt,
    kNumber,
    kString,
    kLParen,
    kRParen,
    kComma,
    kDot,
    kEqual,     ///< ==
    kNotEqual,  ///< !=
    kAssign,    ///< = or :=
    kAndAnd,    ///< &&
    kOrOr,      ///< ||
    kBang,      ///< !
    kColon,
    kComment,  ///< '#' to the end of the line; text is the comment without '#'
    kError,    ///< text is the message
    kEnd,
  };
  Kind kind = Kind::kEnd;
  std::string text;
  SourceLocation location;
};

/// Tokens of `line.text` from byte `start` on. Never throws; malformed input gives a
/// kError token and lexing stops there.
[[nodiscard]] std::vector<Token> lex_line(const TextLine& line, std::size_t start = 0);

[[nodiscard]] const char* describe(Token::Kind kind);

}  // namespace tandem::planner
