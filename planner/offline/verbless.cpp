// A clause with no verb of its own: "two buckets into the truck", "then off to the
// dumping site", "then truck 2", "not at the temporary site". What it asks for follows
// from what it names and from the clause before it.

#include <algorithm>

#include "common/suggest.hpp"
#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

void EventBuilder::verbless(const Clause& c, const std::vector<std::string>& ids,
                            const Clause* before) {
  if (c.initial_pose) {
    pose();
    return;
  }
  if (c.negated && c.named_actions.size() == 1) {
    negated(c, c.named_actions.front(), ids);  // "skip the levelling", "no loading"
    return;
  }
  if (c.negated && c.named_actions.empty()) {
    // "dump them at the dumping site, not at the temporary site": the verb before, not
    // done there.
    if (before == nullptr || !before->action) {
      fail("'" + c.text + "': not what? say which work is not to be done");
      return;
    }
    negated(c, *before->action, ids.empty() ? last_ : ids);
    return;
  }
  const bool buckets = has_unit(c, Unit::kBuckets);
  const bool into = std::any_of(c.machines.begin(), c.machines.end(),
                                [](const MachineRef& m) { return m.destination; });
  if (buckets && into) {
    put(c, ids, true);  // "two buckets into the truck"
    return;
  }
  // "two trips to the dumping site, one bucket each", "three buckets to the dumping
  // site": soil counted to a place trucks drive to and the excavator does not release
  // at is carried there, by the trucks spoken of (or given to use).
  const bool counted = buckets || has_unit(c, Unit::kTrips);
  const bool named_place = std::any_of(c.places.begin(), c.places.end(), [](const PlaceRef& p) {
    return !p.name.empty() && !p.own_kind &&
           (p.prep == Prep::kTo || p.prep == Prep::kNone || p.prep == Prep::kAt);
  });
  // "5 buckets at the dumping site": there, where only trucks take soil
  const std::string to =
      counted && named_place && !c.back ? place(c, {Prep::kTo, Prep::kNone, Prep::kAt}, {}) : "";
  if (!to.empty() && trucks_drive_to(to) && !excavator_releases_at(to)) {
    const std::vector<std::string> trucks = only_trucks(!ids.empty()            ? ids
                                                        : !instruments_.empty() ? instruments_
                                                                                : last_);
    carry(c, trucks, std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
            return m.distributive;
          }));
    return;
  }
  if (buckets && !c.places.empty() && c.machines.empty()) {
    put(c, ids, false);  // "what I want is two buckets on the temporary site"
    return;
  }
  if (c.anaphor && !ids.empty() && !out_.events.empty()) {
    repeat_clause(c, ids, true);  // "then the same with dump truck 1"
    return;
  }
  std::string haul_to;  // a place named, not one of a machine's own ("its depot")
  for (const PlaceRef& p : c.places) {
    if (p.prep == Prep::kTo && !p.name.empty() && haul_to.empty()) haul_to = p.name;
  }
  if (!haul_to.empty() && !c.back && c.machines.empty() && c.counts.empty() &&
      out_.events.size() > sentence_begin_ && out_.events.back().kind == Kind::kCarry &&
      out_.events.back().dest.empty()) {
    // "use the trucks for two trips each, one bucket per trip, to the dumping site":
    // where the haul goes.
    out_.events.back().dest = haul_to;
    last_destination_ = haul_to;
    return;
  }
  if (!c.places.empty() || c.back) {
    // "then off to the dumping site", "and back to excavation point 1"
    move(c, ids.empty() ? last_ : ids, c.back);
    return;
  }
  // "both trucks take one bucket each, truck 2 first": an order among the machines of
  // the work before, not more work.
  if (c.goes_first && !ids.empty() && c.counts.empty() && !out_.events.empty()) {
    Event& last = out_.events.back();
    const bool among = std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
      return std::find(last.machines.begin(), last.machines.end(), id) != last.machines.end();
    });
    if (!among) {
      fail("'" + c.text + "': first of which? " + common::join(ids) +
           " does not do the work before");
      return;
    }
    std::stable_partition(last.machines.begin(), last.machines.end(), [&](const std::string& id) {
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    });
    return;
  }
  // "carrier 2 does the same, then carrier 3": the same again, for these machines.
  const bool same_before = before != nullptr && before->anaphor &&
                           (before->light_verb || before->action == Action::kRepeat);
  if (same_before && !ids.empty() && !out_.events.empty()) {
    repeat_clause(c, ids, true);
    return;
  }
  // "then truck 2", "and dump truck 2 once": the verb before, for these machines.
  if (before != nullptr && before->action && !ids.empty()) {
    Clause again = c;
    again.action = before->action;
    again.lemma = before->lemma;
    again.light_verb = false;
    // "carrier 1 takes two buckets there. Carrier 2 too.": the same work, counted alike
    if (again.counts.empty()) again.counts = before->counts;
    again.soil = again.soil || before->soil;
    for (MachineRef& m : again.machines) m.after_verb = true;
    clause(again, nullptr);
    return;
  }
  // Counts with no work they count are not dropped in silence.
  if (!c.counts.empty())
    fail("'" + c.text + "': a count with no work to count; say what is to be done that many times");
  // Nor are machines named with nothing to do.
  if (c.counts.empty() && !ids.empty() &&
      std::none_of(c.machines.begin(), c.machines.end(),
                   [](const MachineRef& m) { return m.pronoun || m.excluded; }))
    fail("'" + c.text + "': what is " + common::join(ids) + " to do? say it");
}

}  // namespace tandem::planner::offline::detail
