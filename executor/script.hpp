#pragma once
// BehaviorTree.CPP's scripting language, for Script, ScriptCondition, Precondition
// and the _skipIf/_successIf/_failureIf/_while/_onSuccess/_onFailure/_onHalted/_post
// attributes. Parsed once at load (a located error for bad text), evaluated per tick.
//
//   statements := expr {";" expr}
//   expr: assignment (:= = += -= *= /=), ternary ?:, || && | ^ &, == != < <= > >=,
//         + - .. (string concat), * /, unary ! - ~, literals (numbers, 'strings',
//         true, false), blackboard keys (@key for the root), registered enums.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "executor/blackboard.hpp"

namespace tandem::executor {

using EnumTable = std::map<std::string, std::int64_t, std::less<>>;

/// A parse or evaluation error; `column` is 1-based in the script text (0: unknown).
class ScriptError : public std::runtime_error {
 public:
  ScriptError(int column, const std::string& message)
      : std::runtime_error(message), column_(column) {}
  [[nodiscard]] int column() const { return column_; }

 private:
  int column_;
};

class Script {
 public:
  Script();
  ~Script();
  Script(const Script&);
  Script(Script&&) noexcept;
  Script& operator=(const Script&);
  Script& operator=(Script&&) noexcept;

  /// Throws ScriptError on malformed text; an empty script is an error.
  [[nodiscard]] static Script parse(std::string_view source);

  /// Runs every statement; returns the value of the last. Throws ScriptError for
  /// unknown keys, `=` on a missing key, and operations on the wrong types.
  Value evaluate(Blackboard& blackboard, const EnumTable& enums) const;
  /// evaluate() converted to bool (ScriptCondition, preconditions).
  [[nodiscard]] bool evaluate_bool(Blackboard& blackboard, const EnumTable& enums) const;

  [[nodiscard]] const std::string& source() const { return source_; }

  struct Node;  // flat AST; defined in script.cpp

 private:
  std::string source_;
  std::vector<Node> nodes_;
  std::vector<int> statements_;
};

}  // namespace tandem::executor
