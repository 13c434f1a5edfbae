// Evaluation of the scripting language, with BehaviorTree.CPP's rules: arithmetic in
// double, '+' also joins two strings, '..' joins anything, comparisons between numbers
// or between strings, `=` only on an existing key.

#include <cmath>

#include "executor/script_ast.hpp"

namespace tandem::executor {
namespace {

using Node = Script::Node;

std::string describe(const Value& v) {
  if (std::holds_alternative<std::string>(v)) return "'" + std::get<std::string>(v) + "'";
  return common::to_string(v);
}

// Numbers, booleans, and strings that read as numbers ("3" from an XML port).
std::optional<double> numeric(const Value& v) { return to_number(v); }

class Evaluator {
 public:
  Evaluator(const std::vector<Node>& nodes, Blackboard& bb, const EnumTable& enums)
      : nodes_(nodes), bb_(bb), enums_(enums) {}

  Value eval(int index) {
    const Node& n = nodes_[static_cast<std::size_t>(index)];
    switch (n.op) {
      case ScriptOp::kLiteral:
        return n.value;
      case ScriptOp::kName: {
        if (!enums_.empty()) {
          if (auto e = enums_.find(n.name); e != enums_.end()) return Value{e->second};
        }
        if (const Blackboard::Entry* e = entry(n)) return e->value();
        throw ScriptError(n.column, "unknown blackboard key or enum '" + n.name + "'");
      }
      case ScriptOp::kAssignNew: {
        Value v = eval(n.a);
        if (Blackboard::Entry* target = entry(n)) {
          target->assign(v);
        } else {
          bb_.set(n.name, v);
        }
        return v;
      }
      case ScriptOp::kAssign: {
        Blackboard::Entry* target = entry(n);
        if (target == nullptr) {
          throw ScriptError(n.column, "'" + n.name + "' does not exist; use ':=' to create it");
        }
        Value v = eval(n.a);
        target->assign(v);
        return v;
      }
      case ScriptOp::kAddAssign:
      case ScriptOp::kSubAssign:
      case ScriptOp::kMulAssign:
      case ScriptOp::kDivAssign: {
        Blackboard::Entry* current = entry(n);
        if (current == nullptr) throw ScriptError(n.column, "'" + n.name + "' does not exist");
        static constexpr ScriptOp kBinary[] = {ScriptOp::kAdd, ScriptOp::kSub, ScriptOp::kMul,
                                               ScriptOp::kDiv};
        const ScriptOp op =
            kBinary[static_cast<int>(n.op) - static_cast<int>(ScriptOp::kAddAssign)];
        Value v = arithmetic(op, current->value(), eval(n.a), n.column);
        current->assign(v);
        return v;
      }
      case ScriptOp::kTernary:
        return truth(eval(n.a), n.column) ? eval(n.b) : eval(n.c);
      case ScriptOp::kOr:
        return truth(eval(n.a), n.column) || truth(eval(n.b), n.column);
      case ScriptOp::kAnd:
        return truth(eval(n.a), n.column) && truth(eval(n.b), n.column);
      case ScriptOp::kBitOr:
      case ScriptOp::kBitXor:
      case ScriptOp::kBitAnd: {
        const std::int64_t l = integer(eval(n.a), n.column);
        const std::int64_t r = integer(eval(n.b), n.column);
        return Value{n.op == ScriptOp::kBitOr    ? (l | r)
                     : n.op == ScriptOp::kBitXor ? (l ^ r)
                                                 : (l & r)};
      }
      case ScriptOp::kEqual:
      case ScriptOp::kNotEqual:
      case ScriptOp::kLess:
      case ScriptOp::kLessEqual:
      case ScriptOp::kGreater:
      case ScriptOp::kGreaterEqual:
        return compare(n.op, eval(n.a), eval(n.b), n.column);
      case ScriptOp::kAdd:
      case ScriptOp::kSub:
      case ScriptOp::kMul:
      case ScriptOp::kDiv:
        return arithmetic(n.op, eval(n.a), eval(n.b), n.column);
      case ScriptOp::kConcat:
        return common::to_string(eval(n.a)) + common::to_string(eval(n.b));
      case ScriptOp::kNot:
        return !truth(eval(n.a), n.column);
      case ScriptOp::kNegate: {
        const Value v = eval(n.a);
        const auto d = numeric(v);
        if (!d) throw ScriptError(n.column, "cannot negate " + describe(v));
        return -*d;
      }
      case ScriptOp::kComplement:
        return Value{~integer(eval(n.a), n.column)};
    }
    return Value{};
  }

 private:
  // The blackboard entry a name resolves to, cached in the node (see Blackboard::id);
  // nullptr while it is unset.
  Blackboard::Entry* entry(const Node& n) {
    Blackboard::Entry* e = n.cached_board == bb_.id() ? n.cached_entry : nullptr;
    if (e == nullptr) {
      e = bb_.find_entry(n.name);
      if (e == nullptr) return nullptr;
      n.cached_board = bb_.id();
      n.cached_entry = e;
    }
    return e->present() ? e : nullptr;
  }

  static bool truth(const Value& v, int column) {
    const auto b = to_bool(v);
    if (!b) throw ScriptError(column, describe(v) + " is not a boolean");
    return *b;
  }
  static std::int64_t integer(const Value& v, int column) {
    const auto i = to_integer(v);
    if (!i) throw ScriptError(column, describe(v) + " is not an integer");
    return *i;
  }
  static Value arithmetic(ScriptOp op, const Value& l, const Value& r, int column) {
    const auto a = numeric(l);
    const auto b = numeric(r);
    if (a && b) {
      switch (op) {
        case ScriptOp::kAdd:
          return *a + *b;
        case ScriptOp::kSub:
          return *a - *b;
        case ScriptOp::kMul:
          return *a * *b;
        default:
          return *a / *b;
      }
    }
    if (op == ScriptOp::kAdd && std::holds_alternative<std::string>(l) &&
        std::holds_alternative<std::string>(r)) {
      return std::get<std::string>(l) + std::get<std::string>(r);
    }
    throw ScriptError(column, "cannot apply arithmetic to " + describe(l) + " and " + describe(r));
  }
  static Value compare(ScriptOp op, const Value& l, const Value& r, int column) {
    int order = 0;
    const auto a = numeric(l);
    const auto b = numeric(r);
    const bool ls = std::holds_alternative<std::string>(l);
    const bool rs = std::holds_alternative<std::string>(r);
    if (a && b) {
      order = *a < *b ? -1 : (*a > *b ? 1 : 0);
    } else if (ls && rs) {
      const int c = std::get<std::string>(l).compare(std::get<std::string>(r));
      order = c < 0 ? -1 : (c > 0 ? 1 : 0);
    } else if ((ls || rs) && (op == ScriptOp::kEqual || op == ScriptOp::kNotEqual)) {
      // A string and a boolean: "true" equals true.
      order = common::to_string(l) == common::to_string(r) ? 0 : 1;
    } else {
      throw ScriptError(column, "cannot compare " + describe(l) + " with " + describe(r));
    }
    switch (op) {
      case ScriptOp::kEqual:
        return order == 0;
      case ScriptOp::kNotEqual:
        return order != 0;
      case ScriptOp::kLess:
        return order < 0;
      case ScriptOp::kLessEqual:
        return order <= 0;
      case ScriptOp::kGreater:
        return order > 0;
      default:
        return order >= 0;
    }
  }

  const std::vector<Node>& nodes_;
  Blackboard& bb_;
  const EnumTable& enums_;
};

// Folds operators whose operands are all literals (`2*3` becomes `6`) so that ticks
// do not redo them. Nodes come after their operands, so one forward pass folds
// bottom-up. An operation that would fail is left for evaluation to report.
void fold_constants(std::vector<Node>& nodes) {
  Blackboard empty;
  const EnumTable no_enums;
  const auto literal = [&](int i) {
    return i < 0 || nodes[static_cast<std::size_t>(i)].op == ScriptOp::kLiteral;
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Node& n = nodes[i];
    const bool foldable = n.op != ScriptOp::kLiteral && n.op != ScriptOp::kName &&
                          n.op != ScriptOp::kTernary &&
                          (n.op < ScriptOp::kAssignNew || n.op > ScriptOp::kDivAssign);
    if (!foldable || n.a < 0 || !literal(n.a) || !literal(n.b)) continue;
    try {
      Value v = Evaluator(nodes, empty, no_enums).eval(static_cast<int>(i));
      n.op = ScriptOp::kLiteral;
      n.value = std::move(v);
    } catch (const ScriptError&) {
    }
  }
}

}  // namespace

Script::Script() = default;
Script::~Script() = default;
Script::Script(const Script&) = default;
Script::Script(Script&&) noexcept = default;
Script& Script::operator=(const Script&) = default;
Script& Script::operator=(Script&&) noexcept = default;

Script Script::parse(std::string_view source) {
  Script s;
  s.source_ = std::string(source);
  parse_script(source, s.nodes_, s.statements_);
  fold_constants(s.nodes_);
  return s;
}

Value Script::evaluate(Blackboard& blackboard, const EnumTable& enums) const {
  Evaluator e(nodes_, blackboard, enums);
  Value last;
  for (int statement : statements_) last = e.eval(statement);
  return last;
}

bool Script::evaluate_bool(Blackboard& blackboard, const EnumTable& enums) const {
  const Value v = evaluate(blackboard, enums);
  const auto b = to_bool(v);
  if (!b) throw ScriptError(0, "script '" + source_ + "' gives " + describe(v) + ", not a boolean");
  return *b;
}

}  // namespace tandem::executor
