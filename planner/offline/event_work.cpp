// Each kind of work a clause asks for, as events: dig, carry, move, dump, level, the
// initial pose and staying put, each with the place its prepositions name.

#include <algorithm>

#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;
using site::MachineType;
using site::PlaceKind;

void EventBuilder::dig(const Clause& c, const std::vector<std::string>& ids) {
  Event e;
  e.kind = Kind::kDig;
  e.text = c.text;
  e.source = place(c, {Prep::kAt, Prep::kFrom, Prep::kNone}, {});
  e.dest = place(c, {Prep::kInto, Prep::kTo}, {});
  const std::vector<std::string> trucks = only_trucks(ids);
  if (!trucks.empty() && e.dest.empty()) {
    e.machines = trucks;
    e.into_trucks = true;
  }
  apply_counts(e, c.counts, Kind::kDig);
  emit(e);
}

void EventBuilder::put(const Clause& c, const std::vector<std::string>& ids,
                       bool machines_written) {
  // "put the truck at the loading site", "set it at the dumping site": a machine put
  // somewhere (by a verb that does not fill what it names) is moved there.
  const bool machine_object =
      std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
        return !m.pronoun && m.after_verb && !m.destination && !m.instrument;
      });
  const bool at_place = std::any_of(c.places.begin(), c.places.end(), [](const PlaceRef& p) {
    return p.prep == Prep::kAt || p.prep == Prep::kTo;
  });
  if (!fills_its_object(c.lemma) && machine_object && at_place && !c.soil && c.counts.empty()) {
    move(c, ids, false);
    return;
  }
  // "transport four buckets to the dumping site with the truck, filling it twice": the
  // fills are the haul's trips, not more soil.
  const bool times_only =
      !c.counts.empty() && std::all_of(c.counts.begin(), c.counts.end(), [](const Count& n) {
        return n.unit == Unit::kTimes && !n.more;
      });
  if (times_only && c.form == Word::Form::kGerund && fills_its_object(c.lemma) &&
      out_.events.size() > sentence_begin_ && out_.events.back().kind == Kind::kCarry &&
      out_.events.back().loads && !out_.events.back().trips && !out_.events.back().per_trip &&
      c.places.empty()) {
    out_.events.back().trips = c.counts.front().n;
    return;
  }
  Event e;
  e.kind = Kind::kPut;
  e.text = c.text;
  e.source = place(c, {Prep::kFrom}, {});
  std::vector<std::string> trucks = only_trucks(ids);
  // "load it onto the truck": the pronoun is the soil; "load it twice": the truck.
  const bool container_verb = fills_its_object(c.lemma);
  const bool pronoun_only = std::all_of(c.machines.begin(), c.machines.end(),
                                        [](const MachineRef& m) { return m.pronoun; });
  const bool into_pronoun = std::any_of(c.machines.begin(), c.machines.end(),
                                        [](const MachineRef& m) { return m.destination; });
  if (!machines_written && pronoun_only && !container_verb && !c.passive && !into_pronoun)
    trucks.clear();
  e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kInto, Prep::kNone}, trucks);
  const site::Place* dest = site_.find_place(e.dest);
  if (trucks.empty() && !into_pronoun && dest != nullptr && dest->kind != PlaceKind::kLoadingSite &&
      !excavator_releases_at(e.dest) && trucks_drive_to(e.dest)) {
    // "put two buckets on the dumping site", "get them to the dump site": a place the
    // excavator cannot reach from where it works but the trucks drive to: the soil
    // goes there by truck.
    carry(c, trucks, false);
    return;
  }
  if (!trucks.empty() && dest != nullptr && dest->kind != PlaceKind::kLoadingSite &&
      trucks_drive_to(e.dest) && !excavator_releases_at(e.dest)) {
    // "load four buckets into the truck in two trips to the dumping site": the place is
    // where the truck takes them, the trips its trips.
    Clause load = c;
    Clause haul = c;
    load.places.clear();
    haul.places.clear();
    for (const PlaceRef& p : c.places) (p.name == e.dest ? haul : load).places.push_back(p);
    load.counts.clear();
    haul.counts.clear();
    for (const Count& n : c.counts) (n.unit == Unit::kTrips ? haul : load).counts.push_back(n);
    put(load, ids, machines_written);
    carry(haul, trucks, std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
            return m.distributive;
          }));
    return;
  }
  if (!trucks.empty() && dest != nullptr && dest->kind == PlaceKind::kLoadingSite) {
    e.dest.clear();  // "load the truck at the loading site": where the truck stands
  }
  if (!trucks.empty() && e.dest.empty()) {
    e.machines = trucks;
    e.into_trucks = true;
  } else if (e.dest.empty() && container_verb && trucks.empty()) {
    // "load twice", "load the soil": into the truck the instruction is about
    e.machines = trucks_for({});
    e.into_trucks = true;
  }
  e.distributive = std::any_of(c.machines.begin(), c.machines.end(),
                               [](const MachineRef& m) { return m.distributive; }) ||
                   e.machines.size() > 1;
  // "put it at the temporary site and release it there": the soil just put, put where
  // it already is, is no second bucket.
  const bool it_again = c.counts.empty() && pronoun_only && c.machines.size() == 1 &&
                        c.machines[0].words == "it" && !out_.events.empty() &&
                        out_.events.size() > sentence_begin_ &&
                        out_.events.back().kind == Kind::kPut && !e.dest.empty() &&
                        out_.events.back().dest == e.dest && !out_.events.back().into_trucks;
  if (it_again) return;
  apply_counts(e, c.counts, Kind::kPut);
  // "put two buckets there, then load them into the truck": a pronoun other than the
  // truck it goes into is the soil spoken of.
  const auto is = [&](auto pred) {
    return std::any_of(c.machines.begin(), c.machines.end(), pred);
  };
  const bool soil_pronoun =
      is([](const MachineRef& m) { return m.pronoun && !m.destination && m.ids.empty(); }) &&
      is([](const MachineRef& m) { return !m.pronoun && m.destination; });
  e.soil_again = c.soil_again || (soil_pronoun && e.into_trucks);
  if (c.rest) {
    e.rest = true;
    e.anaphoric = true;
  }
  const bool another = std::any_of(c.counts.begin(), c.counts.end(),
                                   [](const Count& n) { return n.more && n.unit != Unit::kTrips; });
  if (e.dest.empty() && !e.into_trucks && (c.anaphor || another)) {
    // "then put another the same way", "then put in another": where the put before went
    for (auto it = out_.events.rbegin(); it != out_.events.rend(); ++it) {
      if (it->kind != Kind::kPut && it->kind != Kind::kDig) continue;
      if (it->dest.empty() && !it->into_trucks) continue;
      e.dest = it->dest;
      e.into_trucks = it->into_trucks;
      e.machines = it->machines;
      break;
    }
  }
  if (e.dest.empty() && !e.into_trucks) {
    fail("'" + c.text + "': put the soil where? name a place of the site or a truck");
    return;
  }
  emit(e);
}

// "make two trips to the dumping site, carrying two buckets each time": what each trip of
// the haul just said carries (it was a second haul: three trips); "haul two buckets
// there, carrying one each time": two trips of one; "go there twice, carrying two each
// time": the drives are trips that carry.
bool EventBuilder::per_trip_of_last_haul(const Clause& c, const std::vector<std::string>& ids) {
  if (c.form != Word::Form::kGerund || c.counts.size() != 1 ||
      (!c.counts[0].per_trip && !c.counts[0].each) ||
      (c.counts[0].unit != Unit::kBuckets && c.counts[0].unit != Unit::kNone) ||
      !c.places.empty() || out_.events.empty())
    return false;
  Event& last = out_.events.back();
  // ("taking two each" after several trucks: each truck's)
  if (!c.counts[0].per_trip && last.machines.size() > 1) return false;
  const bool same_trucks = ids.empty() || only_trucks(ids) == last.machines;
  const bool haul = last.kind == Kind::kCarry && (last.trips || last.loads);
  const bool drives = last.kind == Kind::kMove && last.trips && !last.dest.empty();
  if (!(haul || drives) || last.per_trip || !same_trucks) return false;
  last.kind = Kind::kCarry;
  last.per_trip = c.counts[0].n;
  return true;
}

void EventBuilder::carry(const Clause& c, const std::vector<std::string>& ids, bool distributive) {
  if (per_trip_of_last_haul(c, ids)) return;
  // "dig a bucket, carry it over to the temporary site": no truck named, the soil just
  // dug with nowhere to go yet, to a place no truck drives to and the excavator
  // releases at: the excavator takes it there.
  if (ids.empty() && c.counts.empty() && !out_.events.empty() &&
      out_.events.back().kind == Kind::kDig && out_.events.back().dest.empty() &&
      !out_.events.back().into_trucks) {
    const std::string to = place(c, {Prep::kTo, Prep::kNone, Prep::kAt, Prep::kInto}, {});
    if (!to.empty() && !trucks_drive_to(to) && excavator_releases_at(to)) {
      put(c, {}, false);
      return;
    }
  }
  Event e;
  e.kind = Kind::kCarry;
  e.text = c.text;
  e.trucks_named = !ids.empty();
  e.machines = trucks_for(ids);
  e.distributive = distributive;
  e.source = place(c, {Prep::kFrom}, {});
  // "from the loading zone to the dump site with three buckets": where the trucks are
  // loaded is where the trip starts, not where the soil is dug.
  if (const site::Place* from = site_.find_place(e.source);
      from != nullptr && from->kind == PlaceKind::kLoadingSite)
    e.source.clear();
  e.dest = place(c, {Prep::kTo, Prep::kNone, Prep::kAt, Prep::kInto}, e.machines);
  apply_counts(e, c.counts, Kind::kCarry);
  emit(e);
}

// move, bring, take, send: a machine, or soil ("move them to the temporary site",
// "take soil from the temporary site").
void EventBuilder::convey(const Clause& c, const std::vector<std::string>& ids, bool distributive,
                          bool written) {
  if (per_trip_of_last_haul(c, ids)) return;
  // "the truck takes them there": a pronoun object after a machine subject is the soil
  const bool subject = std::any_of(c.machines.begin(), c.machines.end(),
                                   [](const MachineRef& m) { return !m.after_verb && !m.pronoun; });
  const bool pronoun_object =
      std::any_of(c.machines.begin(), c.machines.end(),
                  [](const MachineRef& m) { return m.after_verb && m.pronoun && !m.destination; });
  // "truck 2 takes three buckets and truck 1 takes two": the noun the count leaves out
  // is the one the work before it counted.
  const bool elliptic_buckets = subject && has_unit(c, Unit::kNone) && !out_.events.empty() &&
                                out_.events.back().loads && out_.events.back().kind != Kind::kMove;
  const bool soil_object = c.soil || has_unit(c, Unit::kBuckets) || elliptic_buckets ||
                           (!subject && counts_soil_dug(c)) ||
                           (!written && last_.empty() && !c.machines.empty()) ||
                           (subject && pronoun_object);
  if (!soil_object) {
    move(c, ids.empty() ? last_ : ids, c.back);
    return;
  }
  const std::string from = place(c, {Prep::kFrom}, {});
  const std::string to = place(c, {Prep::kTo, Prep::kInto, Prep::kAt}, {});
  // "move two buckets from the mound into the truck": a load of that truck
  const bool into_truck =
      to.empty() && std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
        return m.destination && !m.pronoun && m.type == site::MachineType::kDumpTruck;
      });
  if (into_truck) {
    put(c, ids, true);
    return;
  }
  if (!from.empty() && to.empty()) {
    Clause dig_clause = c;
    dig(dig_clause, {});
    return;
  }
  const site::Place* dest = site_.find_place(to);
  const bool excavator_reaches = dest != nullptr && !dest->record_for("release", "").empty();
  const std::vector<std::string> trucks = only_trucks(ids);
  if (trucks.empty() && excavator_reaches) {
    Clause put_clause = c;
    put(put_clause, {}, false);
    return;
  }
  carry(c, trucks, distributive);
  // "the truck can take them in two runs": the soil spoken of, not more of it
  if (subject && pronoun_object && !has_unit(c, Unit::kBuckets) && !out_.events.empty() &&
      out_.events.back().kind == Kind::kCarry)
    out_.events.back().anaphoric = true;
}

void EventBuilder::move(const Clause& c, const std::vector<std::string>& ids, bool back) {
  const bool own = std::any_of(c.places.begin(), c.places.end(),
                               [](const PlaceRef& p) { return p.own_kind.has_value() || p.start; });
  // "then park it": with no place named, to its parking place.
  const bool park = c.lemma == "park" && !back &&
                    place(c, {Prep::kTo, Prep::kNone, Prep::kAt, Prep::kInto}, ids).empty();
  if ((own || park) && ids.size() > 1) {
    for (const std::string& m : ids) move(c, {m}, back);  // "each to its parking place"
    return;
  }
  if (park) {
    Clause parked = c;
    parked.places.push_back({"", Prep::kTo, true, false, PlaceKind::kParking, c.text, false});
    parked.lemma = "drive";
    move(parked, ids.empty() ? only_trucks(last_) : ids, false);
    return;
  }
  Event e;
  e.kind = Kind::kMove;
  e.text = c.text;
  e.back = back;
  e.dest = place(c, {Prep::kTo, Prep::kNone, Prep::kAt, Prep::kInto}, ids);
  std::vector<std::string> machines = ids;
  const site::Place* dest = site_.find_place(e.dest);
  // "move to the second excavation point": the excavator stands at excavation points.
  if (dest != nullptr && dest->kind == PlaceKind::kExcavationPoint) {
    machines = {excavator_};
  } else if (machines.empty()) {
    machines = only_trucks(last_);
    if (machines.empty() && trucks_.size() == 1) machines = trucks_;
  }
  if (machines.empty()) {
    fail("'" + c.text + "': which machine moves?");
    return;
  }
  if (e.dest.empty() && !back && next_ != nullptr && next_->action == Action::kDump &&
      next_->places.empty()) {
    purpose_dump_ = true;  // "send it to dump": to the dumping site, to dump there
    return;
  }
  if (e.dest.empty() && !back && !last_destination_.empty()) {
    // "send it as well": where the machine before it went
    e.dest = last_destination_;
    out_.notes.push_back("'" + c.text + "': to " + e.dest + ", as before");
  }
  if (e.dest.empty() && !back) {
    fail("'" + c.text + "': move where? name a place of the site");
    return;
  }
  e.machines = machines;
  apply_counts(e, c.counts, Kind::kCarry);  // "drive it there in two trips": a haul's
  // "come back for one more": a bucket counted (what becomes of it is for the
  // interpreter to say), not "once more"
  for (const Count& n : c.counts) {
    if (n.more && n.unit == Unit::kNone && n.words.rfind("one ", 0) == 0) e.loads = n.n;
  }
  emit(e);
}

bool EventBuilder::trucks_drive_to(const std::string& place) const {
  return std::any_of(site_.paths.begin(), site_.paths.end(), [&](const site::Path& p) {
    const site::Machine* m = site_.find_machine(p.machine);
    return p.to == place && m != nullptr && m->type == MachineType::kDumpTruck;
  });
}

bool EventBuilder::excavator_releases_at(const std::string& place) const {
  const site::Place* at = site_.find_place(place);
  return at != nullptr && std::any_of(at->records.begin(), at->records.end(), [](const auto& r) {
           return r.first == "release" || r.first.rfind("release@", 0) == 0;
         });
}

void EventBuilder::dump(const Clause& c, const std::vector<std::string>& ids, bool distributive) {
  // "dump them into the truck", "tip the bucket into it": soil released into a truck
  // is a loading of it, not the truck's dump.
  const bool into_truck =
      std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
        return m.destination && (m.type == site::MachineType::kDumpTruck || m.pronoun);
      });
  const bool truck_subject = std::any_of(
      c.machines.begin(), c.machines.end(),
      [](const MachineRef& m) { return !m.destination && !m.after_verb && !m.pronoun; });
  if (into_truck && !truck_subject) {
    put(c, ids, true);
    return;
  }
  Event e;
  e.kind = Kind::kDump;
  e.text = c.text;
  e.machines = trucks_for(ids);
  e.distributive = distributive;
  bool here = false;
  e.dest = place(c, {Prep::kAt, Prep::kTo, Prep::kInto, Prep::kNone}, e.machines, &here);
  if (e.dest.empty() && !here && purpose_dump_) {
    for (const site::Place& p : site_.places) {
      if (p.kind == PlaceKind::kDumpingSite && e.dest.empty()) e.dest = p.name;
    }
  }
  purpose_dump_ = false;
  // "dig once and dump it at ...", no truck named, the soil just dug with nowhere to go
  // yet: "it" is that soil. Where a truck drives, the truck carries it there and dumps
  // it ("excavate once and dump it at the dumping site"); at a place no truck drives to
  // but the excavator releases at, the excavator puts it there ("scoop up a bucket and
  // tip it at the temporary storage"). Not the dump of some load the truck had before.
  if (ids.empty() && !e.dest.empty() && !out_.events.empty() && c.counts.empty() &&
      out_.events.back().kind == Kind::kDig && out_.events.back().dest.empty() &&
      !out_.events.back().into_trucks) {
    Event& dug = out_.events.back();
    const bool trucks_reach = trucks_drive_to(e.dest);
    if (!trucks_reach && excavator_releases_at(e.dest)) {
      dug.dest = e.dest;
      return;
    }
    if (trucks_reach) e.kind = Kind::kCarry;
  }
  // "unload three buckets at the temporary storage", no truck named: where no truck
  // drives and the excavator releases, the excavator puts them there.
  if (ids.empty() && !e.dest.empty() && has_unit(c, Unit::kBuckets) && !trucks_drive_to(e.dest) &&
      excavator_releases_at(e.dest)) {
    put(c, {}, false);
    return;
  }
  apply_counts(e, c.counts, Kind::kDump);
  emit(e);
}

// Work no count changes (leveling a place, gathering, staying): a count other than
// "once" says something the plan would not do, so it is refused rather than dropped.
bool EventBuilder::counts_nothing(const Clause& c, const char* what) {
  for (const Count& n : c.counts) {
    if (n.n == 1 && !n.more) continue;
    fail("'" + c.text + "': '" + n.words + "' for " + what + " says nothing tandem can plan; it " +
         what + "s once");
    return false;
  }
  return true;
}

void EventBuilder::level(const Clause& c, const std::vector<std::string>& ids) {
  if (!counts_nothing(c, "level")) return;
  Event e;
  e.kind = Kind::kLevel;
  e.text = c.text;
  if (c.bed || !only_trucks(ids).empty()) {
    e.bed = true;
    e.machines = trucks_for(only_trucks(ids));
    if (!e.machines.empty()) e.machines.resize(1);
  } else {
    e.dest = place(c, {Prep::kAt, Prep::kNone, Prep::kTo, Prep::kInto}, {});
  }
  emit(e);
}

void EventBuilder::pose() {
  Event e;
  e.kind = Kind::kPose;
  e.machines = {excavator_};
  out_.events.push_back(e);
}

void EventBuilder::stay(const Clause& c, const std::vector<std::string>& ids) {
  const bool own = std::any_of(c.places.begin(), c.places.end(),
                               [](const PlaceRef& p) { return p.own_kind.has_value() || p.start; });
  if (own && ids.size() > 1) {
    for (const std::string& m : ids) stay(c, {m});  // "stay in their depots"
    return;
  }
  if (!counts_nothing(c, "stay")) return;
  Event e;
  e.kind = Kind::kStay;
  e.text = c.text;
  e.machines = ids;
  e.dest = place(c, {Prep::kAt, Prep::kNone, Prep::kTo}, ids);
  if (ids.empty()) {
    fail("'" + c.text + "': which machine stays?");
    return;
  }
  out_.events.push_back(e);
}

}  // namespace tandem::planner::offline::detail
