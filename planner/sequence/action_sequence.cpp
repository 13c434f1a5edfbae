#include "planner/sequence/action_sequence.hpp"

#include <cassert>

namespace tandem::planner {

bool operator==(const FlagExpr& a, const FlagExpr& b) {
  return a.kind == b.kind && a.flag == b.flag && a.equal == b.equal && a.value == b.value &&
         a.operands == b.operands;
}

bool operator==(const Step& a, const Step& b) {
  return a.number == b.number && a.skill == b.skill && a.arguments == b.arguments &&
         a.depends_on == b.depends_on && a.on_start == b.on_start && a.on_done == b.on_done &&
         a.reasoning == b.reasoning;
}

const std::string& Step::machine() const {
  static const std::string kNone;
  return arguments.empty() ? kNone : arguments.front().value;
}

const FlagDescription* ActionSequence::find_description(std::string_view flag) const {
  for (const FlagDescription& d : flags) {
    if (d.flag == flag) return &d;
  }
  return nullptr;
}

void collect_flags(const FlagExpr& expr, std::set<std::string>& out) {
  if (!expr.flag.empty()) out.insert(expr.flag);
  for (const FlagExpr& e : expr.operands) collect_flags(e, out);
}

std::optional<FlagExpr> without_flag(const FlagExpr& e, const std::string& flag) {
  if (e.kind == FlagExpr::Kind::kCompare || e.kind == FlagExpr::Kind::kFlag) {
    if (e.flag == flag) return std::nullopt;
    return e;
  }
  if (e.kind != FlagExpr::Kind::kAnd) return e;
  FlagExpr out = e;
  out.operands.clear();
  for (const FlagExpr& o : e.operands) {
    if (auto kept = without_flag(o, flag)) out.operands.push_back(std::move(*kept));
  }
  if (out.operands.empty()) return std::nullopt;
  if (out.operands.size() == 1) return out.operands.front();
  return out;
}

bool evaluate(const FlagExpr& expr,
              const std::function<std::optional<common::FlagValue>(std::string_view)>& lookup) {
  switch (expr.kind) {
    case FlagExpr::Kind::kFlag: {
      const auto v = lookup(expr.flag);
      return v && *v == common::FlagValue{true};
    }
    case FlagExpr::Kind::kCompare: {
      const common::FlagValue v = lookup(expr.flag).value_or(std::string());
      return (v == expr.value) == expr.equal;
    }
    case FlagExpr::Kind::kNot:
      assert(expr.operands.size() == 1);
      return !evaluate(expr.operands.front(), lookup);
    case FlagExpr::Kind::kAnd:
      for (const FlagExpr& e : expr.operands) {
        if (!evaluate(e, lookup)) return false;
      }
      return true;
    case FlagExpr::Kind::kOr:
      for (const FlagExpr& e : expr.operands) {
        if (evaluate(e, lookup)) return true;
      }
      return false;
  }
  return false;
}

}  // namespace tandem::planner
