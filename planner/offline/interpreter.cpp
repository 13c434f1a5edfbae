// Reads each event of the instruction into the task: digs, puts, carries, moves, dumps
// and leveling, each against where the machines stand and what the instruction forbids.

#include <algorithm>

#include "planner/offline/interpreter_detail.hpp"

namespace tandem::planner::offline {
namespace detail {

Interpretation Interpreter::run(const Reading& reading) {
  even_trips_ = reading.even_trips;
  EventList list = to_events(reading, site_);
  out_.notes = std::move(list.notes);
  if (!list.error.empty()) {
    out_.error = list.error;
    return std::move(out_);
  }
  for (const Event& e : list.events) {
    if (e.kind == Kind::kForbid) forbids_.push_back(e);
  }
  for (const Event& e : list.events) {
    if (!ok()) break;
    event(e);
  }
  flush();
  check_forbidden();
  return std::move(out_);
}

void Interpreter::fail(const std::string& message) {
  if (out_.error.empty()) out_.error = message;
}

void Interpreter::add(Step kind, std::string machine, std::string place, int count,
                      std::string source) {
  TaskStep s;
  s.kind = kind;
  s.machine = std::move(machine);
  s.place = std::move(place);
  s.count = count;
  s.source = std::move(source);
  out_.task.steps.push_back(std::move(s));
}

std::string Interpreter::of_kind(PlaceKind kind) {
  if (auto name = first_place_of_kind(site_, kind)) return *name;
  fail("the site has no " + std::string(site::to_string(kind)));
  return "";
}

std::string Interpreter::excavator() {
  const auto all = site_.machines_of_type(site::MachineType::kExcavator);
  if (all.empty()) {
    fail("the site has no excavator");
    return "";
  }
  return all.front()->id;
}

bool Interpreter::forbidden(Kind kind, const std::string& machine, const std::string& place,
                            bool back) const {
  return std::any_of(forbids_.begin(), forbids_.end(), [&](const Event& f) {
    if (f.at_most) return false;  // a bound, checked on the whole task
    if (f.back && !back) return false;
    const bool who = f.machines.empty() || machine.empty() ||
                     std::find(f.machines.begin(), f.machines.end(), machine) != f.machines.end();
    // "anywhere else": every place but those named (an unknown place may be one).
    const bool where = !f.except.empty() ? place.empty() || !contains(f.except, place)
                                         : f.dest.empty() || place.empty() || f.dest == place;
    return f.forbidden == kind && who && where;
  });
}

std::string Interpreter::dig_source(const std::string& source) {
  const site::Place* p = site_.find_place(source);
  if (p == nullptr) return source;
  if (p->kind == PlaceKind::kExcavationPoint) {
    move_excavator(source);
    return "";
  }
  return source;
}

void Interpreter::move_excavator(const std::string& to) {
  const std::string ex = excavator();
  if (place_[ex] == to) return;
  add(Step::kMove, ex, to);
  previous_[ex] = place_[ex];
  place_[ex] = to;
}

void Interpreter::event(const Event& e) {
  switch (e.kind) {
    case Kind::kDig:
      return dig(e);
    case Kind::kPut:
      return put(e);
    case Kind::kCarry:
      return carry(e);
    case Kind::kMove:
      return move(e);
    case Kind::kDump:
      return dump(e);
    case Kind::kLevel:
      return level(e);
    case Kind::kGather:
      flush();
      add(Step::kGather, "", e.dest.empty() ? of_kind(PlaceKind::kMound) : e.dest);
      return;
    case Kind::kPose:
      flush();
      add(Step::kInitialPose);
      return;
    case Kind::kStay:
      for (const std::string& m : e.machines) {
        flush();
        out_.stays.push_back({m, e.dest.empty() ? place_[m] : e.dest, e.text});
      }
      return;
    case Kind::kForbid:
      return;
  }
}

void Interpreter::dig(const Event& e) {
  if (Haul* h = open_haul_for(e.machines); h != nullptr && e.into_trucks) {
    h->loads = h->loads.value_or(0) + e.loads.value_or(1);
    return;
  }
  const std::string source = dig_source(e.source);
  // "dig a bucket, then another, and drop both there": more of the soil not put yet
  if (!e.into_trucks && e.dest.empty() && pending_ && pending_->dug == 0 &&
      pending_->source == source && hauls_.empty()) {
    pending_->loads += e.loads.value_or(1);
    return;
  }
  // Soil dug before this and not all put anywhere yet is not this dig's soil.
  if (!e.into_trucks || (pending_ && pending_->dug > 0)) flush();
  if (!e.dest.empty()) {
    release_at(e.dest, e.loads.value_or(1), source, e.text);
  } else if (e.into_trucks) {
    open_haul(e, source);
  } else {
    pending_ = PendingDig{e.loads.value_or(1), source, e.text, 0, ""};
  }
}

void Interpreter::release_at(const std::string& place, int loads, const std::string& source,
                             const std::string& text) {
  // "do not put anything on the temporary site": a forbid of no machine, at this place
  const bool forbids = std::any_of(forbids_.begin(), forbids_.end(), [&](const Event& f) {
    return f.forbidden == Kind::kPut && f.machines.empty() && (f.dest.empty() || f.dest == place);
  });
  if (forbids) {
    fail("'" + text + "': the instruction also says not to put soil at " + place);
    return;
  }
  add(Step::kExcavateTo, "", place, loads, source);
  last_release_ = place;
  last_release_loads_ = loads;
}

void Interpreter::put(const Event& e) {
  if (e.rest && (!pending_ || pending_->loads <= 0)) {
    // "the rest" with nothing dug and left over: not a bucket guessed
    fail("'" + e.text + "': the rest of what? no soil dug before it is left over; say how many");
    return;
  }
  if (!e.into_trucks) {
    const std::optional<PendingDig> dug = pending_;
    flush_haul();
    pending_.reset();
    int loads = e.loads.value_or(dug ? dug->loads : 1);
    const std::optional<PendingDig> rest = dug ? rest_after(e, *dug) : std::nullopt;
    if (!rest && dug && e.loads && !e.anaphoric && *e.loads != dug->loads) {
      // "dig once and put two buckets at ...": the put says how many
      note("'" + e.text + "': " + std::to_string(*e.loads) + " buckets, as this clause says");
      loads = *e.loads;
    }
    std::string source = !e.source.empty() ? dig_source(e.source) : dug ? dug->source : "";
    if (const std::string back = anaphoric_source(e); !back.empty()) source = back;
    if (!ok()) return;
    release_at(e.dest, loads, source, e.text);
    pending_ = rest;
    return;
  }
  // Into trucks. More for the truck being loaded ("put another one in it"), the count
  // per trip of a haul already described ("loading the truck twice per trip"), or a
  // new haul.
  if (Haul* h = last_haul_for(e.machines); h != nullptr) {
    if (e.per_trip && !e.loads && !h->per_trip) {
      h->per_trip = e.per_trip;
      return;
    }
    if (!h->carry && e.part && !pending_) {
      // "load three buckets, but only two of them into the truck": they are in it already
      fail("'" + e.text + "': the " + std::to_string(h->loads.value_or(1)) +
           " buckets before it are loaded already; say how many the truck takes");
      return;
    }
    if (!h->carry && !e.anaphoric) {
      // A load not counted is one bucket more: "load the truck, load it again" is two.
      h->loads = h->loads.value_or(std::max(1, pending_loads())) + e.loads.value_or(1);
      return;
    }
    if (!h->carry && e.anaphoric) return;
  }
  const std::string back = anaphoric_source(e);
  if (!ok()) return;
  if (!back.empty()) {
    Event again = e;  // all of it, unless counted
    if (!again.loads) again.loads = last_release_loads_;
    open_haul(again, back);
    return;
  }
  open_haul(e, e.source.empty() ? "" : dig_source(e.source));
}

Haul* Interpreter::last_haul_for(const std::vector<std::string>& trucks, bool any) {
  for (auto it = hauls_.rbegin(); it != hauls_.rend(); ++it) {
    if (it->trucks == trucks) return &*it;
    if (any && std::any_of(trucks.begin(), trucks.end(),
                           [&](const std::string& t) { return contains(it->trucks, t); }))
      return &*it;
  }
  return nullptr;
}

Haul* Interpreter::open_haul_for(const std::vector<std::string>& trucks, bool any) {
  Haul* h = last_haul_for(trucks, any);
  return h != nullptr && !h->carry ? h : nullptr;
}

void Interpreter::carry(const Event& e) {
  Haul* h = nullptr;
  if (!e.trucks_named) {
    h = hauls_.empty() || hauls_.back().carry ? nullptr : &hauls_.back();
  } else {
    h = open_haul_for(e.machines);
  }
  // "both go to the dumping site" after each was loaded on its own: every one of them.
  if (h == nullptr && e.trucks_named && e.machines.size() > 1 && !e.loads && !e.trips) {
    bool all = true;
    for (const std::string& t : e.machines) all = all && open_haul_for({t}) != nullptr;
    if (all) {
      for (const std::string& t : e.machines) {
        Event one = e;
        one.machines = {t};
        carry(one);
      }
      return;
    }
  }
  if (h == nullptr && e.anaphoric && !e.loads) {
    // "... the truck can take them in two runs": how the haul said before goes
    if (Haul* done = last_haul_for(e.machines); done != nullptr && done->carry) {
      if (e.trips) {
        done->trips = e.trips;
        done->trips_each = e.trips_each;
      }
      if (e.per_trip) done->per_trip = e.per_trip;
      if (!e.dest.empty() && e.dest != done->dest) {
        fail("'" + e.text + "': the soil it takes was sent to " + done->dest + " before");
      }
      return;
    }
  }
  if (h == nullptr) {
    h = open_haul(e, e.source.empty() ? "" : dig_source(e.source));
    if (h == nullptr || !ok()) return;
    if (!e.loads && !e.trips && !e.per_trip && !h->loads && pending_loads() > 0)
      h->loads = pending_loads();
  } else {
    if (e.own_soil) {
      fail("'" + e.text +
           "': more soil than the truck is being loaded with, to a place only a "
           "truck takes soil to; say which truck takes it, and when");
      return;
    }
    if (e.loads && h->loads && *e.loads != *h->loads && !e.anaphoric && !e.part) {
      // "load one bucket into the truck and haul three to the dumping site"
      fail("'" + e.text + "': " + std::to_string(*e.loads) +
           " buckets, but the truck is loaded with " + std::to_string(*h->loads) +
           "; say how many it takes");
      return;
    }
    if (e.loads && !h->loads) h->loads = e.loads;
    if (e.trips) {
      h->trips = e.trips;
      h->trips_each = e.trips_each;
    }
    if (e.per_trip) h->per_trip = e.per_trip;
    if (e.distributive) h->distributive = true;
  }
  h->carry = true;
  h->dest = e.dest.empty() ? of_kind(PlaceKind::kDumpingSite) : e.dest;
  if (e.dest.empty() && ok()) note("'" + e.text + "' does not say where: to " + h->dest);
  h->dump = dumps_at(h->dest, h->trucks);
  for (const std::string& t : h->trucks) {
    if (forbidden(Kind::kMove, t, h->dest)) {
      fail("'" + e.text + "': the instruction also says not to send " + t + " to " + h->dest);
    }
  }
}

bool Interpreter::dumps_at(const std::string& place, const std::vector<std::string>& trucks) {
  const site::Place* p = site_.find_place(place);
  const bool dumping = p != nullptr && p->kind == PlaceKind::kDumpingSite;
  for (const std::string& t : trucks) {
    if (forbidden(Kind::kDump, t, place)) return false;
  }
  return dumping;
}

void Interpreter::move(const Event& e) {
  std::vector<std::string> carried;  // trucks whose haul this move already carries
  for (const std::string& m : e.machines) {
    if (!ok()) return;
    if (contains(carried, m)) continue;
    std::string to = e.dest;
    if (to.empty() && e.back) {
      // "haul it there and come back": back from where the trips described end
      if (open_haul_for({m}, true) == nullptr && last_haul_for({m}, true) != nullptr) flush();
      to = previous_.count(m) ? previous_[m] : site_.find_machine(m)->initial_place;
    }
    const site::Machine* machine = site_.find_machine(m);
    if (machine == nullptr) continue;
    if (machine->type == site::MachineType::kExcavator) {
      flush();
      move_excavator(to);
      continue;
    }
    if (forbidden(Kind::kMove, m, to, e.back)) {
      fail("'" + e.text + "': the instruction also says not to move " + m);
      return;
    }
    const site::Place* p = site_.find_place(to);
    if (open_haul_for({m}, true) == nullptr && last_haul_for({m}, true) != nullptr) {
      flush();  // after the trips described: "haul it there and bring it back"
    }
    if (Haul* h = open_haul_for({m}, true); h != nullptr) {
      if (p != nullptr && p->kind == PlaceKind::kLoadingSite) continue;  // on its way to load
      const bool all_go =
          std::all_of(h->trucks.begin(), h->trucks.end(),
                      [&](const std::string& t) { return contains(e.machines, t); });
      if (!all_go && (h = own_haul(h, m, e.text)) == nullptr) return;
      if (p != nullptr && p->accepts_soil && p->kind != PlaceKind::kParking) {
        Event c;
        c.kind = Kind::kCarry;
        c.machines = h->trucks;
        c.dest = to;
        c.trucks_named = true;
        c.text = e.text;
        c.loads = e.loads;
        c.trips = e.trips;
        c.trips_each = e.trips_each;
        c.per_trip = e.per_trip;
        carried.insert(carried.end(), h->trucks.begin(), h->trucks.end());
        carry(c);
        continue;
      }
    }
    if (p != nullptr && p->kind == PlaceKind::kLoadingSite) {
      if (counted(e)) {
        // "send it back for two more": what becomes of them is not said.
        fail("'" + e.text + "': " + m + (e.back ? " goes back to " : " goes to ") + to +
             "; say what is done with the " +
             "buckets counted there (load them, and haul them where)");
        return;
      }
      approach_.push_back({m, hauls_.size()});  // to be loaded there, if a load follows
      continue;
    }
    if (e.loads && p != nullptr && p->accepts_soil && p->kind != PlaceKind::kParking) {
      // "dump truck 2 goes to the dumping site with a bucket": it hauls that many there.
      Event c = e;
      c.kind = Kind::kCarry;
      c.machines = {m};
      c.dest = to;
      c.trucks_named = true;
      carried.push_back(m);
      carry(c);
      continue;
    }
    if (counted(e)) {
      fail("'" + e.text + "': " + m + " carries nothing there, so the count says nothing " +
           "tandem can plan");
      return;
    }
    flush();
    add(Step::kMove, m, to);
    previous_[m] = place_[m];
    place_[m] = to;
  }
}

}  // namespace detail

Interpretation interpret(const Reading& reading, const site::Site& site) {
  return detail::Interpreter(site).run(reading);
}

}  // namespace tandem::planner::offline
