#include "planner/verify/mutants.hpp"

#include <algorithm>
#include <set>

#include "planner/sequence/action_sequence_printer.hpp"

namespace tandem::planner {
namespace {

// The conjuncts of a gate: the operands of a top-level `and`, else the gate itself.
std::vector<FlagExpr> conjuncts(const FlagExpr& gate) {
  if (gate.kind == FlagExpr::Kind::kAnd) return gate.operands;
  return {gate};
}

std::optional<FlagExpr> conjunction(std::vector<FlagExpr> parts) {
  if (parts.empty()) return std::nullopt;
  if (parts.size() == 1) return parts.front();
  FlagExpr e;
  e.kind = FlagExpr::Kind::kAnd;
  e.operands = std::move(parts);
  return e;
}

std::string effect_text(const Effect& e) { return e.flag + "=" + common::to_string(e.value); }

std::string step_name(const Step& s) { return "step " + std::to_string(s.number); }

}  // namespace

std::vector<Mutant> mutants_of(const ActionSequence& sequence) {
  std::vector<Mutant> out;
  const std::vector<Step>& steps = sequence.steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!steps[i].depends_on) continue;
    const std::vector<FlagExpr> parts = conjuncts(*steps[i].depends_on);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      Mutant m{step_name(steps[i]) + ": drop the gate conjunct " + print_expr(parts[k]), sequence};
      std::vector<FlagExpr> rest = parts;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
      m.sequence.steps[i].depends_on = conjunction(std::move(rest));
      out.push_back(std::move(m));
    }
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    for (const bool start : {true, false}) {
      const std::vector<Effect>& list = start ? steps[i].on_start : steps[i].on_done;
      const char* where = start ? "on_start" : "on_done";
      const char* other = start ? "on_done" : "on_start";
      for (std::size_t k = 0; k < list.size(); ++k) {
        Mutant drop{step_name(steps[i]) + ": drop " + where + " " + effect_text(list[k]), sequence};
        std::vector<Effect>& d =
            start ? drop.sequence.steps[i].on_start : drop.sequence.steps[i].on_done;
        d.erase(d.begin() + static_cast<std::ptrdiff_t>(k));
        out.push_back(std::move(drop));
        Mutant moved{
            step_name(steps[i]) + ": " + effect_text(list[k]) + " " + where + " -> " + other,
            sequence};
        Step& s = moved.sequence.steps[i];
        std::vector<Effect>& from = start ? s.on_start : s.on_done;
        std::vector<Effect>& to = start ? s.on_done : s.on_start;
        to.push_back(from[k]);
        from.erase(from.begin() + static_cast<std::ptrdiff_t>(k));
        out.push_back(std::move(moved));
      }
    }
  }
  // Adjacent steps of one machine: the machine's k-th and (k+1)-th, wherever they are.
  for (std::size_t i = 0; i < steps.size(); ++i) {
    for (std::size_t j = i + 1; j < steps.size(); ++j) {
      if (steps[j].machine() != steps[i].machine()) continue;
      Mutant m{"swap steps " + std::to_string(steps[i].number) + " and " +
                   std::to_string(steps[j].number) + " of " + steps[i].machine(),
               sequence};
      std::swap(m.sequence.steps[i], m.sequence.steps[j]);
      std::swap(m.sequence.steps[i].number, m.sequence.steps[j].number);
      out.push_back(std::move(m));
      break;
    }
  }
  std::set<std::string> flags;
  for (const Step& s : steps) {
    if (s.depends_on) collect_flags(*s.depends_on, flags);
    for (const auto* list : {&s.on_start, &s.on_done}) {
      for (const Effect& e : *list) flags.insert(e.flag);
    }
  }
  for (const std::string& flag : flags) {
    Mutant m{"remove the flag " + flag, sequence};
    bool changed = false;
    for (Step& s : m.sequence.steps) {
      if (s.depends_on) {
        std::optional<FlagExpr> rest = without_flag(*s.depends_on, flag);
        changed = changed || !(rest == s.depends_on);
        s.depends_on = std::move(rest);
      }
      for (auto* list : {&s.on_start, &s.on_done}) {
        const auto end = std::remove_if(list->begin(), list->end(),
                                        [&](const Effect& e) { return e.flag == flag; });
        changed = changed || end != list->end();
        list->erase(end, list->end());
      }
    }
    m.sequence.flags.erase(std::remove_if(m.sequence.flags.begin(), m.sequence.flags.end(),
                                          [&](const FlagDescription& d) { return d.flag == flag; }),
                           m.sequence.flags.end());
    if (changed) out.push_back(std::move(m));
  }
  return out;
}

}  // namespace tandem::planner
