#include "planner/sequence/action_sequence_parser.hpp"

#include <cctype>
#include <deque>

#include "planner/sequence/action_sequence_lexer.hpp"
#include "planner/sequence/step_parser.hpp"
#include "planner/sequence/text_lines.hpp"

namespace tandem::planner {
namespace {

using common::Diagnostic;
using common::Severity;

enum class LineKind {
  kBlank,
  kFence,
  kComment,
  kStep,
  kNumbered,
  kContinuation,
  kDescription,
  kOther
};

struct Classified {
  LineKind kind = LineKind::kOther;
  std::size_t start = 0;  ///< kStep: offset of the step number; kDescription: of the name
  int number = 0;         ///< kStep, kNumbered: the step number
  std::string flag;       ///< kDescription
  std::string text;       ///< kDescription
  std::size_t text_start = 0;
};

bool is_space(char c) { return c == ' '; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::size_t skip_spaces(const std::string& s, std::size_t i) {
  while (i < s.size() && is_space(s[i])) ++i;
  return i;
}

// Skips a Markdown list bullet ("- ", "* ", "+ ").
std::size_t skip_bullet(const std::string& s, std::size_t i) {
  if (i + 1 < s.size() && (s[i] == '-' || s[i] == '*' || s[i] == '+') && s[i + 1] == ' ') {
    return skip_spaces(s, i + 1);
  }
  return i;
}

// Case-insensitive: models write AND, Depends_on, ...
bool starts_with_word(const std::string& s, std::size_t i, std::string_view word) {
  if (i + word.size() > s.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k) {
    if (std::tolower(static_cast<unsigned char>(s[i + k])) != word[k]) return false;
  }
  const std::size_t e = i + word.size();
  return e >= s.size() || !is_ident(s[e]);
}

// A generated-flag name as the paper writes them: upper case, digits and '_', with
// at least one '_' so that prose such as "NOTE:" is not taken for a flag.
bool looks_like_flag_name(std::string_view name) {
  if (name.empty() || !std::isupper(static_cast<unsigned char>(name[0]))) return false;
  bool underscore = false;
  for (char c : name) {
    if (c == '_') {
      underscore = true;
    } else if (!std::isupper(static_cast<unsigned char>(c)) && !is_digit(c)) {
      return false;
    }
  }
  return underscore;
}

bool classify_description(const std::string& s, std::size_t i, Classified& out) {
  i = skip_bullet(s, i);
  while (i < s.size() && (s[i] == '*' || s[i] == '`')) ++i;
  const std::size_t name_start = i;
  while (i < s.size() && is_ident(s[i])) ++i;
  const std::string name = s.substr(name_start, i - name_start);
  if (!looks_like_flag_name(name)) return false;
  while (i < s.size() && (s[i] == '*' || s[i] == '`')) ++i;
  i = skip_spaces(s, i);
  if (i < s.size() && s[i] == ':') {
    ++i;
  } else if (i + 1 < s.size() && s[i] == '-' && s[i + 1] == ' ') {
    ++i;
  } else {
    return false;
  }
  // Bold that closes after the colon: "**FLAG:** text".
  while (i < s.size() && (s[i] == '*' || s[i] == '`')) ++i;
  i = skip_spaces(s, i);
  std::size_t e = s.size();
  while (e > i && is_space(s[e - 1])) --e;
  out.kind = LineKind::kDescription;
  out.start = name_start;
  out.flag = name;
  out.text = s.substr(i, e - i);
  out.text_start = i;
  return true;
}

Classified classify(const TextLine& line) {
  const std::string& s = line.text;
  Classified out;
  const std::size_t first = skip_spaces(s, 0);
  if (first == s.size()) {
    out.kind = LineKind::kBlank;
    return out;
  }
  if (s.compare(first, 3, "```") == 0 || s.compare(first, 3, "~~~") == 0) {
    out.kind = LineKind::kFence;
    return out;
  }
  if (first > 0) {
    for (std::string_view word : {"depends_on", "on_start", "on_done", "and", "or", "not"}) {
      if (starts_with_word(s, first, word)) {
        out.kind = LineKind::kContinuation;
        out.start = first;
        return out;
      }
    }
    if (s.compare(first, 2, "&&") == 0 || s.compare(first, 2, "||") == 0 || s[first] == '#') {
      out.kind = LineKind::kContinuation;
      out.start = first;
      return out;
    }
  }
  if (s[first] == '#') {
    out.kind = LineKind::kComment;
    return out;
  }
  std::size_t i = skip_bullet(s, first);
  std::size_t bold = i;
  while (bold < s.size() && s[bold] == '*') ++bold;
  if (bold < s.size() && is_digit(s[bold])) {
    const std::size_t number_start = bold;
    std::size_t j = bold;
    while (j < s.size() && is_digit(s[j])) ++j;
    const std::string digits = s.substr(number_start, j - number_start);
    std::size_t k = j;
    while (k < s.size() && s[k] == '*') ++k;
    k = skip_spaces(s, k);
    if (k < s.size() && (s[k] == '.' || s[k] == ')') && !(k + 1 < s.size() && is_digit(s[k + 1]))) {
      out.number = digits.size() > 6 ? -1 : std::stoi(digits);
      std::size_t m = skip_spaces(s, k + 1);
      while (m < s.size() && s[m] == '*') ++m;
      m = skip_spaces(s, m);
      std::size_t n = m;
      while (n < s.size() && is_ident(s[n])) ++n;
      const bool call =
          n > m && !is_digit(s[m]) && skip_spaces(s, n) < s.size() && s[skip_spaces(s, n)] == '(';
      out.kind = call ? LineKind::kStep : LineKind::kNumbered;
      out.start = number_start;
      return out;
    }
  }
  if (classify_description(s, first, out)) return out;
  out.kind = LineKind::kOther;
  return out;
}

class SequenceParser {
 public:
  SequenceParser(std::string_view text, const std::string& file)
      : file_(file), lines_(split_and_fold_lines(text)) {}

  ParseResult run() {
    ParseResult result;
    std::vector<Classified> kinds;
    kinds.reserve(lines_.size());
    for (const TextLine& l : lines_) kinds.push_back(classify(l));

    std::size_t first = lines_.size(), last = 0;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i].kind != LineKind::kStep) continue;
      if (first == lines_.size()) first = i;
      last = i;
    }
    if (first == lines_.size()) {
      error(1, 1,
            "no Action Sequence steps found: expected numbered lines such as "
            "`1. initial_pose(excavator) # reason`");
      result.diagnostics = std::move(diagnostics_);
      return result;
    }

    ActionSequence sequence;
    std::vector<const TextLine*> step_lines;  // the lines of the step being collected
    std::vector<std::size_t> step_starts;
    auto flush = [&]() {
      if (step_lines.empty()) return;
      if (auto step = parse_step(step_lines, step_starts, file_, diagnostics_)) {
        sequence.steps.push_back(std::move(*step));
      }
      step_lines.clear();
      step_starts.clear();
    };

    for (std::size_t i = first; i <= last; ++i) {
      const TextLine& line = lines_[i];
      const Classified& c = kinds[i];
      check_utf8(line, c.kind);
      switch (c.kind) {
        case LineKind::kStep:
          flush();
          step_lines.push_back(&unbolded(line, c.start));
          step_starts.push_back(c.start);
          break;
        case LineKind::kContinuation:
          step_lines.push_back(&line);
          step_starts.push_back(c.start);
          break;
        case LineKind::kBlank:
        case LineKind::kFence:
        case LineKind::kComment:
          break;
        case LineKind::kNumbered:
          error_at(line, c.start,
                   "step " + std::to_string(c.number) +
                       " has no skill call: expected `skill(machine, ...)` after the number");
          break;
        case LineKind::kDescription:
          error_at(line, c.start,
                   "flag description between steps: describe generated flags after the last "
                   "step");
          break;
        case LineKind::kOther:
          error_at(line, skip_spaces(line.text, 0),
                   "unexpected text between steps: expected a numbered step such as "
                   "`2. move(dump_truck, loading_site)`, or put it after a '#'");
          break;
      }
    }
    bool in_tail = true;  // still directly after the last step
    FlagDescription* open_description = nullptr;
    for (std::size_t i = last + 1; i < lines_.size(); ++i) {
      const TextLine& line = lines_[i];
      const Classified& c = kinds[i];
      if (c.kind == LineKind::kContinuation && in_tail) {
        check_utf8(line, c.kind);
        step_lines.push_back(&line);
        step_starts.push_back(c.start);
        continue;
      }
      if (c.kind == LineKind::kBlank) {
        open_description = nullptr;
        continue;
      }
      if (c.kind == LineKind::kNumbered && in_tail) {
        // A numbered line that continues the count is a step gone wrong, not prose.
        if (c.number == kinds[last].number + 1) {
          error_at(line, c.start,
                   "step " + std::to_string(c.number) +
                       " has no skill call: expected `skill(machine, ...)` after the number");
        }
      }
      in_tail = false;
      if (c.kind == LineKind::kDescription) {
        check_utf8(line, c.kind);
        sequence.flags.push_back({c.flag, c.text, {line.number, line.column_at(c.start)}});
        open_description = &sequence.flags.back();
      } else if (open_description != nullptr && c.kind == LineKind::kOther && !line.text.empty() &&
                 line.text[0] == ' ') {
        // An indented line continues the description above it.
        check_utf8(line, c.kind);
        const std::size_t b = skip_spaces(line.text, 0);
        std::size_t e = line.text.size();
        while (e > b && is_space(line.text[e - 1])) --e;
        if (!open_description->text.empty()) open_description->text += ' ';
        open_description->text += line.text.substr(b, e - b);
      } else {
        open_description = nullptr;
      }
    }
    flush();

    result.diagnostics = std::move(diagnostics_);
    if (!common::has_errors(result.diagnostics)) result.sequence = std::move(sequence);
    return result;
  }

 private:
  void error(int line, int column, std::string message) {
    diagnostics_.push_back({Severity::kError, file_, line, column, "", std::move(message)});
  }
  void error_at(const TextLine& line, std::size_t offset, std::string message) {
    error(line.number, line.column_at(offset), std::move(message));
  }
  // The step line with Markdown bold around its number ("**1.** move(...)") blanked out.
  const TextLine& unbolded(const TextLine& line, std::size_t number_start) {
    const std::string& t = line.text;
    std::size_t b = number_start;
    while (b > 0 && t[b - 1] == '*') --b;
    std::size_t e = number_start;
    while (e < t.size() && is_digit(t[e])) ++e;
    const auto skip_stars = [&](std::size_t i) {
      while (i < t.size() && (t[i] == '*' || t[i] == ' ')) ++i;
      return i;
    };
    e = skip_stars(e);
    if (e < t.size() && (t[e] == '.' || t[e] == ')')) e = skip_stars(e + 1);
    if (t.find('*', b) >= e) return line;
    TextLine copy = line;
    for (std::size_t k = b; k < e; ++k) {
      if (copy.text[k] == '*') copy.text[k] = ' ';
    }
    rewritten_.push_back(std::move(copy));
    return rewritten_.back();
  }

  void check_utf8(const TextLine& line, LineKind kind) {
    if (line.invalid_utf8_column == 0 || kind == LineKind::kBlank || kind == LineKind::kFence ||
        kind == LineKind::kComment) {
      return;
    }
    error(line.number, line.invalid_utf8_column, "malformed UTF-8 byte sequence");
  }

  std::string file_;
  std::vector<TextLine> lines_;
  std::deque<TextLine> rewritten_;  // stable addresses for step_lines
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace

ParseResult parse_action_sequence(std::string_view text, const std::string& file) {
  return SequenceParser(text, file).run();
}

}  // namespace tandem::planner
