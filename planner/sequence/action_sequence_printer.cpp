#include "planner/sequence/action_sequence_printer.hpp"

#include <algorithm>
#include <cctype>

namespace tandem::planner {
namespace {

int precedence(FlagExpr::Kind kind) {
  switch (kind) {
    case FlagExpr::Kind::kOr:
      return 0;
    case FlagExpr::Kind::kAnd:
      return 1;
    case FlagExpr::Kind::kNot:
      return 2;
    default:
      return 3;
  }
}

void print_into(const FlagExpr& e, std::string& out);

void print_operand(const FlagExpr& child, int parent_precedence, std::string& out) {
  const bool parens = precedence(child.kind) <= parent_precedence &&
                      precedence(child.kind) < precedence(FlagExpr::Kind::kNot);
  if (parens) out += '(';
  print_into(child, out);
  if (parens) out += ')';
}

void print_into(const FlagExpr& e, std::string& out) {
  switch (e.kind) {
    case FlagExpr::Kind::kFlag:
      out += e.flag;
      return;
    case FlagExpr::Kind::kCompare:
      out += e.flag;
      out += e.equal ? "==" : "!=";
      out += print_value(e.value);
      return;
    case FlagExpr::Kind::kNot:
      out += "not ";
      print_operand(e.operands.front(), precedence(FlagExpr::Kind::kNot) - 1, out);
      return;
    case FlagExpr::Kind::kAnd:
    case FlagExpr::Kind::kOr: {
      const char* op = e.kind == FlagExpr::Kind::kAnd ? " and " : " or ";
      for (std::size_t i = 0; i < e.operands.size(); ++i) {
        if (i > 0) out += op;
        print_operand(e.operands[i], precedence(e.kind), out);
      }
      return;
    }
  }
}

void print_effects(const char* keyword, const std::vector<Effect>& effects, std::string& out) {
  if (effects.empty()) return;
  out += ' ';
  out += keyword;
  for (std::size_t i = 0; i < effects.size(); ++i) {
    out += i == 0 ? " " : ", ";
    out += effects[i].flag + "=" + print_value(effects[i].value);
  }
}

// Names print bare; anything else (a quoted argument with spaces, say) stays quoted so
// that it parses back as one argument.
std::string print_argument(const std::string& value) {
  const bool name = !value.empty() && !std::isdigit(static_cast<unsigned char>(value[0])) &&
                    std::all_of(value.begin(), value.end(),
                                [](unsigned char c) { return std::isalnum(c) || c == '_'; });
  return name ? value : print_value(common::FlagValue{value});
}

}  // namespace

std::string print_value(const common::FlagValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) {
    std::string out = "\"";
    for (char c : *s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  return common::to_string(value);
}

std::string print_expr(const FlagExpr& expr) {
  std::string out;
  print_into(expr, out);
  return out;
}

std::string print_step(const Step& step) {
  std::string out = std::to_string(step.number) + ". " + step.skill + "(";
  for (std::size_t i = 0; i < step.arguments.size(); ++i) {
    if (i > 0) out += ", ";
    if (!step.arguments[i].keyword.empty()) out += step.arguments[i].keyword + "=";
    out += print_argument(step.arguments[i].value);
  }
  out += ")";
  if (step.depends_on) out += " depends_on " + print_expr(*step.depends_on);
  print_effects("on_start", step.on_start, out);
  print_effects("on_done", step.on_done, out);
  if (!step.reasoning.empty()) out += " # " + step.reasoning;
  return out;
}

std::string print_action_sequence(const ActionSequence& sequence) {
  std::string out;
  for (const Step& step : sequence.steps) out += print_step(step) + "\n";
  if (!sequence.flags.empty()) {
    out += "\n";
    for (const FlagDescription& d : sequence.flags) out += d.flag + ": " + d.text + "\n";
  }
  return out;
}

}  // namespace tandem::planner
