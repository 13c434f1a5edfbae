#include "planner/offline/interpreter.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "planner/offline/events.hpp"

namespace tandem::planner::offline {
namespace {

using Kind = Event::Kind;
using Step = TaskStep::Kind;
using site::PlaceKind;

// A truck's work being described: loads, and whether and where it carries them. The
// events of several clauses ("dig twice", "load the truck", "haul it in two trips")
// describe one haul until other work begins.
struct Haul {
  std::vector<std::string> trucks;
  bool distributive = false;
  std::optional<int> loads;
  bool loads_each = false;
  std::optional<int> trips;
  bool trips_each = false;
  std::optional<int> per_trip;
  std::string source;
  bool carry = false;
  std::string dest;
  bool dump = true;
  bool level_bed = false;
  std::string text;
};

class Interpreter {
 public:
  explicit Interpreter(const site::Site& site) : site_(site) {
    for (const site::Machine& m : site.machines) place_[m.id] = m.initial_place;
  }

  Interpretation run(const Reading& reading) {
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

 private:
  [[nodiscard]] bool ok() const { return out_.error.empty(); }
  void fail(const std::string& message) {
    if (out_.error.empty()) out_.error = message;
  }
  void note(const std::string& n) { out_.notes.push_back(n); }

  void add(Step kind, std::string machine = "", std::string place = "", int count = 1,
           std::string source = "") {
    TaskStep s;
    s.kind = kind;
    s.machine = std::move(machine);
    s.place = std::move(place);
    s.count = count;
    s.source = std::move(source);
    out_.task.steps.push_back(std::move(s));
  }

  std::string of_kind(PlaceKind kind) {
    if (auto name = first_place_of_kind(site_, kind)) return *name;
    fail("the site has no " + std::string(site::to_string(kind)));
    return "";
  }

  std::string excavator() {
    const auto all = site_.machines_of_type(site::MachineType::kExcavator);
    if (all.empty()) {
      fail("the site has no excavator");
      return "";
    }
    return all.front()->id;
  }

  bool forbidden(Kind kind, const std::string& machine, const std::string& place = "",
                 bool back = false) const {
    return std::any_of(forbids_.begin(), forbids_.end(), [&](const Event& f) {
      if (f.back && !back) return false;
      const bool who = f.machines.empty() || machine.empty() ||
                       std::find(f.machines.begin(), f.machines.end(), machine) != f.machines.end();
      // "anywhere else": every place but those named (an unknown place may be one).
      const bool where = !f.except.empty() ? place.empty() || !contains(f.except, place)
                                           : f.dest.empty() || place.empty() || f.dest == place;
      return f.forbidden == kind && who && where;
    });
  }

  // A dig source that is an excavation point is where the excavator stands to dig.
  std::string dig_source(const std::string& source) {
    const site::Place* p = site_.find_place(source);
    if (p == nullptr) return source;
    if (p->kind == PlaceKind::kExcavationPoint) {
      move_excavator(source);
      return "";
    }
    return source;
  }

  void move_excavator(const std::string& to) {
    const std::string ex = excavator();
    if (place_[ex] == to) return;
    add(Step::kMove, ex, to);
    previous_[ex] = place_[ex];
    place_[ex] = to;
  }

  // --- events ---
  void event(const Event& e) {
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

  struct PendingDig {
    int loads = 1;
    std::string source;
    std::string text;
  };

  void dig(const Event& e) {
    if (Haul* h = open_haul_for(e.machines); h != nullptr && e.into_trucks) {
      h->loads = h->loads.value_or(0) + e.loads.value_or(1);
      return;
    }
    if (!e.into_trucks) flush();
    const std::string source = dig_source(e.source);
    if (!e.dest.empty()) {
      release_at(e.dest, e.loads.value_or(1), source, e.text);
    } else if (e.into_trucks) {
      open_haul(e, source);
    } else {
      pending_ = PendingDig{e.loads.value_or(1), source, e.text};
    }
  }

  void release_at(const std::string& place, int loads, const std::string& source,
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
  }

  void put(const Event& e) {
    if (!e.into_trucks) {
      const std::optional<PendingDig> dug = pending_;
      flush_haul();
      pending_.reset();
      int loads = e.loads.value_or(dug ? dug->loads : 1);
      if (dug && e.loads && !e.anaphoric && *e.loads != dug->loads) {
        // "dig once and put two buckets at ...": the put says how many
        note("'" + e.text + "': " + std::to_string(*e.loads) + " buckets, as this clause says");
        loads = *e.loads;
      }
      const std::string source = !e.source.empty() ? dig_source(e.source) : dug ? dug->source : "";
      release_at(e.dest, loads, source, e.text);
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
      if (!h->carry && !e.anaphoric) {
        if (e.loads)
          h->loads = h->loads.value_or(pending_loads()) + *e.loads;
        else if (!h->loads)
          h->loads = 1;
        return;
      }
      if (!h->carry && e.anaphoric) return;
    }
    open_haul(e, e.source.empty() ? "" : dig_source(e.source));
  }

  int pending_loads() const { return pending_ ? pending_->loads : 0; }

  void open_haul(const Event& e, const std::string& source) {
    Haul h;
    h.trucks = e.machines;
    h.distributive = e.distributive;
    h.loads = e.loads;
    if (pending_ && (!e.loads || e.anaphoric)) h.loads = pending_->loads;
    h.source = !source.empty() ? source : pending_ ? pending_->source : "";
    pending_.reset();
    h.loads_each = e.loads_each;
    h.trips = e.trips;
    h.trips_each = e.trips_each;
    h.per_trip = e.per_trip;
    h.text = e.text;
    hauls_.push_back(std::move(h));
  }

  // The last haul of exactly these trucks, or of any of them if `any`.
  Haul* last_haul_for(const std::vector<std::string>& trucks, bool any = false) {
    for (auto it = hauls_.rbegin(); it != hauls_.rend(); ++it) {
      if (it->trucks == trucks) return &*it;
      if (any && std::any_of(trucks.begin(), trucks.end(),
                             [&](const std::string& t) { return contains(it->trucks, t); }))
        return &*it;
    }
    return nullptr;
  }
  // The same, while its trucks are still being loaded (no carry described yet).
  Haul* open_haul_for(const std::vector<std::string>& trucks, bool any = false) {
    Haul* h = last_haul_for(trucks, any);
    return h != nullptr && !h->carry ? h : nullptr;
  }

  void carry(const Event& e) {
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
    if (h == nullptr) {
      open_haul(e, e.source.empty() ? "" : dig_source(e.source));
      h = &hauls_.back();
      if (!e.loads && !e.trips && !e.per_trip && !h->loads && pending_loads() > 0)
        h->loads = pending_loads();
    } else {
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
    h->dump = dumps_at(h->dest, h->trucks);
    for (const std::string& t : h->trucks) {
      if (forbidden(Kind::kMove, t, h->dest)) {
        fail("'" + e.text + "': the instruction also says not to send " + t + " to " + h->dest);
      }
    }
  }

  // A loaded truck sent to a place that takes soil from trucks (a dumping site) dumps
  // there, unless the instruction forbids it.
  bool dumps_at(const std::string& place, const std::vector<std::string>& trucks) {
    const site::Place* p = site_.find_place(place);
    const bool dumping = p != nullptr && p->kind == PlaceKind::kDumpingSite;
    for (const std::string& t : trucks) {
      if (forbidden(Kind::kDump, t, place)) return false;
    }
    return dumping;
  }

  void move(const Event& e) {
    std::vector<std::string> carried;  // trucks whose haul this move already carries
    for (const std::string& m : e.machines) {
      if (!ok()) return;
      if (contains(carried, m)) continue;
      std::string to = e.dest;
      if (to.empty() && e.back) {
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
        approach_.push_back({m, hauls_.size()});  // to be loaded there, if a load follows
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

  // Whether an event carries a count of loads or trips (more than one trip).
  static bool counted(const Event& e) {
    return e.loads || e.per_trip || (e.trips && *e.trips != 1);
  }

  void dump(const Event& e) {
    for (const std::string& t : e.machines) {
      if (Haul* h = last_haul_for({t}, true); h != nullptr) {
        if (!h->carry) {
          Event c;
          c.kind = Kind::kCarry;
          c.machines = h->trucks;
          c.trucks_named = true;
          c.dest = e.dest;
          c.text = e.text;
          // "empty it at the dumping site twice", "... two buckets at a time": the trips.
          c.trips = e.trips;
          c.per_trip = e.per_trip;
          carry(c);
          h = last_haul_for({t}, true);
          if (forbidden(Kind::kDump, t, h->dest)) {
            fail("'" + e.text + "': the instruction also says not to dump");
            return;
          }
          h->dump = true;
        } else if (!e.dest.empty() && e.dest != h->dest) {
          if (h->trucks.size() == 1) {
            h->dest = e.dest;  // "... and dump at the temporary site"
          } else {
            dests_[t] = e.dest;  // "truck 2 dumps at the temporary site"
          }
          h->dump = true;
        } else {
          h->dump = true;
        }
        if (h->carry && (e.trips || e.per_trip) && (h->trips || h->per_trip) &&
            (h->trips != e.trips || h->per_trip != e.per_trip)) {
          fail("'" + e.text + "': the trips are counted twice, differently");
          return;
        }
        continue;
      }
      if (counted(e)) {
        fail("'" + e.text + "': " + t + " dumps what it carries once; the count says nothing " +
             "tandem can plan");
        return;
      }
      flush();
      // A truck the plan did not load dumps what it carries at the start, once; after a
      // dump it holds nothing until it is loaded again.
      if (emptied_.count(t)) {
        fail("'" + e.text + "': " + t +
             " has nothing left to dump (it dumped before and "
             "nothing loads it since)");
        return;
      }
      // Where it dumps must take soil (a truck may start loaded).
      const std::string at = e.dest.empty() ? place_[t] : e.dest;
      if (const site::Place* p = site_.find_place(at); p != nullptr && !p->accepts_soil) {
        fail("'" + e.text + "': " + t + " would dump at " + at + ", where the site takes no soil");
        return;
      }
      add(Step::kDumpAt, t, e.dest);
      emptied_.insert(t);
      place_[t] = e.dest.empty() ? place_[t] : e.dest;
    }
  }

  void level(const Event& e) {
    if (e.bed) {
      if (Haul* h = e.machines.empty() ? nullptr : open_haul_for({e.machines[0]}, true)) {
        h->level_bed = true;
        return;
      }
      flush();
      add(Step::kLevelBed, e.machines.empty() ? "" : e.machines.front());
      return;
    }
    flush();
    add(Step::kLevelPlace, "", e.dest.empty() ? of_kind(PlaceKind::kLevelingArea) : e.dest);
  }

  // --- hauls ---
  void flush() {
    flush_haul();
    if (pending_) {
      const std::string temporary = of_kind(PlaceKind::kTemporarySite);
      if (!ok()) return;
      note("'" + pending_->text + "' does not say where the soil goes: released at " + temporary);
      release_at(temporary, pending_->loads, pending_->source, pending_->text);
      pending_.reset();
    }
  }

  void flush_haul() {
    // In the order described: an approach with no load of its truck after it is a move,
    // written where it came among the hauls.
    const auto approaches_before = [&](std::size_t haul) {
      for (const auto& [t, before] : approach_) {
        if (before != haul || last_haul_for({t}, true) != nullptr) continue;
        add(Step::kMove, t, of_kind(PlaceKind::kLoadingSite));
        place_[t] = of_kind(PlaceKind::kLoadingSite);
      }
    };
    for (std::size_t k = 0; k < hauls_.size() && ok(); ++k) {
      approaches_before(k);
      expand(hauls_[k]);
    }
    approaches_before(hauls_.size());
    approach_.clear();
    hauls_.clear();
    dests_.clear();
  }

  // The truck of `trucks` whose payload takes the fewest buckets, or null when none
  // states one.
  const site::Machine* smallest_bed(const std::vector<std::string>& trucks) const {
    const site::Machine* smallest = nullptr;
    for (const std::string& t : trucks) {
      const site::Machine* m = site_.find_machine(t);
      const std::optional<int> cap = m ? site_.bed_buckets(*m) : std::nullopt;
      if (cap && (smallest == nullptr || *cap < *site_.bed_buckets(*smallest))) smallest = m;
    }
    return smallest;
  }

  // Loads per trip for `loads` buckets in `trips` trips of at most `per_trip`, each
  // within the payload of `truck` (the haul's smallest bed, when known).
  std::vector<int> trip_sizes(std::optional<int> loads, std::optional<int> trips,
                              std::optional<int> per_trip, bool carry, const std::string& text,
                              const site::Machine* truck) {
    for (const std::optional<int>* n : {&loads, &trips, &per_trip}) {
      if (*n && **n < 1) {
        fail("'" + text + "' asks for a count of " + std::to_string(**n) +
             ": a count must be at least one");
        return {};
      }
    }
    if (loads && trips && per_trip && *loads != *trips * *per_trip) {
      fail("'" + text + "': " + std::to_string(*loads) + " buckets are not " +
           std::to_string(*trips) + " trips of " + std::to_string(*per_trip));
      return {};
    }
    if (!loads && trips && per_trip) loads = *trips * *per_trip;
    if (!loads && trips) loads = *trips;  // a trip carries a bucket unless told more
    if (!loads) loads = per_trip.value_or(1);
    if (!trips && per_trip) trips = (*loads + *per_trip - 1) / *per_trip;
    // The payload's buckets; 0 when not known.
    const int cap = truck ? site_.bed_buckets(*truck).value_or(0) : 0;
    if (!trips && carry && cap > 0 && *loads > cap) {
      // As many trips as the payload needs, said.
      trips = (*loads + cap - 1) / cap;
      char why[200];
      std::snprintf(why, sizeof why,
                    "%d buckets in %d trips: %s carries at most %d buckets of %.1f m3 at %.1f "
                    "t/m3 (a payload of %.1f t)",
                    *loads, *trips, truck->id.c_str(), cap, site_.bucket_m3(),
                    site_.terrain.soil_density_t_m3.value_or(0), truck->payload_t.value_or(0));
      note(why);
    }
    if (!trips) trips = 1;
    if (!carry && *trips > 1 && !per_trip) trips = 1;
    if (*trips > *loads) {
      fail("'" + text + "': " + std::to_string(*trips) + " trips for " + std::to_string(*loads) +
           " buckets: a trip carries at least one");
      return {};
    }
    std::vector<int> sizes;
    for (int k = 0; k < *trips; ++k) {
      sizes.push_back(per_trip ? std::min(*per_trip, *loads - *per_trip * k)
                               : *loads / *trips + (k < *loads % *trips ? 1 : 0));
    }
    if (cap > 0 && sizes.front() > cap) {
      fail("'" + text + "': " + truck->id + " cannot take " + std::to_string(sizes.front()) +
           " buckets at once: " + site_.why_overloaded(*truck, sizes.front()) +
           (carry ? "; carry them in more trips" : ""));
      return {};
    }
    if (*loads % *trips != 0 && !per_trip) {
      std::string split;
      for (int s : sizes) split += (split.empty() ? "" : " + ") + std::to_string(s);
      note(std::to_string(*loads) + " buckets in " + std::to_string(*trips) + " trips: " + split);
    }
    return sizes;
  }

  void expand(const Haul& h) {
    if (h.trucks.empty()) {
      fail("'" + h.text + "': which dump truck?");
      return;
    }
    for (const std::string& t : h.trucks) {
      // A load is a put into the truck at the loading site ("never put soil on the
      // temporary site" does not forbid it).
      if (forbidden(Kind::kPut, t, of_kind(PlaceKind::kLoadingSite))) {
        fail("'" + h.text + "': the instruction also says not to load " + t);
        return;
      }
    }
    const std::size_t k = h.trucks.size();
    // Trips as (truck, loads), in the order they happen.
    std::vector<std::pair<std::string, int>> trips;
    if (h.distributive || h.loads_each) {
      // Each truck does the stated work: trips taken in turn.
      const std::vector<int> sizes =
          trip_sizes(h.loads, h.trips, h.per_trip, h.carry, h.text, smallest_bed(h.trucks));
      for (std::size_t r = 0; r < sizes.size(); ++r) {
        for (const std::string& t : h.trucks) trips.push_back({t, sizes[r]});
      }
    } else {
      std::optional<int> total_trips = h.trips;
      if (h.trips && h.trips_each) total_trips = *h.trips * static_cast<int>(k);
      if (k > 1 && !total_trips && !h.per_trip && h.carry) {
        total_trips = static_cast<int>(k);  // each truck one trip
      }
      if (k > 1 && !total_trips && !h.carry) total_trips = static_cast<int>(k);
      const std::vector<int> sizes =
          trip_sizes(h.loads, total_trips, h.per_trip, h.carry, h.text, smallest_bed(h.trucks));
      for (std::size_t r = 0; r < sizes.size(); ++r) trips.push_back({h.trucks[r % k], sizes[r]});
    }
    if (!ok()) return;
    for (const auto& [truck, loads] : trips) {
      add(Step::kLoad, truck, "", loads, h.source);
      emptied_.erase(truck);
      place_[truck] = of_kind(PlaceKind::kLoadingSite);
      if (h.level_bed) add(Step::kLevelBed, truck);
      if (!h.carry) continue;
      const std::string dest = dests_.count(truck) ? dests_[truck] : h.dest;
      if (h.dump || dests_.count(truck)) {
        add(Step::kTransport, truck, dest);
        emptied_.insert(truck);
      } else {
        add(Step::kMove, truck, dest);
      }
      previous_[truck] = place_[truck];
      place_[truck] = dest;
    }
  }

  void check_forbidden() {
    if (!ok()) return;
    for (const TaskStep& s : out_.task.steps) {
      const bool dig = s.kind == Step::kExcavateTo || s.kind == Step::kLoad;
      if (dig && forbidden(Kind::kDig, "")) {
        fail("the instruction says not to excavate, and asks for soil that must be dug");
        return;
      }
      if (s.kind == Step::kLevelBed || s.kind == Step::kLevelPlace) {
        if (forbidden(Kind::kLevel, s.machine)) {
          fail("the instruction both asks for and forbids leveling");
          return;
        }
      }
    }
  }

  static bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }

  const site::Site& site_;
  Interpretation out_;
  std::vector<Event> forbids_;
  std::vector<Haul> hauls_;  // described, not yet written as steps
  std::optional<PendingDig> pending_;
  // Trucks sent to the loading site, not yet loaded, with the number of hauls described
  // before them.
  std::vector<std::pair<std::string, std::size_t>> approach_;
  std::map<std::string, std::string> dests_;
  std::map<std::string, std::string> place_;
  std::map<std::string, std::string> previous_;
  std::set<std::string> emptied_;  // trucks that dumped and were not loaded since
};

}  // namespace

Interpretation interpret(const Reading& reading, const site::Site& site) {
  return Interpreter(site).run(reading);
}

}  // namespace tandem::planner::offline
