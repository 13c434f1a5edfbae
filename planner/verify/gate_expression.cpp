#include "planner/verify/gate_expression.hpp"

#include <stdexcept>

#include "executor/ros2tms/conditional_expression.hpp"

namespace tandem::planner::internal {
namespace {

using executor::ros2tms::ConditionalExpression;
using Result = std::variant<FlagExpr, std::string>;

class Converter {
 public:
  explicit Converter(const std::map<std::string, std::string>& readers) : readers_(readers) {}

  Result convert(const ConditionalExpression& e) const {
    using Kind = ConditionalExpression::Kind;
    switch (e.kind) {
      case Kind::kOr:
      case Kind::kAnd: {
        FlagExpr out;
        out.kind = e.kind == Kind::kOr ? FlagExpr::Kind::kOr : FlagExpr::Kind::kAnd;
        for (const ConditionalExpression& p : e.parts) {
          Result r = convert(p);
          if (auto* why = std::get_if<std::string>(&r)) return std::move(*why);
          out.operands.push_back(std::get<FlagExpr>(std::move(r)));
        }
        return out;
      }
      case Kind::kOperand: {
        if (!e.is_key) return "the constant '" + e.text + "' stands alone";
        FlagExpr out;
        out.kind = FlagExpr::Kind::kFlag;
        if (auto why = flag_of(e.text, out.flag)) return *why;
        return out;
      }
      case Kind::kCompare:
        return compare(e);
    }
    return std::string("unknown expression");
  }

 private:
  // The global flag local `key` holds, or why there is none.
  std::optional<std::string> flag_of(const std::string& key, std::string& flag) const {
    const auto it = readers_.find(key);
    if (it == readers_.end())
      return "it reads local key '" + key + "', which no reader in the gate fills";
    flag = it->second;
    return std::nullopt;
  }

  Result compare(const ConditionalExpression& e) const {
    const ConditionalExpression& l = e.parts[0];
    const ConditionalExpression& r = e.parts[1];
    const std::string shown = l.text + " " + e.op + " " + r.text;
    if (e.op != "==" && e.op != "!=")
      return "'" + shown + "' orders values; the model compares flags for equality only";
    if (l.kind != ConditionalExpression::Kind::kOperand ||
        r.kind != ConditionalExpression::Kind::kOperand || l.is_key == r.is_key) {
      return "'" + shown + "' does not compare one key with one value";
    }
    const ConditionalExpression& key = l.is_key ? l : r;
    const ConditionalExpression& literal = l.is_key ? r : l;
    FlagExpr out;
    out.kind = FlagExpr::Kind::kCompare;
    out.equal = e.op == "==";
    out.value = common::parse_flag_value(literal.text);
    if (auto why = flag_of(key.text, out.flag)) return *why;
    return out;
  }

  const std::map<std::string, std::string>& readers_;
};

}  // namespace

std::variant<FlagExpr, std::string> gate_expression(
    std::string_view text, const std::map<std::string, std::string>& readers) {
  ConditionalExpression parsed;
  try {
    parsed = executor::ros2tms::parse_conditional_expression(text);
  } catch (const std::invalid_argument& e) {
    return std::string("it does not parse: ") + e.what();
  }
  return Converter(readers).convert(parsed);
}

}  // namespace tandem::planner::internal
