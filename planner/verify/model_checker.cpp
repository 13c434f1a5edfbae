#include "planner/verify/model_checker.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

#include "planner/sequence/action_sequence_printer.hpp"
#include "planner/verify/abstract_site.hpp"

namespace tandem::planner {
namespace {

using internal::AbstractSite;
using internal::Event;
using internal::EventKind;
using internal::MachineState;
using internal::State;
using internal::Violation;

Finding::Kind kind_of(const Violation& v) {
  return v.work ? Finding::Kind::kWork : Finding::Kind::kSafety;
}

// Breadth-first search over the abstract site's states, so that every finding comes
// with the shortest interleaving that reaches it.
class Checker {
 public:
  Checker(const PlanModel& model, const site::Site& site, const VerifyOptions& options)
      : model_(model),
        abstract_(model, site, options.max_loads, options.explore_failures),
        options_(options),
        machine_ids_(abstract_.machine_ids()),
        flag_names_(abstract_.flag_names()),
        steps_of_(abstract_.steps_of()),
        readers_(abstract_.readers()),
        writers_(abstract_.writers()) {}

  VerifyReport run();

 private:
  // Gates of running steps that machine event `e` (from state i, s, into n) falsifies
  // once sensing has caught up: its own step's is a race; another machine's halts that
  // machine mid-motion under 4.x (an error) or holds back its end under 3.8.
  void check_gates(std::size_t i, const State& s, const Event& e, const State& n,
                   const ModelStep& step);
  // The model without `flag` verifies and keeps this one's cross-machine orders.
  bool removable(const std::string& flag) const;
  std::vector<std::string> trace(std::size_t state) const;
  // `lines` makes the counter-example, only for a finding not reported before: a
  // trace costs a walk to the initial state, and a finding recurs in many states.
  using Lines = std::function<std::vector<std::string>()>;
  void report(Finding::Kind kind, bool error, const std::string& message, const Lines& lines,
              int step = 0, const std::string& flag = "");
  // The trace to state `i` and then event `e` into `next`.
  std::vector<std::string> trace_through(std::size_t i, const Event& e, const State& next) const {
    std::vector<std::string> lines = trace(i);
    lines.push_back(std::to_string(lines.size() + 1) + ". " +
                    abstract_.describe(states_[i], next, e));
    return lines;
  }

  const PlanModel& model_;
  const AbstractSite abstract_;
  VerifyOptions options_;
  const std::vector<std::string>& machine_ids_;
  const std::vector<std::string>& flag_names_;
  const std::vector<std::vector<std::size_t>>& steps_of_;
  const std::map<std::string, std::set<std::string>>& readers_;
  const std::map<std::string, std::set<std::string>>& writers_;
  std::vector<State> states_;
  std::vector<std::pair<std::size_t, Event>> parent_;
  std::set<std::string> reported_;
  VerifyReport report_;
};

std::vector<std::string> Checker::trace(std::size_t state) const {
  std::vector<std::string> lines;
  while (state != 0) {
    const auto& [p, e] = parent_[state];
    lines.push_back(abstract_.describe(states_[p], states_[state], e));
    state = p;
  }
  std::reverse(lines.begin(), lines.end());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i] = std::to_string(i + 1) + ". " + lines[i];
  return lines;
}

void Checker::report(Finding::Kind kind, bool error, const std::string& message, const Lines& lines,
                     int step, const std::string& flag) {
  if (!reported_.insert(std::string(to_string(kind)) + message).second) return;
  report_.findings.push_back(
      {kind, error, message, step, flag, lines ? lines() : std::vector<std::string>{}});
}

void Checker::check_gates(std::size_t i, const State& s, const Event& e, const State& n,
                          const ModelStep& step) {
  const std::size_t m = static_cast<std::size_t>(e.index);
  const bool still_running =
      e.kind != EventKind::kEnd && e.kind != EventKind::kHalt && e.kind != EventKind::kFail;
  if (still_running && step.gate && step.reactive_gate && abstract_.gate_holds_settled(s, step) &&
      !abstract_.gate_holds_settled(n, step)) {
    report(
        Finding::Kind::kRace, true,
        "step " + std::to_string(step.number) + " " + step.label + " (" + machine_ids_[m] +
            ") falsifies its own gate " + print_expr(*step.gate) +
            " while it runs: only timing decides whether it completes",
        [&] { return trace_through(i, e, n); }, step.number);
  }
  for (std::size_t o = 0; o < s.machines.size(); ++o) {
    const ModelStep* other = abstract_.current(s, o);
    if (o == m || other == nullptr || s.machines[o].phase == 0 || !other->gate ||
        !other->reactive_gate)
      continue;
    if (!abstract_.gate_holds_settled(s, *other) || abstract_.gate_holds_settled(n, *other))
      continue;
    // Under 4.x the other machine is stopped where it is, mid-motion.
    const bool halts =
        other->semantics == GateSemantics::kHalt && other->skill != ModelSkill::kOther;
    report(
        Finding::Kind::kInterference, halts,
        "step " + std::to_string(step.number) + " of " + machine_ids_[m] + " falsifies the gate " +
            print_expr(*other->gate) + " of running step " + std::to_string(other->number) + " " +
            other->label + " (" + machine_ids_[o] + ")" +
            (halts ? ", which halts " + machine_ids_[o] + " mid-motion" : ""),
        [&] { return trace_through(i, e, n); }, other->number);
  }
}

VerifyReport Checker::run() {
  states_.push_back(abstract_.initial_state());
  parent_.push_back({0, Event{}});
  std::unordered_map<std::string, std::size_t> seen{{states_[0].key(), 0}};
  std::vector<bool> started(model_.steps.size(), false);
  const std::size_t nf = flag_names_.size();
  std::vector<std::vector<char>> equal(nf, std::vector<char>(nf, 1));
  // ordered[a][b]: step a has acted whenever step b has started (other machines only).
  const std::size_t ns = model_.steps.size();
  std::vector<std::vector<char>> ordered(ns, std::vector<char>(ns, 1));
  std::vector<std::size_t> position(ns), owner(ns);
  for (std::size_t m = 0; m < steps_of_.size(); ++m) {
    for (std::size_t k = 0; k < steps_of_[m].size(); ++k) {
      position[steps_of_[m][k]] = k;
      owner[steps_of_[m][k]] = m;
    }
  }
  {
    std::vector<Violation> found;
    abstract_.check_state(states_[0], found);
    for (const Violation& v : found) report(kind_of(v), true, v.message, {});
  }
  // A machine writing a sensing flag (a reset the site's default_flag_resets allows):
  // sensing writes it too, so what the trees read depends on which came last. The
  // exploration below has both orders; this says why.
  const auto races_sensing = [&](const Effect& e, const std::string& who, int step) {
    const site::DefaultFlag* d = abstract_.site().find_default_flag(e.flag);
    if (d == nullptr || !d->rule) return;
    report(Finding::Kind::kRace, false,
           who + " writes " + e.flag + "=" + common::to_string(e.value) + ", which " + d->owner +
               " also writes from what it sees: a tree reading it may see either, whichever "
               "came last",
           {}, step, e.flag);
  };
  for (const Effect& e : model_.initial_writes) races_sensing(e, "a tree at its start", 0);
  for (const ModelStep& st : model_.steps) {
    for (const auto* effects : {&st.on_start, &st.on_done}) {
      for (const Effect& e : *effects)
        races_sensing(e, "step " + std::to_string(st.number) + " (" + st.machine + ")", st.number);
    }
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (states_.size() > options_.max_states) {
      report_.complete = false;
      break;
    }
    const State s = states_[i];  // a copy: states_ grows below
    for (std::size_t b = 0; b < ns; ++b) {
      const MachineState& mb = s.machines[owner[b]];
      const bool b_started = mb.pc > static_cast<int>(position[b]) ||
                             (mb.pc == static_cast<int>(position[b]) && mb.phase >= 1);
      if (!b_started) continue;
      for (std::size_t a = 0; a < ns; ++a) {
        if (!ordered[a][b] || owner[a] == owner[b]) continue;
        const MachineState& ma = s.machines[owner[a]];
        const bool a_acted = ma.pc > static_cast<int>(position[a]) ||
                             (ma.pc == static_cast<int>(position[a]) && ma.phase == 2);
        if (!a_acted) ordered[a][b] = 0;
      }
    }
    // Flags are compared where no step is between its effect and its end: a flag a
    // step writes on_done lags the site by that one transition, which is no difference
    // in what it stands for.
    const bool stable = std::none_of(s.machines.begin(), s.machines.end(),
                                     [](const MachineState& m) { return m.phase == 2; });
    for (std::size_t f = 0; f < nf && stable; ++f) {
      const common::FlagValue vf = abstract_.value(s, f);
      for (std::size_t g = 0; g < nf; ++g) {
        if (equal[f][g] && !(vf == abstract_.value(s, g))) equal[f][g] = 0;
      }
    }
    const std::vector<Event> events = abstract_.enabled(s);
    // After a command failed the plan is over: the others waiting is expected.
    bool unfinished = false, failed = false;
    for (std::size_t m = 0; m < s.machines.size(); ++m) {
      unfinished = unfinished || abstract_.current(s, m) != nullptr;
      failed = failed || s.machines[m].failed;
    }
    if (abstract_.finished(s)) {
      const WorkSummary w = abstract_.work_of(s);
      if (!report_.work) {
        report_.work = w;
      } else if (!(w == *report_.work)) {
        report(Finding::Kind::kWork, true,
               "the work depends on timing: one interleaving ends with " + report_.work->text() +
                   ", this one with " + w.text(),
               [&] { return trace(i); });
      }
    }
    for (const Event& e : events) {
      std::vector<Violation> found;
      const State n = abstract_.apply(s, e, found);
      ++report_.transitions;
      const std::size_t m = static_cast<std::size_t>(e.index);
      const ModelStep* step = e.kind == EventKind::kSense ? nullptr : abstract_.current(s, m);
      if (e.kind == EventKind::kStart)
        started[steps_of_[m][static_cast<std::size_t>(s.machines[m].pc)]] = true;
      for (const Violation& v : found)
        report(
            kind_of(v), true, v.message, [&] { return trace_through(i, e, n); },
            step ? step->number : 0);
      if (step != nullptr) check_gates(i, s, e, n, *step);
      auto [it, fresh] = seen.emplace(n.key(), states_.size());
      if (fresh) {
        states_.push_back(n);
        parent_.push_back({i, e});
      }
    }
    if (events.empty() && unfinished && !failed)
      report(Finding::Kind::kDeadlock, true, "deadlock: " + abstract_.waiting(s),
             [&] { return trace(i); });
  }
  report_.states = states_.size();
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < ns; ++b) {
      if (owner[a] != owner[b] && ordered[a][b]) report_.orders.emplace_back(a, b);
    }
  }
  for (std::size_t k = 0; k < model_.steps.size(); ++k) {
    if (!started[k] && report_.complete) {
      report(Finding::Kind::kNeverRuns, false,
             "step " + std::to_string(model_.steps[k].number) + " " + model_.steps[k].label +
                 " can never start",
             {}, model_.steps[k].number);
    }
  }
  std::vector<std::pair<std::string, std::string>> candidates;  // flag, why
  for (std::size_t f = 0; f < nf; ++f) {
    const std::string& name = flag_names_[f];
    if (abstract_.site().find_default_flag(name) != nullptr) continue;
    const bool read = readers_.count(name) > 0, written = writers_.count(name) > 0;
    if (read && !written)
      report(Finding::Kind::kFlagNeverSet, true, name + " is read but no step sets it", {}, 0,
             name);
    if (written && !read)
      report(Finding::Kind::kFlagNeverRead, false, name + " is set but no step reads it", {}, 0,
             name);
    if (!read || !written) continue;
    std::string why;
    const std::set<std::string>& by = readers_.at(name);
    if (by.size() == 1 && writers_.at(name) == by) {
      why = name + " only orders steps of " + *by.begin() +
            " with each other, which run in order anyway";
    } else {
      for (std::size_t g = 0; g < nf && why.empty(); ++g) {
        const bool other_kept =
            abstract_.site().find_default_flag(flag_names_[g]) != nullptr || g < f;
        if (g != f && other_kept && equal[f][g] &&
            (readers_.count(flag_names_[g]) ||
             abstract_.site().find_default_flag(flag_names_[g]))) {
          why = name + " stands for the same state as " + flag_names_[g] +
                " (equal in every reachable state)";
        }
      }
    }
    if (!why.empty()) candidates.emplace_back(name, why);
  }
  if (options_.expected_work && report_.complete) {
    if (!report_.work) {
      if (report_.ok())
        report(Finding::Kind::kWork, true, "no interleaving finishes, so none does the work", {});
    } else if (auto diff = work_differences(*options_.expected_work, *report_.work);
               !diff.empty()) {
      std::string text;
      for (const std::string& d : diff) text += (text.empty() ? "" : "; ") + d;
      const WorkSummary& expected = *options_.expected_work;
      const WorkSummary& done = *report_.work;
      report(Finding::Kind::kWork, true, "the plan does other work than expected: " + text, [&] {
        return std::vector<std::string>{"expected: " + expected.text(), "the plan: " + done.text()};
      });
    }
  }
  if (!report_.complete) {
    report_.findings.push_back({Finding::Kind::kNeverRuns,
                                true,
                                "search stopped at " + std::to_string(options_.max_states) +
                                    " states: the plan is too large to verify completely",
                                0,
                                "",
                                {}});
  }
  // Redundant means removable: without the flag the model still verifies and keeps
  // every cross-machine order it had. A plan with errors has no redundant flags.
  for (const auto& [name, why] : candidates) {
    if (!report_.ok() || !removable(name)) continue;
    report_.redundant_flags.push_back(name);
    report(Finding::Kind::kRedundantFlag, false, "redundant flag: " + why, {}, 0, name);
  }
  return report_;
}

bool Checker::removable(const std::string& flag) const {
  if (!options_.confirm_redundant) return true;
  const std::optional<PlanModel> trial = model_without_flag(model_, flag);
  if (!trial) return false;
  VerifyOptions o = options_;
  o.confirm_redundant = false;
  o.expected_work = report_.work;
  const VerifyReport without = verify_model(*trial, abstract_.site(), o);
  if (!without.ok()) return false;
  const std::set<std::pair<std::size_t, std::size_t>> kept(without.orders.begin(),
                                                           without.orders.end());
  return std::all_of(report_.orders.begin(), report_.orders.end(),
                     [&](const auto& order) { return kept.count(order) > 0; });
}

}  // namespace

std::string_view to_string(Finding::Kind kind) {
  switch (kind) {
    case Finding::Kind::kDeadlock:
      return "deadlock";
    case Finding::Kind::kSafety:
      return "safety";
    case Finding::Kind::kRace:
      return "race";
    case Finding::Kind::kInterference:
      return "interference";
    case Finding::Kind::kNeverRuns:
      return "never_runs";
    case Finding::Kind::kFlagNeverSet:
      return "flag_never_set";
    case Finding::Kind::kFlagNeverRead:
      return "flag_never_read";
    case Finding::Kind::kRedundantFlag:
      return "redundant_flag";
    case Finding::Kind::kWork:
      return "work";
  }
  return "?";
}

bool VerifyReport::ok() const {
  return std::none_of(findings.begin(), findings.end(), [](const Finding& f) { return f.error; });
}

VerifyReport verify_model(const PlanModel& model, const site::Site& site,
                          const VerifyOptions& options) {
  return Checker(model, site, options).run();
}

}  // namespace tandem::planner
