// The hauls described, written as steps: loads split into trips within each truck's
// payload, each truck loaded, carried and dumped in the order the instruction gives.

#include <algorithm>
#include <cstdio>

#include "common/suggest.hpp"
#include "planner/offline/interpreter_detail.hpp"

namespace tandem::planner::offline::detail {

void Interpreter::flush() {
  flush_haul();
  if (pending_ && pending_->dug > 0) {
    // "dig three times but put one bucket into the truck": the rest has nowhere to go.
    fail("'" + pending_->put_text + "': " + std::to_string(pending_->dug) +
         " buckets are dug before it and it puts " +
         std::to_string(pending_->dug - pending_->loads) + "; say where the others go");
    pending_.reset();
  }
  if (pending_) {
    const std::string temporary = of_kind(PlaceKind::kTemporarySite);
    if (!ok()) return;
    note("'" + pending_->text + "' does not say where the soil goes: released at " + temporary);
    release_at(temporary, pending_->loads, pending_->source, pending_->text);
    pending_.reset();
  }
}

void Interpreter::flush_haul() {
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

const site::Machine* Interpreter::smallest_bed(const std::vector<std::string>& trucks) const {
  const site::Machine* smallest = nullptr;
  for (const std::string& t : trucks) {
    const site::Machine* m = site_.find_machine(t);
    const std::optional<int> cap = m ? site_.bed_buckets(*m) : std::nullopt;
    if (cap && (smallest == nullptr || *cap < *site_.bed_buckets(*smallest))) smallest = m;
  }
  return smallest;
}

std::vector<int> Interpreter::trip_sizes(std::optional<int> loads, std::optional<int> trips,
                                         std::optional<int> per_trip, bool carry,
                                         const std::string& text, const site::Machine* truck) {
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
    if (!even_trips_.empty()) {
      fail("'" + even_trips_ + "': " + std::to_string(*loads) + " buckets do not split evenly " +
           "into " + std::to_string(*trips) + " trips (" + split + ")");
      return {};
    }
    note(std::to_string(*loads) + " buckets in " + std::to_string(*trips) + " trips: " + split);
  }
  return sizes;
}

void Interpreter::expand(const Haul& h) {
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

void Interpreter::check_forbidden() {
  if (!ok()) return;
  int dug = 0;
  for (const TaskStep& s : out_.task.steps) {
    if (s.kind == Step::kExcavateTo || s.kind == Step::kLoad) dug += s.count;
  }
  for (const Event& f : forbids_) {
    for (const std::string& m : f.machines) {
      if (f.forbidden == Kind::kStay && place_[m] == f.dest) {
        fail("'" + f.text + "': the rest of the instruction leaves " + m + " at " + f.dest +
             "; say where it goes after");
        return;
      }
    }
    if (f.at_most && dug > *f.at_most) {
      fail("'" + f.text + "': the rest of the instruction digs " + std::to_string(dug) +
           " buckets, more than " + std::to_string(*f.at_most));
      return;
    }
  }
  // Where the excavator stands decides where it digs when a step names no source.
  const site::Machine* digger = site_.find_machine(excavator());
  std::string stand = digger != nullptr ? digger->initial_place : "";
  for (const TaskStep& s : out_.task.steps) {
    if (s.kind == Step::kMove && digger != nullptr && s.machine == digger->id) stand = s.place;
    const bool dig = s.kind == Step::kExcavateTo || s.kind == Step::kLoad;
    const std::string at = dig ? dig_place(site_, stand, s.source) : "";
    if (dig && forbidden(Kind::kDig, "", at)) {
      const bool there = std::any_of(forbids_.begin(), forbids_.end(), [&](const Event& f) {
        return f.forbidden == Kind::kDig && !f.dest.empty() && f.dest == at;
      });
      fail(there ? "the instruction says not to excavate at " + at + ", and asks for soil dug there"
                 : "the instruction says not to excavate, and asks for soil that must be dug");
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

std::optional<Interpreter::PendingDig> Interpreter::rest_after(const Event& e,
                                                               const PendingDig& dug) {
  if (!e.loads || e.anaphoric || *e.loads >= dug.loads) return std::nullopt;
  PendingDig rest = dug;
  rest.loads = dug.loads - *e.loads;
  if (rest.dug == 0) rest.dug = dug.loads;
  rest.put_text = e.text;
  return rest;
}

Haul* Interpreter::open_haul(const Event& e, const std::string& source) {
  const std::optional<PendingDig> rest = pending_ ? rest_after(e, *pending_) : std::nullopt;
  Haul h;
  h.trucks = e.machines;
  h.distributive = e.distributive;
  h.loads = e.loads;
  if (pending_ && (!e.loads || e.anaphoric)) h.loads = pending_->loads;
  h.source = !source.empty() ? source : pending_ ? pending_->source : "";
  pending_ = rest;
  h.loads_each = e.loads_each;
  h.trips = e.trips;
  h.trips_each = e.trips_each;
  h.per_trip = e.per_trip;
  h.text = e.text;
  hauls_.push_back(std::move(h));
  return &hauls_.back();
}

Haul* Interpreter::own_haul(Haul* h, const std::string& truck, const std::string& text) {
  if (h->trucks.size() <= 1) return h;
  if (!h->distributive) {
    fail("'" + text + "': the load before is shared by " + common::join(h->trucks) +
         "; say how many buckets each of them takes");
    return nullptr;
  }
  // One haul per truck, in the order they were loaded.
  const std::size_t at = static_cast<std::size_t>(h - hauls_.data());
  const Haul shared = *h;
  std::vector<Haul> each;
  std::size_t own = at;
  for (const std::string& t : shared.trucks) {
    if (t == truck) own = at + each.size();
    Haul one = shared;
    one.trucks = {t};
    one.distributive = false;
    each.push_back(std::move(one));
  }
  const auto where = hauls_.erase(hauls_.begin() + static_cast<std::ptrdiff_t>(at));
  hauls_.insert(where, each.begin(), each.end());
  return &hauls_[own];
}

std::string Interpreter::anaphoric_source(const Event& e) {
  if ((!e.anaphoric && !e.soil_again) || pending_ || !e.source.empty() || last_release_.empty())
    return "";
  const site::Place* p = site_.find_place(last_release_);
  if (p == nullptr || !p->records.count("excavate")) {
    fail("'" + e.text + "': the soil spoken of was put at " + last_release_ +
         ", where the excavator has no record to dig it back");
    return "";
  }
  if (e.loads && *e.loads > last_release_loads_) {
    fail("'" + e.text + "': " + std::to_string(*e.loads) + " buckets, and " +
         std::to_string(last_release_loads_) + " were put at " + last_release_);
    return "";
  }
  return last_release_;
}

void Interpreter::level(const Event& e) {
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

bool Interpreter::contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace tandem::planner::offline::detail
