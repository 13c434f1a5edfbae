// Tokenizer and precedence-climbing parser for the scripting language.

#include <cctype>
#include <charconv>

#include "executor/script_ast.hpp"

namespace tandem::executor {
namespace {

enum class Tok { kNumber, kString, kName, kOp, kEnd };

struct Token {
  Tok kind = Tok::kEnd;
  std::string text;
  Value value;
  int column = 0;
};

std::vector<Token> tokenize(std::string_view s) {
  static const char* const kOps[] = {":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&",
                                     "||", "..", "=",  "<",  ">",  "+",  "-",  "*",  "/",  "!",
                                     "~",  "&",  "|",  "^",  "?",  ":",  "(",  ")",  ";"};
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const int column = static_cast<int>(i) + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@') {
      std::size_t e = i + 1;
      while (e < s.size() && (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '_')) ++e;
      std::string word(s.substr(i, e - i));
      if (word == "@") throw ScriptError(column, "'@' must be followed by a key name");
      Token t{Tok::kName, word, {}, column};
      if (word == "true" || word == "false") {
        t.kind = Tok::kNumber;  // a literal
        t.value = word == "true";
      }
      out.push_back(std::move(t));
      i = e;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      std::size_t e = i;
      bool real = false;
      if (c == '0' && i + 1 < s.size() && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
        e = i + 2;
        while (e < s.size() && std::isxdigit(static_cast<unsigned char>(s[e]))) ++e;
        std::int64_t v = 0;
        const auto r = std::from_chars(s.data() + i + 2, s.data() + e, v, 16);
        if (r.ec != std::errc() || e == i + 2) throw ScriptError(column, "bad hexadecimal number");
        out.push_back({Tok::kNumber, std::string(s.substr(i, e - i)), Value{v}, column});
        i = e;
        continue;
      }
      while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
      if (e + 1 < s.size() && s[e] == '.' && std::isdigit(static_cast<unsigned char>(s[e + 1]))) {
        real = true;
        ++e;
        while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
      }
      if (e < s.size() && (s[e] == 'e' || s[e] == 'E')) {
        std::size_t k = e + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
          real = true;
          e = k;
          while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
        }
      }
      Token t{Tok::kNumber, std::string(s.substr(i, e - i)), {}, column};
      if (real) {
        double d = 0;
        if (std::from_chars(t.text.data(), t.text.data() + t.text.size(), d).ec != std::errc()) {
          throw ScriptError(column, "number out of range");
        }
        t.value = d;
      } else {
        std::int64_t v = 0;
        if (std::from_chars(t.text.data(), t.text.data() + t.text.size(), v).ec != std::errc()) {
          throw ScriptError(column, "integer out of range");
        }
        t.value = v;
      }
      out.push_back(std::move(t));
      i = e;
      continue;
    }
    if (c == '\'' || c == '"') {
      const std::size_t close = s.find(c, i + 1);
      if (close == std::string_view::npos) throw ScriptError(column, "unterminated string");
      out.push_back({Tok::kString, "", std::string(s.substr(i + 1, close - i - 1)), column});
      i = close + 1;
      continue;
    }
    bool matched = false;
    for (const char* op : kOps) {
      const std::string_view o(op);
      if (s.substr(i, o.size()) == o) {
        out.push_back({Tok::kOp, std::string(o), {}, column});
        i += o.size();
        matched = true;
        break;
      }
    }
    if (!matched) throw ScriptError(column, std::string("unexpected character '") + c + "'");
  }
  out.push_back({Tok::kEnd, "", {}, static_cast<int>(s.size()) + 1});
  return out;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::vector<Script::Node>& nodes)
      : tokens_(std::move(tokens)), nodes_(nodes) {}

  void statements(std::vector<int>& out) {
    while (true) {
      while (is_op(";")) ++pos_;
      if (peek().kind == Tok::kEnd) break;
      out.push_back(assignment());
      if (peek().kind != Tok::kEnd && !is_op(";")) {
        throw ScriptError(peek().column,
                          "expected ';' or the end of the script, found '" + shown(peek()) + "'");
      }
    }
    if (out.empty()) throw ScriptError(1, "empty script");
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  bool is_op(std::string_view op) const { return peek().kind == Tok::kOp && peek().text == op; }
  static std::string shown(const Token& t) {
    if (t.kind == Tok::kEnd) return "end";
    if (t.kind == Tok::kString) return "'" + std::get<std::string>(t.value) + "'";
    return t.text;
  }
  int add(Script::Node n) {
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
  }
  void enter(int column) {
    if (++depth_ > kMaxDepth) throw ScriptError(column, "expression nested too deeply");
  }

  int assignment() {
    static const std::pair<const char*, ScriptOp> kAssign[] = {
        {":=", ScriptOp::kAssignNew}, {"=", ScriptOp::kAssign},     {"+=", ScriptOp::kAddAssign},
        {"-=", ScriptOp::kSubAssign}, {"*=", ScriptOp::kMulAssign}, {"/=", ScriptOp::kDivAssign}};
    if (peek().kind == Tok::kName && tokens_[pos_ + 1].kind == Tok::kOp) {
      for (const auto& [text, op] : kAssign) {
        if (tokens_[pos_ + 1].text != text) continue;
        Script::Node n;
        n.op = op;
        n.name = peek().text;
        n.column = peek().column;
        pos_ += 2;
        enter(n.column);
        n.a = assignment();
        --depth_;
        return add(std::move(n));
      }
    }
    return ternary();
  }

  int ternary() {
    const int cond = binary(0);
    if (!is_op("?")) return cond;
    Script::Node n;
    n.op = ScriptOp::kTernary;
    n.column = peek().column;
    ++pos_;
    enter(n.column);
    n.a = cond;
    n.b = ternary();
    if (!is_op(":")) throw ScriptError(peek().column, "expected ':' in a ?: expression");
    ++pos_;
    n.c = ternary();
    --depth_;
    return add(std::move(n));
  }

  // Binary operators by precedence level, lowest first.
  int binary(int level) {
    struct Level {
      std::vector<std::pair<const char*, ScriptOp>> ops;
    };
    static const Level kLevels[] = {
        {{{"||", ScriptOp::kOr}}},
        {{{"&&", ScriptOp::kAnd}}},
        {{{"|", ScriptOp::kBitOr}}},
        {{{"^", ScriptOp::kBitXor}}},
        {{{"&", ScriptOp::kBitAnd}}},
        {{{"==", ScriptOp::kEqual}, {"!=", ScriptOp::kNotEqual}}},
        {{{"<=", ScriptOp::kLessEqual},
          {">=", ScriptOp::kGreaterEqual},
          {"<", ScriptOp::kLess},
          {">", ScriptOp::kGreater}}},
        {{{"+", ScriptOp::kAdd}, {"-", ScriptOp::kSub}, {"..", ScriptOp::kConcat}}},
        {{{"*", ScriptOp::kMul}, {"/", ScriptOp::kDiv}}},
    };
    constexpr int kCount = static_cast<int>(std::size(kLevels));
    if (level == kCount) return unary();
    int left = binary(level + 1);
    while (true) {
      const ScriptOp* found = nullptr;
      for (const auto& [text, op] : kLevels[level].ops) {
        if (is_op(text)) found = &op;
      }
      if (found == nullptr) return left;
      Script::Node n;
      n.op = *found;
      n.column = peek().column;
      ++pos_;
      n.a = left;
      n.b = binary(level + 1);
      left = add(std::move(n));
    }
  }

  int unary() {
    static const std::pair<const char*, ScriptOp> kUnary[] = {
        {"!", ScriptOp::kNot}, {"-", ScriptOp::kNegate}, {"~", ScriptOp::kComplement}};
    for (const auto& [text, op] : kUnary) {
      if (!is_op(text)) continue;
      Script::Node n;
      n.op = op;
      n.column = peek().column;
      ++pos_;
      enter(n.column);
      n.a = unary();
      --depth_;
      return add(std::move(n));
    }
    return primary();
  }

  int primary() {
    const Token& t = peek();
    if (t.kind == Tok::kNumber || t.kind == Tok::kString) {
      ++pos_;
      Script::Node n;
      n.op = ScriptOp::kLiteral;
      n.value = t.value;
      n.column = t.column;
      return add(std::move(n));
    }
    if (t.kind == Tok::kName) {
      ++pos_;
      Script::Node n;
      n.op = ScriptOp::kName;
      n.name = t.text;
      n.column = t.column;
      return add(std::move(n));
    }
    if (is_op("(")) {
      ++pos_;
      enter(t.column);
      const int inner = assignment();
      --depth_;
      if (!is_op(")")) {
        throw ScriptError(peek().column,
                          "expected ')' to close the '(' at column " + std::to_string(t.column));
      }
      ++pos_;
      return inner;
    }
    throw ScriptError(t.column, "expected a value, found '" + shown(t) + "'");
  }

  static constexpr int kMaxDepth = 200;
  std::vector<Token> tokens_;
  std::vector<Script::Node>& nodes_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

void parse_script(std::string_view source, std::vector<Script::Node>& nodes,
                  std::vector<int>& statements) {
  Parser(tokenize(source), nodes).statements(statements);
}

}  // namespace tandem::executor
