// The ConditionalExpression grammar (see conditional_expression.hpp): a tokenizer, a
// recursive-descent parser with `or` below `and` below comparisons, and ROS2-TMS's
// string-or-number comparison.

#include "executor/ros2tms/conditional_expression.hpp"

#include <cctype>

namespace tandem::executor::ros2tms {

namespace {

using Expr = ConditionalExpression;

std::vector<std::string> tokenize(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      out.emplace_back(1, c);
      ++i;
    } else if (c == '\'' || c == '"') {
      const std::size_t close = s.find(c, i + 1);
      if (close == std::string::npos) throw std::invalid_argument("unterminated string");
      out.emplace_back(s.substr(i, close - i + 1));
      i = close + 1;
    } else if (std::string_view("=!<>&|").find(c) != std::string::npos) {
      std::size_t e = i + 1;
      if (e < s.size() && std::string_view("=&|").find(s[e]) != std::string::npos) ++e;
      out.emplace_back(s.substr(i, e - i));
      i = e;
    } else {
      std::size_t e = i;
      while (e < s.size() && !std::isspace(static_cast<unsigned char>(s[e])) &&
             std::string_view("()=!<>&|'\"").find(s[e]) == std::string::npos) {
        ++e;
      }
      out.emplace_back(s.substr(i, e - i));
      i = e;
    }
  }
  return out;
}

class Parser {
 public:
  explicit Parser(std::vector<std::string> tokens) : t_(std::move(tokens)) {}
  Expr parse() {
    if (t_.empty()) throw std::invalid_argument("empty expression");
    Expr e = parse_or();
    if (pos_ != t_.size()) throw std::invalid_argument("unexpected '" + t_[pos_] + "'");
    return e;
  }

 private:
  bool at(std::string_view a, std::string_view b = "") const {
    return pos_ < t_.size() && (t_[pos_] == a || (!b.empty() && t_[pos_] == b));
  }
  Expr join(Expr::Kind kind, std::string_view word, std::string_view symbol,
            Expr (Parser::*next)()) {
    Expr first = (this->*next)();
    if (!at(word, symbol)) return first;
    Expr node;
    node.kind = kind;
    node.parts.push_back(std::move(first));
    while (at(word, symbol)) {
      ++pos_;
      node.parts.push_back((this->*next)());
    }
    return node;
  }
  Expr parse_or() { return join(Expr::Kind::kOr, "or", "||", &Parser::parse_and); }
  Expr parse_and() { return join(Expr::Kind::kAnd, "and", "&&", &Parser::parse_compare); }
  Expr parse_compare() {
    Expr left = operand();
    for (const char* op : {"==", "!=", "<=", ">=", "<", ">"}) {
      if (!at(op)) continue;
      ++pos_;
      Expr node;
      node.kind = Expr::Kind::kCompare;
      node.op = op;
      node.parts.push_back(std::move(left));
      node.parts.push_back(operand());
      return node;
    }
    return left;
  }
  Expr operand() {
    if (pos_ >= t_.size()) throw std::invalid_argument("expression ends too early");
    if (at("(")) {
      if (++depth_ > 64) throw std::invalid_argument("nested too deeply");
      ++pos_;
      Expr inner = parse_or();
      if (!at(")")) throw std::invalid_argument("missing ')'");
      ++pos_;
      --depth_;
      return inner;
    }
    const std::string& tok = t_[pos_];
    if (tok == ")" || tok == "and" || tok == "or" || tok == "&&" || tok == "||" ||
        std::string("=!<>").find(tok[0]) != std::string::npos) {
      throw std::invalid_argument("expected a key or a value, found '" + tok + "'");
    }
    ++pos_;
    Expr e;
    if (tok.front() == '\'' || tok.front() == '"') {
      e.text = tok.substr(1, tok.size() - 2);
    } else {
      const bool literal = tok == "true" || tok == "false" || tok == "True" || tok == "False" ||
                           std::isdigit(static_cast<unsigned char>(tok[0])) || tok[0] == '-';
      e.is_key = !literal;
      e.text = tok == "True" ? "true" : tok == "False" ? "false" : tok;
    }
    return e;
  }
  std::vector<std::string> t_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

std::string resolve(const Expr& e, const Blackboard& bb) {
  if (!e.is_key) return e.text;
  auto v = bb.get(e.text);
  return v ? common::to_string(*v) : std::string();
}

}  // namespace

bool holds(const ConditionalExpression& e, const Blackboard& bb) {
  switch (e.kind) {
    case Expr::Kind::kOr:
      for (const Expr& p : e.parts) {
        if (holds(p, bb)) return true;
      }
      return false;
    case Expr::Kind::kAnd:
      for (const Expr& p : e.parts) {
        if (!holds(p, bb)) return false;
      }
      return true;
    case Expr::Kind::kOperand:
      return resolve(e, bb) == "true";
    case Expr::Kind::kCompare: {
      const std::string l = resolve(e.parts[0], bb);
      const std::string r = resolve(e.parts[1], bb);
      const auto ln = to_number(Value{l});
      const auto rn = to_number(Value{r});
      int order;
      if (ln && rn) {
        order = *ln < *rn ? -1 : (*ln > *rn ? 1 : 0);
      } else {
        order = l < r ? -1 : (l > r ? 1 : 0);
      }
      if (e.op == "==") return order == 0;
      if (e.op == "!=") return order != 0;
      if (e.op == "<") return order < 0;
      if (e.op == ">") return order > 0;
      if (e.op == "<=") return order <= 0;
      return order >= 0;
    }
  }
  return false;
}

ConditionalExpression parse_conditional_expression(std::string_view text) {
  return Parser(tokenize(text)).parse();
}

}  // namespace tandem::executor::ros2tms
