#pragma once
// The Action Sequence: the paper's intermediate representation between an English
// instruction and the behavior trees. Numbered steps `skill(machine, args)` with a
// precondition over flags (`depends_on`), explicit effects (`on_start`, `on_done`)
// and a reasoning comment, followed by descriptions of the generated flags.

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/flag_value.hpp"

namespace tandem::planner {

/// 1-based line and column (in code points) in the text the sequence was parsed from.
struct SourceLocation {
  int line = 0;
  int column = 0;
};

/// A boolean precondition over flags.
struct FlagExpr {
  enum class Kind {
    kFlag,     ///< bare `FLAG`: true when the flag's value is true
    kCompare,  ///< `FLAG==value` or `FLAG!=value`
    kNot,
    kAnd,
    kOr,
  };
  Kind kind = Kind::kFlag;
  std::string flag;                ///< kFlag, kCompare
  bool equal = true;               ///< kCompare: `==` (true) or `!=` (false)
  common::FlagValue value = true;  ///< kCompare
  std::vector<FlagExpr> operands;  ///< kNot: one; kAnd, kOr: two or more
  SourceLocation location;

  friend bool operator==(const FlagExpr& a, const FlagExpr& b);
};

/// `FLAG=value` in an on_start or on_done list.
struct Effect {
  std::string flag;
  common::FlagValue value = true;
  SourceLocation location;

  friend bool operator==(const Effect& a, const Effect& b) {
    return a.flag == b.flag && a.value == b.value;
  }
};

/// A skill argument: a machine id or place name, optionally `name=value`.
struct Argument {
  std::string keyword;  ///< empty for positional arguments
  std::string value;
  SourceLocation location;

  friend bool operator==(const Argument& a, const Argument& b) {
    return a.keyword == b.keyword && a.value == b.value;
  }
};

struct Step {
  int number = 0;
  std::string skill;
  std::vector<Argument> arguments;  ///< arguments[0] is the machine
  std::optional<FlagExpr> depends_on;
  std::vector<Effect> on_start;
  std::vector<Effect> on_done;
  std::string reasoning;
  SourceLocation location;  ///< of the step number
  SourceLocation skill_location;

  /// The machine that performs the step (first argument), or empty.
  [[nodiscard]] const std::string& machine() const;

  friend bool operator==(const Step& a, const Step& b);
};

/// `NAME: description` after the steps, for a generated flag.
struct FlagDescription {
  std::string flag;
  std::string text;
  SourceLocation location;

  friend bool operator==(const FlagDescription& a, const FlagDescription& b) {
    return a.flag == b.flag && a.text == b.text;
  }
};

struct ActionSequence {
  std::vector<Step> steps;
  std::vector<FlagDescription> flags;

  [[nodiscard]] const FlagDescription* find_description(std::string_view flag) const;
  friend bool operator==(const ActionSequence& a, const ActionSequence& b) {
    return a.steps == b.steps && a.flags == b.flags;
  }
};

/// Every flag the expression reads.
void collect_flags(const FlagExpr& expr, std::set<std::string>& out);

/// `expr` without its tests of `flag` where they are conjuncts (a conjunction left
/// empty becomes nullopt). Tests under `or` or `not` stay: they cannot be dropped
/// without changing what the rest means.
[[nodiscard]] std::optional<FlagExpr> without_flag(const FlagExpr& expr, const std::string& flag);

/// Evaluates with ROS2-TMS ConditionalExpression semantics: a flag that `lookup`
/// cannot find compares as the empty string (so `F==false` is false for a missing F).
[[nodiscard]] bool evaluate(
    const FlagExpr& expr,
    const std::function<std::optional<common::FlagValue>(std::string_view)>& lookup);

}  // namespace tandem::planner
