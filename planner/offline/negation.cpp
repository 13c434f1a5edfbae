// Negation: a negated clause becomes a constraint the task must keep ("do not dump",
// "don't use the temporary site", "never put soil there", "do not dump them anywhere
// else"), never work of its own.

#include <algorithm>

#include "planner/offline/event_builder.hpp"
#include "planner/sync/task.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

void EventBuilder::negated(const Clause& c, Action action, const std::vector<std::string>& ids) {
  Event e;
  e.kind = Kind::kForbid;
  e.machines = ids;
  e.text = c.text;
  if (c.at_most) {
    // "do not dig more than once": a bound the work is held to, on buckets dug.
    if (action != Action::kDig && action != Action::kPut) {
      fail("'" + c.text + "': tandem holds only the buckets dug to a bound; say how many " +
           "times instead");
      return;
    }
    e.forbidden = Kind::kDig;
    e.at_most = c.at_most;
    out_.events.push_back(std::move(e));
    return;
  }
  switch (action) {
    case Action::kDig:
      e.forbidden = c.machines.empty() ? Kind::kDig : Kind::kPut;
      // "don't dig at excavation point 2", "do not dig the mound": there only.
      if (e.forbidden == Kind::kDig) e.dest = place(c, {Prep::kAt, Prep::kFrom, Prep::kNone}, ids);
      break;
    case Action::kPut:
    case Action::kReceive:
      e.forbidden = Kind::kPut;
      e.machines = only_trucks(ids);  // "don't put anything in the truck": that truck
      e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kInto, Prep::kNone}, ids);
      break;
    case Action::kDump: {
      // "don't dump the second one", "do not dump one of them": a bed tips all it holds,
      // so some of its buckets cannot be kept back.
      const bool part =
          !c.counts.empty() || std::any_of(c.machines.begin(), c.machines.end(),
                                           [](const MachineRef& m) { return m.words == "one"; });
      if (part) {
        fail("'" + c.text +
             "': a truck tips all its bed holds; say how many buckets it carries "
             "instead");
        return;
      }
    }
      e.forbidden = Kind::kDump;
      // "must not dump at the temporary site": there only; "don't dump it": anywhere.
      e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kInto, Prep::kNone}, ids);
      break;
    case Action::kLevel:
      e.forbidden = Kind::kLevel;
      break;
    case Action::kGather:
      e.forbidden = Kind::kGather;
      break;
    case Action::kUse: {
      // "don't use the temporary site": no machine takes soil or goes there; "don't use
      // the truck": that truck does nothing.
      const std::string at = place(c, {Prep::kNone, Prep::kAt, Prep::kTo}, {});
      if (!at.empty() && c.machines.empty()) {
        e.machines.clear();
        e.dest = at;
      }
      forbid_all(e);
      return;
    }
    case Action::kStay:
    case Action::kLeave: {
      // "never leave the loading site": a place as its object, the machine spoken of
      // departs from it (not soil left there).
      const bool place_object =
          std::any_of(c.places.begin(), c.places.end(),
                      [](const PlaceRef& p) { return p.prep == Prep::kNone; });
      if (action == Action::kLeave && (c.soil || (c.machines.empty() && !place_object))) {
        // "don't leave any soil at the temporary site": no soil put there
        e.forbidden = Kind::kPut;
        e.machines.clear();
        e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kInto, Prep::kNone}, {});
        break;
      }
      // "it must not leave the loading site": it stays there.
      if (action == Action::kLeave &&
          std::any_of(c.places.begin(), c.places.end(),
                      [](const PlaceRef& p) { return p.prep == Prep::kNone; })) {
        stay(c, e.machines.empty() ? only_trucks(last_) : e.machines);
        return;
      }
      // "do not leave it at the dumping site", "the truck must not stay at the loading
      // site": it may go there, but not end there.
      e.forbidden = Kind::kStay;
      if (e.machines.empty()) e.machines = only_trucks(last_);
      e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kNone}, e.machines);
      if (e.dest.empty() || e.machines.empty()) {
        fail("'" + c.text + "': not stay where? name the place and the machine");
        return;
      }
      break;
    }
    default:
      e.forbidden = Kind::kMove;
      // "don't bring the truck back", "don't return the truck": only the way back
      e.back = c.back || action == Action::kReturn;
      e.dest = place(c, {Prep::kTo, Prep::kNone, Prep::kAt}, ids);
      if (e.machines.empty()) e.machines = only_trucks(last_);
      if (c.lemma == "park" && e.dest.empty()) {
        // "do not park the truck": not to its parking; it may go anywhere else.
        for (const std::string& m : e.machines) {
          const site::Machine* machine = site_.find_machine(m);
          const site::Place* home =
              machine != nullptr ? site_.find_place(machine->initial_place) : nullptr;
          Event one = e;
          one.machines = {m};
          one.dest =
              home != nullptr && home->kind == site::PlaceKind::kParking
                  ? home->name
                  : planner::first_place_of_kind(site_, site::PlaceKind::kParking).value_or("");
          if (one.dest.empty()) continue;  // a site with no parking: nothing to forbid
          out_.events.push_back(std::move(one));
        }
        return;
      }
      break;
  }
  if (c.elsewhere) {
    // "do not dump them anywhere else": not where the sentence sends the work.
    if (!e.dest.empty()) e.except.push_back(e.dest);
    for (std::size_t k = sentence_begin_; k < out_.events.size() && e.except.empty(); ++k) {
      const Event& before = out_.events[k];
      if (before.kind != Kind::kForbid && !before.dest.empty()) e.except.push_back(before.dest);
    }
    if (e.except.empty() && !last_destination_.empty()) e.except.push_back(last_destination_);
    if (e.except.empty()) {
      fail("'" + c.text + "': anywhere else than where? name the place");
      return;
    }
    e.dest.clear();
  }
  out_.events.push_back(std::move(e));
}

void EventBuilder::forbid_all(Event e) {
  for (Kind k : {Kind::kPut, Kind::kMove, Kind::kDump, Kind::kLevel}) {
    e.forbidden = k;
    out_.events.push_back(e);
  }
}

}  // namespace tandem::planner::offline::detail
