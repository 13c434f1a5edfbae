#include "planner/offline/events.hpp"

#include <algorithm>

#include "planner/offline/clause_order.hpp"
#include "planner/offline/event_builder.hpp"
#include "planner/offline/lexicon.hpp"

namespace tandem::planner::offline {
namespace detail {

using Kind = Event::Kind;
using site::MachineType;
using site::PlaceKind;

EventBuilder::EventBuilder(const site::Site& site) : site_(site) {
  for (const site::Machine* m : site.machines_of_type(MachineType::kDumpTruck))
    trucks_.push_back(m->id);
  for (const site::Machine* m : site.machines_of_type(MachineType::kExcavator)) excavator_ = m->id;
}

EventList EventBuilder::build(std::vector<Clause> clauses) {
  resolve_references(clauses, site_);
  clauses = in_work_order(std::move(clauses));
  for (std::size_t k = 0; k < clauses.size() && out_.error.empty(); ++k) {
    Clause& c = clauses[k];
    if (c.trip_ordinal) {
      trip_of(c);
      continue;
    }
    finish_trips();
    if (!out_.error.empty()) break;
    join_verbless_parts(clauses, k);
    if (c.sentence != sentence_) {
      sentence_ = c.sentence;
      instruments_.clear();
      previous_sentence_begin_ = sentence_begin_;
      sentence_begin_ = out_.events.size();
    }
    if (c.group != group_) {
      group_ = c.group;
      group_begin_ = out_.events.size();
    }
    // Counts with nothing else ("one bucket at a time", "with two buckets each")
    // belong to the clause before; "three times" alone repeats what came before.
    if (only_counts(c) && c.negated) {
      // "load the truck once, not twice": a count said not to be is no work; alone it
      // says nothing of how many.
      const bool counted_before =
          !out_.events.empty() &&
          (out_.events.back().loads || out_.events.back().trips || out_.events.back().per_trip);
      if (!counted_before) fail("'" + c.text + "': say how many times instead");
      continue;
    }
    if (only_counts(c)) {
      if (repeat_by_counts(c)) continue;
      if (!out_.events.empty() && k > 0) {
        Event& last = out_.events.back();
        const bool counts_mean_nothing = last.kind != Kind::kDig && last.kind != Kind::kPut &&
                                         last.kind != Kind::kCarry && last.kind != Kind::kDump &&
                                         last.kind != Kind::kForbid;
        if (counts_mean_nothing && std::any_of(c.counts.begin(), c.counts.end(),
                                               [](const Count& n) { return n.n != 1; })) {
          fail("'" + c.text + "': a count for '" + last.text +
               "' says nothing tandem can plan; say what is to be done that many times");
          continue;
        }
        apply_counts(last, c.counts, last.kind);
        continue;
      }
      if (k + 1 < clauses.size()) {
        Clause& next = clauses[k + 1];
        next.counts.insert(next.counts.begin(), c.counts.begin(), c.counts.end());
        continue;
      }
    }
    // A subject alone: "then truck 2" after a clause with a verb is that verb again
    // (read as verbless below); otherwise it is the subject of the next clause.
    const bool subject_only = !predicate(c) && !c.back && c.places.empty() && c.counts.empty() &&
                              !c.machines.empty() &&
                              std::none_of(c.machines.begin(), c.machines.end(),
                                           [](const MachineRef& m) { return m.excluded; });
    // "Only carrier 2 works today: one bucket to the fill zone": of verbless work too.
    const bool next_is_work = k + 1 < clauses.size() &&
                              (predicate(clauses[k + 1]) ||
                               (!clauses[k + 1].counts.empty() && clauses[k + 1].machines.empty()));
    if (subject_only && !(k > 0 && clauses[k - 1].action) && next_is_work) {
      Clause& next = clauses[k + 1];
      next.machines.insert(next.machines.begin(), c.machines.begin(), c.machines.end());
      continue;
    }
    // "From the mound, load two buckets ...", "At the loading site, ...": a place set
    // before the clause it belongs to.
    const bool place_only = !predicate(c) && !c.back && c.machines.empty() && c.counts.empty() &&
                            !c.places.empty() && !c.negated &&
                            std::all_of(c.places.begin(), c.places.end(), [](const PlaceRef& p) {
                              return p.prep == Prep::kFrom || p.prep == Prep::kAt;
                            });
    if (place_only && k + 1 < clauses.size() && predicate(clauses[k + 1]) &&
        clauses[k + 1].sentence == c.sentence && clauses[k + 1].comma_start) {
      Clause& next = clauses[k + 1];
      next.places.insert(next.places.begin(), c.places.begin(), c.places.end());
      continue;
    }
    attach_trailing(clauses, k);
    next_ = k + 1 < clauses.size() ? &clauses[k + 1] : nullptr;
    const std::size_t first = out_.events.size();
    clause(c, k > 0 ? &clauses[k - 1] : nullptr);
    if (c.action) verb_clause_ = c;
    if (c.each_time && out_.error.empty()) each_time(c, first);
  }
  finish_trips();
  return std::move(out_);
}

void EventBuilder::fail(const std::string& message) {
  if (out_.error.empty()) out_.error = message;
}

// The machines a clause names (pronouns resolved to those spoken of last).
std::vector<std::string> EventBuilder::named(const Clause& c, bool* distributive, bool* written) {
  std::vector<std::string> ids;
  std::vector<std::string> excepted;
  for (const MachineRef& m : c.machines) {
    if (m.excepted) excepted.insert(excepted.end(), m.ids.begin(), m.ids.end());
    if (m.excluded || m.excepted) continue;
    std::vector<std::string> these = m.ids;
    if (m.pronoun && these.empty()) {
      if (m.type) {
        these = last_of_type(*m.type);
        if (these.empty()) {
          fail("the instruction does not say which dump truck (the site has " +
               std::to_string(trucks_.size()) +
               "): name it, as 'dump truck 1', 'the second truck' or 'each truck'");
        }
      } else {
        these = last_;
      }
    }
    // "carrier 1 with one bucket, carrier 2 with two, ...; all go to the fill zone":
    // every truck the work so far names, not only the last ones spoken of.
    if (m.pronoun) {
      if (m.distributive && m.words.rfind("all", 0) == 0) {
        std::vector<std::string> worked;
        for (const Event& e : out_.events) {
          if (e.kind == Kind::kForbid) continue;
          for (const std::string& t : only_trucks(e.machines)) {
            if (std::find(worked.begin(), worked.end(), t) == worked.end()) worked.push_back(t);
          }
        }
        if (worked.size() > these.size()) these = worked;
      }
    }
    if (!m.pronoun && written != nullptr) *written = true;
    if (distributive != nullptr && (m.distributive || (m.pronoun && these.size() > 1)))
      *distributive = true;
    for (const std::string& id : these) {
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  }
  std::erase_if(ids, [&](const std::string& id) {
    return std::find(excepted.begin(), excepted.end(), id) != excepted.end();
  });
  return ids;
}

std::vector<std::string> EventBuilder::last_of_type(MachineType type) const {
  std::vector<std::string> out;
  for (const std::string& id : last_) {
    const site::Machine* m = site_.find_machine(id);
    if (m != nullptr && m->type == type) out.push_back(id);
  }
  return out;
}

std::vector<std::string> EventBuilder::only_trucks(const std::vector<std::string>& ids) const {
  std::vector<std::string> out;
  for (const std::string& id : ids) {
    if (std::find(trucks_.begin(), trucks_.end(), id) != trucks_.end()) out.push_back(id);
  }
  return out;
}

// The trucks the work of a clause is for: those it names, the ones the sentence
// uses, those spoken of last, or the site's only truck.
std::vector<std::string> EventBuilder::trucks_for(const std::vector<std::string>& named_trucks) {
  if (!named_trucks.empty()) return named_trucks;
  if (!instruments_.empty()) return instruments_;
  const std::vector<std::string> last = only_trucks(last_);
  if (!last.empty()) return last;
  if (trucks_.size() == 1) return trucks_;
  if (trucks_.empty()) {
    fail("the site has no dump truck");
    return {};
  }
  fail("the instruction does not say which dump truck (the site has " +
       std::to_string(trucks_.size()) +
       "): name it, as 'dump truck 1', 'the second truck' or 'each truck'");
  return {};
}

// A place the clause names with one of `preps`, resolved ("there", "its parking").
std::string EventBuilder::place(const Clause& c, std::initializer_list<Prep> preps,
                                const std::vector<std::string>& machines, bool* here) {
  for (const PlaceRef& p : c.places) {
    if (std::find(preps.begin(), preps.end(), p.prep) == preps.end()) continue;
    if (p.here) {
      if (here != nullptr) *here = true;
      continue;
    }
    if (!p.name.empty()) return p.name;
    if (p.own_kind) return own_place(*p.own_kind, machines, p.words);
    if (p.start) return start_place(machines, p.words);
  }
  return "";
}

std::string EventBuilder::own_place(PlaceKind kind, const std::vector<std::string>& machines,
                                    const std::string& words) {
  if (machines.size() == 1) {
    const site::Machine* m = site_.find_machine(machines.front());
    const site::Place* start = m ? site_.find_place(m->initial_place) : nullptr;
    if (start != nullptr && start->kind == kind) return start->name;
  }
  std::vector<std::string> of_kind;
  for (const site::Place& p : site_.places) {
    if (p.kind == kind) of_kind.push_back(p.name);
  }
  if (of_kind.size() == 1) return of_kind.front();
  if (of_kind.empty()) {
    fail("'" + words + "': the site has no such place");
    return "";
  }
  fail("'" + words + "': the site has several, and the instruction does not say whose");
  return "";
}

std::string EventBuilder::start_place(const std::vector<std::string>& machines,
                                      const std::string& words) {
  const std::vector<std::string> of = machines.empty() ? last_ : machines;
  const site::Machine* m = of.size() == 1 ? site_.find_machine(of.front()) : nullptr;
  if (m == nullptr) {
    fail("'" + words + "': where which machine started? name it");
    return "";
  }
  return m->initial_place;
}

void EventBuilder::remember(const std::vector<std::string>& ids) {
  if (!ids.empty()) last_ = ids;
}

void EventBuilder::emit(Event e) {
  if (!e.machines.empty() && e.kind != Kind::kForbid) remember(e.machines);
  const bool goes = e.kind == Kind::kMove || e.kind == Kind::kCarry || e.kind == Kind::kDump;
  if (goes && !e.dest.empty()) last_destination_ = e.dest;
  out_.events.push_back(std::move(e));
}

// --- clauses ---
void EventBuilder::clause(const Clause& c, const Clause* before) {
  if (c.condition) {
    fail("'until " + c.text +
         "': a plan counts buckets and trips; it cannot wait for a "
         "condition sensing does not report: say how many buckets");
    return;
  }
  if (c.keeps_soil && c.counts.empty() && !c.action) return;  // "keep the load in the truck"
  if (c.ability) {
    // "four buckets have to reach the dumping site; the truck can take two per trip":
    // how the counted work is done, not more of it.
    // Anything else it can do is read as the work it says.
    const bool per_trip =
        !c.counts.empty() && std::all_of(c.counts.begin(), c.counts.end(),
                                         [](const Count& n) { return n.per_trip && !n.more; });
    Event* counted = nullptr;
    for (auto it = out_.events.rbegin(); it != out_.events.rend() && counted == nullptr; ++it) {
      if (it->kind == Kind::kCarry || it->kind == Kind::kPut || it->kind == Kind::kDig)
        counted = &*it;
    }
    if (per_trip && counted != nullptr && counted->loads) {
      apply_counts(*counted, c.counts, counted->kind);
      return;
    }
  }
  if (c.unmade) {
    fail("'" + c.text + "': no work before it loads that bucket; say the loading first");
    return;
  }
  if (c.contradicts) {
    fail("'" + c.text + "': the loading before it puts another number of buckets in; say " +
         "how many buckets in all");
    return;
  }
  if (c.at_most && !c.negated && c.counts.empty() && c.action) {
    // "put no more than two buckets in the truck": a bound, not how many
    fail("'" + c.text + "': no more than " + std::to_string(*c.at_most) +
         " is a bound; say how many buckets");
    return;
  }
  bool distributive = false;
  bool written = false;
  std::vector<std::string> ids = named(c, &distributive, &written);
  if (!out_.error.empty()) return;
  for (const MachineRef& m : c.machines) {
    if (!m.excluded) continue;
    for (const std::string& id : m.ids) {
      Event e;
      e.kind = Kind::kForbid;
      e.machines = {id};
      e.text = c.text;
      forbid_all(e);
    }
  }
  std::optional<Action> action = c.action;
  if (c.light_verb && !action && c.nothing) {
    // "dump truck 2 has nothing to do": no work for it
    for (const std::string& id : ids) {
      Event e;
      e.kind = Kind::kForbid;
      e.machines = {id};
      e.text = c.text;
      forbid_all(e);
    }
    return;
  }
  if (c.light_verb && !action) {
    if (c.named_actions.size() == 1 && !c.anaphor) {
      action = c.named_actions.front();  // "perform three excavation actions"
    } else if (c.trip_word || has_unit(c, Unit::kTrips)) {
      action = Action::kCarry;  // "make three trips"
    } else {
      action = Action::kRepeat;  // "do it again", "do the same for dump truck 2"
    }
  }
  if (!action) {
    verbless(c, ids, before);
    return;
  }
  if (c.negated) {
    negated(c, *action, ids);
    return;
  }
  // "nothing goes to the temporary site", "nothing is dumped there": no soil put there
  const bool nothing_moves = *action == Action::kDrive || *action == Action::kArrive ||
                             *action == Action::kPut || *action == Action::kConvey ||
                             *action == Action::kCarry || *action == Action::kDump;
  if (c.nothing && ids.empty() && c.counts.empty() && nothing_moves && !c.places.empty()) {
    negated(c, *action == Action::kDump ? Action::kDump : Action::kPut, ids);
    return;
  }
  switch (*action) {
    case Action::kDig:
      dig(c, ids);
      return;
    case Action::kPut:
      put(c, ids, written);
      return;
    case Action::kReceive:
      put(c, ids, true);
      return;
    case Action::kCarry:
      carry(c, only_trucks(ids), distributive);
      return;
    case Action::kConvey:
      convey(c, ids, distributive, written);
      return;
    case Action::kDrive:
    case Action::kArrive:
      if (!written && c.machines.empty() &&
          (c.soil || has_unit(c, Unit::kBuckets) || counts_soil_dug(c))) {
        convey(c, {}, false, false);  // "one bucket goes to the temporary site"
        return;
      }
      if (soil_into_truck(c)) {
        put(c, ids, false);  // "dig three buckets, all of them going into the truck"
        return;
      }
      move(c, ids.empty() ? last_ : ids, c.back);
      return;
    case Action::kReturn:
      if (c.initial_pose) {
        pose();
        return;
      }
      move(c, ids.empty() ? last_ : ids, true);
      return;
    case Action::kDump:
      dump(c, only_trucks(ids), distributive);
      return;
    case Action::kLevel:
      level(c, ids);
      return;
    case Action::kGather: {
      if (!counts_nothing(c, "gather")) return;
      Event e;
      e.kind = Kind::kGather;
      e.dest = place(c, {Prep::kAt, Prep::kNone, Prep::kFrom}, {});
      e.text = c.text;
      emit(e);
      return;
    }
    case Action::kRepeat:
      repeat_clause(c, ids, written);
      return;
    case Action::kStay:
      stay(c, ids.empty() ? last_ : ids);
      return;
    case Action::kLeave: {
      // "leave the soil at the yard", "dug and left in the yard": the soil; "leave it
      // at the loading site", "leave dump truck 2 where it is": the machine; but "dig a
      // bucket and leave it at the yard": what was just dug.
      const bool just_dug = c.machines.size() == 1 && c.machines[0].pronoun &&
                            (c.machines[0].words == "it" || c.machines[0].words == "them") &&
                            !out_.events.empty() && out_.events.back().kind == Kind::kDig &&
                            out_.events.back().dest.empty() &&
                            !place(c, {Prep::kAt, Prep::kInto, Prep::kNone}, {}).empty();
      // "the truck loaded with two buckets and left at the loading site": with no
      // object of its own, what is left is the truck just loaded, not more soil.
      const bool just_loaded = c.machines.empty() && !c.soil && c.counts.empty() &&
                               !out_.events.empty() && out_.events.back().into_trucks;
      if (just_dug) {
        put(c, {}, false);
      } else if (just_loaded) {
        stay(c, std::vector<std::string>(out_.events.back().machines));
      } else if (c.soil || c.machines.empty()) {
        put(c, ids, false);
      } else if (place(c, {Prep::kTo}, ids) != "") {
        move(c, ids.empty() ? last_ : ids, false);  // "leaves for the dumping site"
      } else {
        stay(c, ids.empty() ? last_ : ids);
      }
      return;
    }
    case Action::kUse:
      instruments_ = only_trucks(ids);
      if (!ids.empty()) remember(ids);
      // "use the two trucks for two trips each", "alternate the trucks for four trips to
      // the dumping site": the trucks used haul.
      // "use truck 1 for three buckets to the dumping site": those buckets, by it
      if (!instruments_.empty() &&
          (has_unit(c, Unit::kTrips) || (has_unit(c, Unit::kBuckets) && !c.places.empty())))
        carry(c, instruments_, distributive);
      return;
    case Action::kFinish:
      return;
  }
}

bool EventBuilder::soil_into_truck(const Clause& c) const {
  const auto into_truck = [](const MachineRef& m) {
    return m.destination && !m.pronoun && m.type == site::MachineType::kDumpTruck;
  };
  const bool soil_subject =
      c.soil || counts_soil_dug(c) ||
      std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
        return m.pronoun && !m.destination && m.words != "it";  // they, all of them
      });
  // (after a put, "the rest" is what it left of the dig)
  const bool dug = !out_.events.empty() && (out_.events.back().kind == Kind::kDig ||
                                            (c.rest && out_.events.back().kind == Kind::kPut));
  return soil_subject && dug && std::any_of(c.machines.begin(), c.machines.end(), into_truck) &&
         std::all_of(c.machines.begin(), c.machines.end(),
                     [&](const MachineRef& m) { return into_truck(m) || m.pronoun; });
}

// "excavate four buckets; three go into the truck and one onto the temporary site": a
// count of nothing named, and no machine but where it goes, after soil was dug or put,
// counts that soil.
bool EventBuilder::counts_soil_dug(const Clause& c) const {
  return has_unit(c, Unit::kNone) && !out_.events.empty() &&
         (out_.events.back().kind == Kind::kDig || out_.events.back().kind == Kind::kPut) &&
         std::all_of(c.machines.begin(), c.machines.end(),
                     [](const MachineRef& m) { return m.destination; });
}

bool EventBuilder::has_unit(const Clause& c, Unit u) {
  return std::any_of(c.counts.begin(), c.counts.end(), [&](const Count& n) { return n.unit == u; });
}

}  // namespace detail

EventList to_events(const Reading& reading, const site::Site& site) {
  return detail::EventBuilder(site).build(reading.clauses);
}

}  // namespace tandem::planner::offline
