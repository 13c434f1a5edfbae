#include "planner/sequence/step_parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "planner/sequence/action_sequence_lexer.hpp"

namespace tandem::planner {
namespace {

using Kind = Token::Kind;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Thrown inside this file only, to unwind one step's parse at its first error.
struct StepError {
  SourceLocation location;
  std::string message;
};

class StepParser {
 public:
  explicit StepParser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  Step parse() {
    Step step;
    const Token& number = expect(Kind::kInt, "a step number");
    step.location = number.location;
    step.number = parse_int(number);
    if (!accept(Kind::kDot) && !accept(Kind::kRParen)) {
      fail(peek(), "expected '.' after the step number");
    }
    const Token& skill = expect(Kind::kIdent, "a skill name");
    step.skill = skill.text;
    step.skill_location = skill.location;
    expect(Kind::kLParen, "'(' after the skill name");
    if (!accept(Kind::kRParen)) {
      do {
        step.arguments.push_back(parse_argument(step.skill));
      } while (accept(Kind::kComma));
      if (peek().kind != Kind::kRParen) {
        fail(peek(),
             "expected ',' or ')' in the arguments of " + step.skill + ", found " + shown(peek()));
      }
      next();
    }
    bool seen_start = false, seen_done = false;
    while (true) {
      const Token& t = peek();
      if (t.kind == Kind::kComment) {
        // An empty comment adds nothing (not even the space that joins comments).
        const std::string text = next().text;
        if (text.empty()) continue;
        if (!step.reasoning.empty()) step.reasoning += ' ';
        step.reasoning += text;
        continue;
      }
      if (t.kind == Kind::kEnd) break;
      if (!step.reasoning.empty()) fail(t, "unexpected " + shown(t) + " after the comment");
      if (t.kind != Kind::kIdent) {
        fail(t, "expected depends_on, on_start, on_done or '#', found " + shown(t));
      }
      const std::string word = lower(t.text);
      if (word == "depends_on" ||
          (word == "depends" && peek(1).kind == Kind::kIdent && lower(peek(1).text) == "on")) {
        if (step.depends_on) fail(t, "depends_on given twice; join the conditions with and/or");
        next();
        if (word == "depends") next();
        accept(Kind::kColon);
        step.depends_on = parse_or();
      } else if (word == "on_start" || word == "on_done") {
        bool& seen = word == "on_start" ? seen_start : seen_done;
        if (seen) fail(t, word + " given twice; list all its effects after one " + word);
        seen = true;
        next();
        accept(Kind::kColon);
        parse_effects(word == "on_start" ? step.on_start : step.on_done, word);
      } else {
        fail(t, "expected and, or, depends_on, on_start, on_done or '#', found '" + t.text + "'");
      }
    }
    return step;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  bool accept(Kind kind) {
    if (peek().kind != kind) return false;
    next();
    return true;
  }
  const Token& expect(Kind kind, const std::string& what) {
    if (peek().kind != kind) fail(peek(), "expected " + what + ", found " + shown(peek()));
    return next();
  }
  [[noreturn]] static void fail(const Token& at, std::string message) {
    if (at.kind == Kind::kError) throw StepError{at.location, at.text};
    throw StepError{at.location, std::move(message)};
  }
  static std::string shown(const Token& t) {
    if (t.kind == Kind::kIdent || t.kind == Kind::kInt || t.kind == Kind::kNumber) {
      return "'" + t.text + "'";
    }
    return describe(t.kind);
  }
  static int parse_int(const Token& t) {
    if (t.text.size() > 6 || t.text[0] == '-') fail(t, "step number out of range");
    return std::stoi(t.text);
  }

  static bool keyword(const Token& t, std::string_view word) {
    return t.kind == Kind::kIdent && lower(t.text) == word;
  }

  Argument parse_argument(const std::string& skill) {
    const Token& t = peek();
    Argument arg;
    arg.location = t.location;
    if (t.kind == Kind::kIdent && peek(1).kind == Kind::kAssign) {
      arg.keyword = next().text;
      next();
    }
    const Token& v = peek();
    if (v.kind != Kind::kIdent && v.kind != Kind::kString && v.kind != Kind::kInt) {
      fail(v,
           "expected a machine or place name as an argument of " + skill + ", found " + shown(v));
    }
    if (v.kind == Kind::kString && v.text.empty()) fail(v, "empty argument");
    arg.value = next().text;
    return arg;
  }

  common::FlagValue parse_value(const std::string& flag) {
    const Token& t = peek();
    if (keyword(t, "true")) {
      next();
      return true;
    }
    if (keyword(t, "false")) {
      next();
      return false;
    }
    if (t.kind == Kind::kInt) {
      next();
      std::int64_t i = 0;
      const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), i);
      if (r.ec != std::errc()) fail(t, "integer out of range");
      return common::FlagValue{i};
    }
    if (t.kind == Kind::kNumber) {
      next();
      double d = 0;
      const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), d);
      if (r.ec != std::errc()) fail(t, "number out of range");
      return d;
    }
    if (t.kind == Kind::kString) return next().text;
    fail(t, "expected true, false, a number or a quoted string as the value of " + flag +
                ", found " + shown(t));
  }

  void parse_effects(std::vector<Effect>& out, const std::string& clause) {
    while (true) {
      const Token& flag = peek();
      if (flag.kind != Kind::kIdent || keyword(flag, "depends_on") || keyword(flag, "on_start") ||
          keyword(flag, "on_done")) {
        fail(flag, "expected FLAG=value after " + clause + ", found " + shown(flag));
      }
      next();
      if (peek().kind == Kind::kEqual) {
        fail(peek(), "effects assign with '=', not '==': write " + flag.text + "=value");
      }
      if (peek().kind != Kind::kAssign) {
        fail(peek(),
             "expected '=' after " + flag.text + " in " + clause + ", found " + shown(peek()));
      }
      next();
      Effect e{flag.text, parse_value(flag.text), flag.location};
      if (std::any_of(out.begin(), out.end(), [&](const Effect& o) { return o.flag == e.flag; })) {
        fail(flag, flag.text + " is set twice in " + clause);
      }
      out.push_back(std::move(e));
      if (accept(Kind::kComma)) continue;
      // "A=true and B=false" lists effects too; "and" before anything else ends the list.
      if (keyword(peek(), "and") && peek(1).kind == Kind::kIdent && peek(2).kind == Kind::kAssign) {
        next();
        continue;
      }
      break;
    }
  }

  FlagExpr parse_or() {
    FlagExpr left = parse_and();
    if (!(keyword(peek(), "or") || peek().kind == Kind::kOrOr)) return left;
    FlagExpr node;
    node.kind = FlagExpr::Kind::kOr;
    node.location = left.location;
    node.operands.push_back(std::move(left));
    while (keyword(peek(), "or") || peek().kind == Kind::kOrOr) {
      next();
      node.operands.push_back(parse_and());
    }
    return node;
  }

  FlagExpr parse_and() {
    FlagExpr left = parse_unary();
    if (!(keyword(peek(), "and") || peek().kind == Kind::kAndAnd)) return left;
    FlagExpr node;
    node.kind = FlagExpr::Kind::kAnd;
    node.location = left.location;
    node.operands.push_back(std::move(left));
    while (keyword(peek(), "and") || peek().kind == Kind::kAndAnd) {
      next();
      node.operands.push_back(parse_unary());
    }
    return node;
  }

  FlagExpr parse_unary() {
    const Token& t = peek();
    if (keyword(t, "not") || t.kind == Kind::kBang) {
      next();
      if (++depth_ > kMaxDepth) fail(t, "condition nested too deeply");
      FlagExpr node;
      node.kind = FlagExpr::Kind::kNot;
      node.location = t.location;
      node.operands.push_back(parse_unary());
      --depth_;
      return node;
    }
    if (t.kind == Kind::kLParen) {
      next();
      if (++depth_ > kMaxDepth) fail(t, "condition nested too deeply");
      FlagExpr inner = parse_or();
      --depth_;
      if (peek().kind != Kind::kRParen) {
        fail(peek(), "expected ')' to close the '(' at column " +
                         std::to_string(t.location.column) + ", found " + shown(peek()));
      }
      next();
      return inner;
    }
    if (t.kind != Kind::kIdent || keyword(t, "and") || keyword(t, "or") || keyword(t, "on_start") ||
        keyword(t, "on_done") || keyword(t, "true") || keyword(t, "false")) {
      fail(t, "expected a flag name in the condition, found " + shown(t));
    }
    next();
    FlagExpr node;
    node.flag = t.text;
    node.location = t.location;
    const Token& op = peek();
    if (op.kind == Kind::kEqual || op.kind == Kind::kNotEqual || op.kind == Kind::kAssign) {
      if (op.kind == Kind::kAssign) {
        fail(op, "conditions compare with '==', not '=': write " + t.text + "==value");
      }
      next();
      node.kind = FlagExpr::Kind::kCompare;
      node.equal = op.kind == Kind::kEqual;
      node.value = parse_value(t.text);
    }
    return node;
  }

  static constexpr int kMaxDepth = 64;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

std::optional<Step> parse_step(const std::vector<const TextLine*>& lines,
                               const std::vector<std::size_t>& starts, const std::string& file,
                               std::vector<common::Diagnostic>& diagnostics) {
  std::vector<Token> tokens;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<Token> part = lex_line(*lines[i], starts[i]);
    // Keep one kEnd, at the very end; stop at a lexing error.
    const bool last = i + 1 == lines.size();
    for (Token& t : part) {
      if (t.kind == Kind::kEnd && !last) break;
      const bool stop = t.kind == Kind::kError;
      tokens.push_back(std::move(t));
      if (stop) break;
    }
    if (tokens.back().kind == Kind::kError) break;
  }
  if (tokens.back().kind != Kind::kEnd) tokens.push_back({Kind::kEnd, "", tokens.back().location});
  try {
    return StepParser(std::move(tokens)).parse();
  } catch (const StepError& e) {
    diagnostics.push_back(
        {common::Severity::kError, file, e.location.line, e.location.column, "", e.message});
    return std::nullopt;
  }
}

}  // namespace tandem::planner
