#pragma once
// The flat AST of a Script. Internal to script_parser.cpp and script.cpp.

#include <string>

#include "executor/script.hpp"

namespace tandem::executor {

enum class ScriptOp {
  kLiteral,
  kName,
  kAssignNew,  // :=
  kAssign,     // =
  kAddAssign,
  kSubAssign,
  kMulAssign,
  kDivAssign,
  kTernary,
  kOr,
  kAnd,
  kBitOr,
  kBitXor,
  kBitAnd,
  kEqual,
  kNotEqual,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kAdd,
  kSub,
  kConcat,
  kMul,
  kDiv,
  kNot,
  kNegate,
  kComplement,
};

struct Script::Node {
  ScriptOp op = ScriptOp::kLiteral;
  Value value;       // kLiteral
  std::string name;  // kName and assignments
  int a = -1, b = -1, c = -1;
  int column = 0;
  // kName and assignments: the entry last found, on the blackboard with this id.
  mutable std::uint64_t cached_board = 0;
  mutable Blackboard::Entry* cached_entry = nullptr;
};

/// Parses `source` into `nodes` and the indices of its statements.
void parse_script(std::string_view source, std::vector<Script::Node>& nodes,
                  std::vector<int>& statements);

}  // namespace tandem::executor
