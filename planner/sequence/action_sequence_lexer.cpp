#include "planner/sequence/action_sequence_lexer.hpp"

#include <cctype>

namespace tandem::planner {
namespace {

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

const char* describe(Token::Kind kind) {
  switch (kind) {
    case Token::Kind::kIdent:
      return "a name";
    case Token::Kind::kInt:
      return "an integer";
    case Token::Kind::kNumber:
      return "a number";
    case Token::Kind::kString:
      return "a string";
    case Token::Kind::kLParen:
      return "'('";
    case Token::Kind::kRParen:
      return "')'";
    case Token::Kind::kComma:
      return "','";
    case Token::Kind::kDot:
      return "'.'";
    case Token::Kind::kEqual:
      return "'=='";
    case Token::Kind::kNotEqual:
      return "'!='";
    case Token::Kind::kAssign:
      return "'='";
    case Token::Kind::kAndAnd:
      return "'&&'";
    case Token::Kind::kOrOr:
      return "'||'";
    case Token::Kind::kBang:
      return "'!'";
    case Token::Kind::kColon:
      return "':'";
    case Token::Kind::kComment:
      return "a '#' comment";
    case Token::Kind::kError:
      return "an error";
    case Token::Kind::kEnd:
      return "the end of the line";
  }
  return "?";
}

std::vector<Token> lex_line(const TextLine& line, std::size_t start) {
  std::vector<Token> tokens;
  const std::string& s = line.text;
  std::size_t i = start;
  auto push = [&](Token::Kind kind, std::size_t at, std::string text) {
    tokens.push_back({kind, std::move(text), {line.number, line.column_at(at)}});
  };
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ') {
      ++i;
      continue;
    }
    const std::size_t at = i;
    if (ident_start(c)) {
      while (i < s.size() && ident_char(s[i])) ++i;
      push(Token::Kind::kIdent, at, s.substr(at, i - at));
    } else if (digit(c) || (c == '-' && i + 1 < s.size() && digit(s[i + 1]))) {
      ++i;
      while (i < s.size() && digit(s[i])) ++i;
      bool real = false;
      if (i + 1 < s.size() && s[i] == '.' && digit(s[i + 1])) {
        real = true;
        ++i;
        while (i < s.size() && digit(s[i])) ++i;
      }
      // An exponent, as doubles print: 2e-08, 1.5E+300.
      if (i + 1 < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        if (j < s.size() && digit(s[j])) {
          real = true;
          i = j;
          while (i < s.size() && digit(s[i])) ++i;
        }
      }
      push(real ? Token::Kind::kNumber : Token::Kind::kInt, at, s.substr(at, i - at));
    } else if (c == '"' || c == '\'') {
      std::string value;
      ++i;
      bool closed = false;
      while (i < s.size()) {
        if (s[i] == '\\' && i + 1 < s.size()) {
          value += s[i + 1];
          i += 2;
        } else if (s[i] == c) {
          closed = true;
          ++i;
          break;
        } else {
          value += s[i++];
        }
      }
      if (!closed) {
        push(Token::Kind::kError, at, "unterminated string: the quote here is never closed");
        return tokens;
      }
      push(Token::Kind::kString, at, std::move(value));
    } else if (c == '#') {
      std::size_t b = i + 1;
      while (b < s.size() && s[b] == ' ') ++b;
      std::size_t e = s.size();
      while (e > b && s[e - 1] == ' ') --e;
      push(Token::Kind::kComment, at, s.substr(b, e - b));
      i = s.size();
    } else {
      const auto two = [&](char a, char b) { return c == a && i + 1 < s.size() && s[i + 1] == b; };
      if (two('=', '=')) {
        push(Token::Kind::kEqual, at, "==");
        i += 2;
      } else if (two('!', '=')) {
        push(Token::Kind::kNotEqual, at, "!=");
        i += 2;
      } else if (two(':', '=')) {
        push(Token::Kind::kAssign, at, ":=");
        i += 2;
      } else if (two('&', '&')) {
        push(Token::Kind::kAndAnd, at, "&&");
        i += 2;
      } else if (two('|', '|')) {
        push(Token::Kind::kOrOr, at, "||");
        i += 2;
      } else {
        Token::Kind kind = Token::Kind::kError;
        switch (c) {
          case '(':
            kind = Token::Kind::kLParen;
            break;
          case ')':
            kind = Token::Kind::kRParen;
            break;
          case ',':
            kind = Token::Kind::kComma;
            break;
          case '.':
            kind = Token::Kind::kDot;
            break;
          case '=':
            kind = Token::Kind::kAssign;
            break;
          case '!':
            kind = Token::Kind::kBang;
            break;
          case ':':
            kind = Token::Kind::kColon;
            break;
          default:
            break;
        }
        if (kind == Token::Kind::kError) {
          // Show the whole UTF-8 character, not one byte of it.
          std::size_t e = i + 1;
          while (e < s.size() && (static_cast<unsigned char>(s[e]) & 0xC0) == 0x80) ++e;
          push(kind, at, "unexpected character '" + s.substr(i, e - i) + "'");
          return tokens;
        }
        push(kind, at, std::string(1, c));
        ++i;
      }
    }
  }
  tokens.push_back({Token::Kind::kEnd, "", {line.number, line.column_at(s.size())}});
  return tokens;
}

}  // namespace tandem::planner
