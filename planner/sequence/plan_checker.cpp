#include "planner/sequence/plan_checker.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "common/suggest.hpp"
#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/sequence/skills.hpp"

namespace tandem::planner {
namespace {

using common::Diagnostic;
using common::Severity;
using site::MachineType;

class Checker {
 public:
  Checker(const ActionSequence& sequence, const site::Site& site, const std::string& file)
      : sequence_(sequence), site_(site), file_(file) {}

  PlanCheck run() {
    check_numbering();
    for (const Step& step : sequence_.steps) check_step(step);
    PlanCheck out;
    out.explicit_sequence = sequence_;
    infer_missing_effects(out);
    check_flags(out.explicit_sequence);
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       return std::tie(a.line, a.column) < std::tie(b.line, b.column);
                     });
    out.diagnostics = std::move(diagnostics_);
    return out;
  }

 private:
  void report(Severity severity, SourceLocation at, std::string message) {
    diagnostics_.push_back({severity, file_, at.line, at.column, "", std::move(message)});
  }
  void error(SourceLocation at, std::string message) {
    report(Severity::kError, at, std::move(message));
  }
  void warning(SourceLocation at, std::string message) {
    report(Severity::kWarning, at, std::move(message));
  }

  static std::string suggestion(std::string_view word, const std::vector<std::string>& names) {
    const std::string close = common::closest_name(word, names);
    return close.empty() ? "" : "; did you mean '" + close + "'?";
  }

  std::vector<std::string> machine_ids() const {
    std::vector<std::string> out;
    for (const site::Machine& m : site_.machines) out.push_back(m.id);
    return out;
  }
  std::vector<std::string> place_names() const {
    std::vector<std::string> out;
    for (const site::Place& p : site_.places) out.push_back(p.name);
    return out;
  }

  void check_numbering() {
    int expected = 1;
    for (const Step& step : sequence_.steps) {
      if (step.number != expected) {
        error(step.location, "step numbers must count 1, 2, 3, ... without gaps: expected " +
                                 std::to_string(expected) + ", found " +
                                 std::to_string(step.number));
      }
      expected = step.number + 1;
    }
  }

  void check_step(const Step& step) {
    if (!is_skill_name(step.skill)) {
      std::vector<std::string> names;
      for (const SkillSpec& s : skill_table()) {
        if (std::find(names.begin(), names.end(), s.name) == names.end())
          names.emplace_back(s.name);
      }
      error(step.skill_location, "unknown skill '" + step.skill + "' (skills: " +
                                     common::join(names) + ")" + suggestion(step.skill, names));
      return;
    }
    if (step.arguments.empty()) {
      error(step.skill_location, step.skill + " needs the machine as its first argument");
      return;
    }
    const Argument& machine_arg = step.arguments.front();
    const site::Machine* machine = site_.find_machine(machine_arg.value);
    if (machine == nullptr) {
      std::string hint = suggestion(machine_arg.value, machine_ids());
      if (site_.find_place(machine_arg.value) != nullptr) {
        hint = "; '" + machine_arg.value + "' is a place, and the first argument is the machine";
      }
      error(machine_arg.location, "unknown machine '" + machine_arg.value +
                                      "' (machines on this site: " + common::join(machine_ids()) +
                                      ")" + hint);
      return;
    }
    const SkillSpec* spec = find_skill(step.skill, machine->type);
    if (spec == nullptr) {
      std::vector<std::string> own;
      for (const SkillSpec& s : skill_table()) {
        if (s.machine_type == machine->type) own.push_back(s.signature());
      }
      error(step.skill_location,
            machine->id + " is a " + std::string(site::to_string(machine->type)) +
                " and has no skill " + step.skill + "; its skills are " + common::join(own));
      return;
    }
    check_arguments(step, *spec);
  }

  void check_arguments(const Step& step, const SkillSpec& spec) {
    const std::size_t expected = spec.parameters.size();
    if (step.arguments.size() != expected) {
      error(step.skill_location, spec.signature() + " takes " + std::to_string(expected) +
                                     " argument" + (expected == 1 ? "" : "s") + ", found " +
                                     std::to_string(step.arguments.size()));
      return;
    }
    for (std::size_t i = 0; i < expected; ++i) {
      const Argument& arg = step.arguments[i];
      const SkillParameter& param = spec.parameters[i];
      if (!arg.keyword.empty() && arg.keyword != param.name) {
        error(arg.location, "argument " + std::to_string(i + 1) + " of " + spec.signature() +
                                " is " + std::string(param.name) + ", not " + arg.keyword);
        continue;
      }
      if (i == 0) continue;  // the machine, checked already
      check_argument(arg, param, spec);
    }
  }

  void check_argument(const Argument& arg, const SkillParameter& param, const SkillSpec& spec) {
    const site::Machine* as_machine = site_.find_machine(arg.value);
    const site::Place* place = site_.find_place(arg.value);
    const std::string what = std::string(param.name) + " of " + std::string(spec.name);
    if (as_machine != nullptr) {
      if (param.kind == ArgumentKind::kPlaceOrTruck &&
          as_machine->type == MachineType::kDumpTruck) {
        return;
      }
      error(arg.location,
            what + " must be a place" +
                std::string(param.kind == ArgumentKind::kPlaceOrTruck ? " or a dump truck" : "") +
                "; '" + arg.value + "' is a " + std::string(site::to_string(as_machine->type)));
      return;
    }
    if (place == nullptr) {
      std::string hint = suggestion(arg.value, place_names());
      if (const site::Place* by_word = site_.find_place_by_word(arg.value)) {
        hint = "; '" + arg.value + "' is another name for '" + by_word->name + "'";
      }
      error(arg.location, "unknown place '" + arg.value + "' for " + what +
                              " (places on this site: " + common::join(place_names()) + ")" + hint);
      return;
    }
    if (!param.usual_kinds.empty() && std::find(param.usual_kinds.begin(), param.usual_kinds.end(),
                                                place->kind) == param.usual_kinds.end()) {
      warning(arg.location, "unusual " + what + ": '" + place->name + "' is a " +
                                std::string(site::to_string(place->kind)));
    }
  }

  // Flags that some step reads but no step writes get effects from their meaning.
  void infer_missing_effects(PlanCheck& out) {
    const std::set<std::string> written = written_flags(sequence_);
    std::map<std::string, SourceLocation> first_read;
    for (const Step& step : sequence_.steps) {
      if (!step.depends_on) continue;
      std::set<std::string> reads;
      collect_flags(*step.depends_on, reads);
      for (const std::string& f : reads) first_read.emplace(f, step.depends_on->location);
    }
    for (const auto& [flag, at] : first_read) {
      if (written.count(flag) || site_.find_default_flag(flag) != nullptr) continue;
      const FlagDescription* d = sequence_.find_description(flag);
      std::string why_not;
      const auto meaning = read_flag_meaning(flag, d ? d->text : "", site_, why_not);
      if (!meaning) {
        error(at, flag + " is read but no step sets it, and its meaning cannot be inferred: " +
                      why_not + "; add `on_done " + flag + "=true` to the step that makes it true");
        reported_unset_.insert(flag);
        continue;
      }
      std::vector<InferredEffect> effects =
          infer_effects(out.explicit_sequence, site_, flag, *meaning);
      const bool sets_true = std::any_of(
          effects.begin(), effects.end(),
          [](const InferredEffect& e) { return e.effect.value == common::FlagValue{true}; });
      if (!sets_true) {
        error(at, flag + " reads as '" + meaning->phrase() +
                      "', but no step makes that true, so the step waiting on it never runs");
        reported_unset_.insert(flag);
        continue;
      }
      for (InferredEffect& e : effects) {
        Step& step = out.explicit_sequence.steps[e.step_index];
        warning(step.location, "inferred " + std::string(e.on_start ? "on_start " : "on_done ") +
                                   flag + "=" + print_value(e.effect.value) + ": " + flag +
                                   " reads as '" + meaning->phrase() + "'" +
                                   (d ? "" : " (from its name; it has no description)"));
        (e.on_start ? step.on_start : step.on_done).push_back(e.effect);
        out.inferred.push_back(std::move(e));
      }
    }
  }

  void check_flags(const ActionSequence& seq) {
    const std::set<std::string> written = written_flags(seq);
    std::set<std::string> read;
    std::map<std::string, SourceLocation> first_use;
    for (const Step& step : seq.steps) {
      const std::string& writer = step.machine();
      for (const auto* effects : {&step.on_start, &step.on_done}) {
        for (const Effect& e : *effects) {
          first_use.emplace(e.flag, e.location);
          if (site_.find_machine(writer) == nullptr) continue;  // reported already
          if (auto refusal = site_.default_flag_refusal(writer, e.flag, e.value)) {
            error(e.location, "step " + std::to_string(step.number) + " may not set " + e.flag +
                                  ": " + *refusal);
          }
        }
      }
      if (!step.depends_on) continue;
      std::set<std::string> reads;
      collect_flags(*step.depends_on, reads);
      for (const std::string& f : reads) {
        read.insert(f);
        first_use.emplace(f, step.depends_on->location);
        if (!written.count(f) && site_.find_default_flag(f) == nullptr &&
            !reported_unset_.count(f)) {
          error(step.depends_on->location, "step " + std::to_string(step.number) + " waits on " +
                                               f + ", which no step and no default flag sets" +
                                               suggestion(f, known_flags(seq)));
        }
      }
    }
    for (const auto& [flag, at] : first_use) {
      if (site_.find_default_flag(flag) != nullptr) continue;
      if (sequence_.find_description(flag) == nullptr) {
        warning(at, "generated flag " + flag + " has no description after the steps");
      }
      if (written.count(flag) && !read.count(flag)) {
        warning(at, flag + " is set but no step waits on it");
      }
    }
    std::set<std::string> described;
    for (const FlagDescription& d : sequence_.flags) {
      if (!described.insert(d.flag).second) {
        warning(d.location, d.flag + " is described twice");
      } else if (site_.find_default_flag(d.flag) != nullptr) {
        warning(d.location, d.flag +
                                " is a default flag; its meaning comes from the site's "
                                "sensing rule, not from this description");
      } else if (!first_use.count(d.flag)) {
        warning(d.location, d.flag + " is described but no step uses it");
      }
    }
  }

  static std::set<std::string> written_flags(const ActionSequence& seq) {
    std::set<std::string> out;
    for (const Step& s : seq.steps) {
      for (const Effect& e : s.on_start) out.insert(e.flag);
      for (const Effect& e : s.on_done) out.insert(e.flag);
    }
    return out;
  }

  std::vector<std::string> known_flags(const ActionSequence& seq) const {
    std::set<std::string> all = written_flags(seq);
    for (const site::DefaultFlag& f : site_.default_flags) all.insert(f.name);
    return {all.begin(), all.end()};
  }

  const ActionSequence& sequence_;
  const site::Site& site_;
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
  std::set<std::string> reported_unset_;  // read-but-unset flags reported by inference
};

}  // namespace

PlanCheck check_plan(const ActionSequence& sequence, const site::Site& site,
                     const std::string& file) {
  return Checker(sequence, site, file).run();
}

}  // namespace tandem::planner
