#include "planner/offline/offline_planner.hpp"

#include <algorithm>

#include "planner/offline/interpreter.hpp"
#include "planner/offline/reading.hpp"
#include "planner/sequence/plan_checker.hpp"
#include "planner/sync/restate.hpp"

namespace tandem::planner {
namespace {

common::Diagnostic error(std::string message) {
  return {common::Severity::kError, "instruction", 0, 0, "", std::move(message)};
}

// "could not place the words 'teleport', 'mars' (no verb, machine, place or count of
// the site means them)"; a word with its own reason or a suggestion says it apart.
std::string unplaced_message(const std::vector<offline::Unplaced>& words) {
  if (words.size() == 1) {
    const offline::Unplaced& u = words.front();
    const bool several = u.word.find(' ') != std::string::npos;
    return std::string(several ? "could not place the words '" : "could not place the word '") +
           u.word + "' (" + u.reason +
           (u.suggestion.empty() ? "" : "; did you mean '" + u.suggestion + "'?") + ")";
  }
  std::string quoted;
  std::string reasons;
  for (const offline::Unplaced& u : words) {
    quoted += (quoted.empty() ? "'" : ", '") + u.word + "'";
    if (u.reason != words.front().reason || !u.suggestion.empty()) {
      reasons += (reasons.empty() ? "" : "; ") + ("'" + u.word + "': " + u.reason);
      if (!u.suggestion.empty()) reasons += ", did you mean '" + u.suggestion + "'?";
    }
  }
  const bool shared = std::all_of(words.begin(), words.end(), [&](const offline::Unplaced& u) {
    return u.reason == words.front().reason;
  });
  if (words.size() > 1 && shared && reasons.empty()) {
    reasons = words.front().reason;
  } else if (words.size() > 1 && shared) {
    reasons = words.front().reason + "; " + reasons;
  }
  return "could not place the words " + quoted + " (" + reasons + ")";
}

// The first count of zero ("0 trips", "0 loads per trip"): no work to plan.
std::string zero_count(const offline::Reading& reading) {
  for (const offline::Clause& c : reading.clauses) {
    for (const offline::Count& n : c.counts) {
      if (n.n < 1) return n.words;
    }
  }
  return "";
}

// The first clause that asks for soil to be dug, put or carried (a verb of soil work,
// or buckets counted), not negated; null when none does.
const offline::Clause* soil_work_asked(const offline::Reading& reading) {
  using offline::Action;
  for (const offline::Clause& c : reading.clauses) {
    if (c.negated) continue;
    const bool verb = c.action && (*c.action == Action::kDig || *c.action == Action::kPut ||
                                   *c.action == Action::kCarry);
    const bool buckets = std::any_of(c.counts.begin(), c.counts.end(), [](const offline::Count& n) {
      return n.unit == offline::Unit::kBuckets;
    });
    if (verb || buckets) return &c;
  }
  return nullptr;
}

}  // namespace

OfflinePlan plan_offline(std::string_view instruction, const site::Site& site) {
  OfflinePlan out;
  const offline::Reading reading = offline::read_clauses(instruction, site);
  if (!reading.unplaced.empty()) {
    out.diagnostics.push_back(error(unplaced_message(reading.unplaced)));
    return out;
  }
  if (const std::string zero = zero_count(reading); !zero.empty()) {
    out.diagnostics.push_back(
        error("the instruction asks for " + zero + ": a count must be at least one"));
    return out;
  }
  offline::Interpretation meaning = offline::interpret(reading, site);
  if (!meaning.error.empty()) {
    out.diagnostics.push_back(error(meaning.error));
    return out;
  }
  if (meaning.task.steps.empty()) {
    out.diagnostics.push_back(error("found no action to plan in the instruction"));
    return out;
  }
  CoordinatedPlan plan = coordinate(meaning.task, site);
  if (!plan.sequence) {
    out.diagnostics.push_back(error(plan.error));
    return out;
  }
  // A plan that fails its own check is not returned: the check says why.
  const PlanCheck check = check_plan(*plan.sequence, site);
  for (const common::Diagnostic& d : check.diagnostics) {
    if (d.severity != common::Severity::kError) continue;
    out.diagnostics.push_back(error("the site cannot do what the instruction asks: " + d.message));
    return out;
  }
  Restatement said = restate(meaning.task, *plan.sequence, site);
  // Soil work asked for and none understood: refused, never planned as drives alone.
  const offline::Clause* asks = soil_work_asked(reading);
  const bool does_soil =
      !said.work.dug.empty() || !said.work.dumps.empty() || !said.work.delivered.empty();
  if (asks != nullptr && !does_soil) {
    out.diagnostics.push_back(error("'" + asks->text +
                                    "' asks for soil to be moved, but nothing was understood "
                                    "to dig, carry or dump it"));
    return out;
  }
  for (const offline::StayConstraint& stay : meaning.stays) {
    const std::string& ends = said.work.ends[stay.machine];
    if (ends != stay.place) {
      out.diagnostics.push_back(error("'" + stay.words + "': " + stay.machine + " must stay at " +
                                      stay.place + ", but the rest of the work takes it to " +
                                      ends));
      return out;
    }
  }
  out.restatement = std::move(said.lines);
  out.stated_work = std::move(said.work);
  for (const std::string& n : meaning.notes) out.restatement.push_back("note: " + n);
  out.sequence = std::move(plan.sequence);
  return out;
}

}  // namespace tandem::planner
