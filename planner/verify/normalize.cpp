#include "planner/verify/normalize.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/verify/model_checker.hpp"
#include "planner/verify/plan_model.hpp"

namespace tandem::planner {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Drops `flag` from every gate (as a conjunct) and every write; false when a gate
// tests it where it cannot be dropped.
bool drop(ActionSequence& seq, const std::string& flag) {
  for (Step& s : seq.steps) {
    if (s.depends_on) {
      s.depends_on = without_flag(*s.depends_on, flag);
      std::set<std::string> left;
      if (s.depends_on) collect_flags(*s.depends_on, left);
      if (left.count(flag)) return false;
    }
    for (auto* effects : {&s.on_start, &s.on_done}) {
      effects->erase(std::remove_if(effects->begin(), effects->end(),
                                    [&](const Effect& e) { return e.flag == flag; }),
                     effects->end());
    }
  }
  seq.flags.erase(std::remove_if(seq.flags.begin(), seq.flags.end(),
                                 [&](const FlagDescription& d) { return d.flag == flag; }),
                  seq.flags.end());
  return true;
}

struct Verdict {
  VerifyReport report;
  std::vector<common::Diagnostic> diagnostics;
};

Verdict check(const ActionSequence& seq, const site::Site& site) {
  Verdict v;
  v.report = verify_model(model_of_plan(seq, site, "", v.diagnostics), site);
  return v;
}

std::string describe(const ActionSequence& seq, std::size_t a, std::size_t b) {
  return "step " + std::to_string(seq.steps[b].number) + " could start before step " +
         std::to_string(seq.steps[a].number) + " has acted";
}

}  // namespace

std::string line_diff(const std::string& before, const std::string& after) {
  const std::vector<std::string> a = lines_of(before), b = lines_of(after);
  // Longest common subsequence table; sequences are tens of lines.
  std::vector<std::vector<int>> lcs(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (std::size_t i = a.size(); i-- > 0;) {
    for (std::size_t j = b.size(); j-- > 0;) {
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    }
  }
  std::string out;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && a[i] == b[j]) {
      out += "  " + a[i++] + "\n";
      ++j;
    } else if (i < a.size() && (j == b.size() || lcs[i + 1][j] >= lcs[i][j + 1])) {
      out += "- " + a[i++] + "\n";
    } else {
      out += "+ " + b[j++] + "\n";
    }
  }
  return out;
}

NormalizeResult normalize_sequence(const ActionSequence& input, const site::Site& site) {
  NormalizeResult result;
  result.sequence = input;
  const Verdict original = check(input, site);
  if (!original.report.ok() || !original.diagnostics.empty()) {
    result.why_not = "the sequence does not verify; fix its findings first (tandem verify)";
    return result;
  }
  result.ok = true;
  std::vector<std::string> flags;
  for (const FlagDescription& d : input.flags) flags.push_back(d.flag);
  for (const Step& s : input.steps) {
    for (const auto* effects : {&s.on_start, &s.on_done}) {
      for (const Effect& e : *effects) {
        if (site.find_default_flag(e.flag) == nullptr &&
            std::find(flags.begin(), flags.end(), e.flag) == flags.end()) {
          flags.push_back(e.flag);
        }
      }
    }
  }
  const std::set<std::pair<std::size_t, std::size_t>> needed(original.report.orders.begin(),
                                                             original.report.orders.end());
  for (const std::string& flag : flags) {
    ActionSequence trial = result.sequence;
    if (!drop(trial, flag)) {
      result.kept.emplace_back(flag, "it is tested under 'or' or 'not'");
      continue;
    }
    const Verdict v = check(trial, site);
    std::string breaks;
    if (!v.report.ok()) {
      for (const Finding& f : v.report.findings) {
        if (f.error && breaks.empty()) breaks = std::string(to_string(f.kind)) + ": " + f.message;
      }
    } else {
      const std::set<std::pair<std::size_t, std::size_t>> kept(v.report.orders.begin(),
                                                               v.report.orders.end());
      for (const auto& order : needed) {
        if (!kept.count(order)) {
          breaks = describe(trial, order.first, order.second);
          break;
        }
      }
    }
    if (breaks.empty()) {
      result.sequence = std::move(trial);
      result.removed.push_back(flag);
    } else {
      result.kept.emplace_back(flag, breaks);
    }
  }
  result.diff = line_diff(print_action_sequence(input), print_action_sequence(result.sequence));
  return result;
}

}  // namespace tandem::planner
