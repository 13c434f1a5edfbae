// Counts applied to an event: buckets, trips, times, "each", "per trip", "per truck",
// "more", "in total", limits; two counts for one piece of work that disagree are
// refused, never one of them dropped.

#include <algorithm>
#include <string>

#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

// --- counts ---
void EventBuilder::apply_counts(Event& e, const std::vector<Count>& counts, Kind kind) {
  bool repeated = false;  // a carry counted in times: "send two buckets there twice"
  for (const Count& n : counts) {
    // "at most two buckets per trip": a limit on each trip of a haul whose buckets are
    // counted; anything else bounded says nothing of how many.
    const bool counted = e.loads || std::any_of(counts.begin(), counts.end(), [](const Count& k) {
                           return !k.bound && k.unit == Unit::kBuckets && !k.per_trip;
                         });
    if (n.bound && !(n.per_trip && n.unit != Unit::kTrips && counted)) {
      fail("'" + e.text + "': '" + n.words + "' is a limit; say how many buckets" +
           (n.per_trip ? " in all" : ""));
      return;
    }
    // "put another one in it", "dig again into the truck": one more load; "one bucket
    // and two more": as many more as counted before it in the clause
    const bool counted_before =
        &n != &counts.front() && e.loads &&
        std::any_of(counts.begin(), counts.begin() + (&n - counts.data()),
                    [](const Count& k) { return !k.more && k.unit == Unit::kBuckets; });
    if (n.more && (kind == Kind::kPut || kind == Kind::kDig || kind == Kind::kCarry) &&
        n.unit != Unit::kTrips && n.unit != Unit::kTimes && counted_before) {
      e.loads = *e.loads + n.n;
      continue;
    }
    if (n.more && (kind == Kind::kPut || kind == Kind::kDig) && n.unit != Unit::kTrips) {
      e.loads = n.n;
      continue;
    }
    // "haul two more buckets there", "back for two more", "two more trips": this work's
    // own count; "again", "once more" repeat, read where the work is repeated.
    if (n.more && n.unit == Unit::kTrips) {
      e.trips = n.n;
      continue;
    }
    if (n.more && (n.unit == Unit::kBuckets || (n.unit == Unit::kNone && n.n != 1))) {
      e.loads = n.n;
      continue;
    }
    if (n.more) continue;
    e.part = e.part || n.part;
    // "four buckets to the dumping site, two per truck": a share each, which must make
    // the count before it
    if (n.per_machine) {
      const int all = n.n * static_cast<int>(std::max<std::size_t>(1, e.machines.size()));
      if (e.loads && !e.loads_each && all != *e.loads) {
        fail("'" + e.text + "': '" + n.words + "' for " + std::to_string(e.machines.size()) +
             " trucks is " + std::to_string(all) + " buckets, not " + std::to_string(*e.loads));
        return;
      }
      e.loads = n.n;
      e.loads_each = e.machines.size() > 1;
      e.distributive = e.distributive || e.machines.size() > 1;
      continue;
    }
    if (n.per_trip) {
      e.per_trip = n.n;
      continue;
    }
    // "load the trucks with three buckets in total": shared among them, not each
    if (n.total && n.unit != Unit::kTrips && e.machines.size() > 1) {
      e.distributive = false;
      e.loads_each = false;
    }
    switch (n.unit) {
      case Unit::kTrips:
        e.trips = n.n;
        e.trips_each = n.each;
        break;
      case Unit::kBuckets:
        if (n.each && e.trips) {
          e.per_trip = n.n;  // "two trips with two buckets each"
        } else if (n.each && (kind == Kind::kPut || kind == Kind::kDig) && !e.into_trucks &&
                   e.machines.empty() && !e.dest.empty()) {
          // "put one bucket at the temporary site. Two buckets each.": each of what?
          fail("'" + e.text + "': '" + n.words + "' for soil put at " + e.dest +
               ": each of what? say how many buckets in all");
          return;
        } else if (n.each && e.loads && !e.trips) {
          // "three loads, one bucket each": each load a trip of one bucket
          e.trips = e.loads;
          e.per_trip = n.n;
          e.loads.reset();
        } else {
          // "dig 2 buckets and 1 bucket": two counts for one piece of work, neither
          // of which may be dropped in silence.
          // "haul one bucket there. Three buckets in total.": more trips, or one bigger?
          if (e.loads && *e.loads != n.n && n.total && e.machines.size() <= 1 && !e.times &&
              !e.anaphoric) {
            fail("'" + e.text + "': " + std::to_string(*e.loads) + " buckets, and " +
                 std::to_string(n.n) + " in total; say how many trips");
            return;
          }
          if (e.loads && *e.loads != n.n && !n.anaphoric && !e.anaphoric && !n.total && !e.times) {
            fail("'" + e.text + "': " + std::to_string(*e.loads) + " and " + std::to_string(n.n) +
                 " buckets for one piece of work; say how many in all");
            return;
          }
          // "three times, two buckets": that many each time
          e.loads = e.times ? n.n * *e.times : n.n;
          e.loads_each = n.each;
          e.anaphoric = n.anaphoric;
        }
        break;
      case Unit::kTimes:
      case Unit::kNone:
        if (kind == Kind::kDump && n.unit == Unit::kTimes) {
          e.trips = n.n;  // "empty it at the dumping site twice": two dumps, two trips
        } else if (kind == Kind::kCarry) {
          if (n.unit == Unit::kNone && !e.trips) {
            e.loads = n.n;  // "carry one", "bring two": buckets
            e.loads_each = n.each;
          } else {
            e.trips = n.n;
            repeated = n.unit == Unit::kTimes;
          }
        } else if (n.unit == Unit::kTimes && e.loads && !e.times && !e.anaphoric) {
          e.times = n.n;  // "put two buckets there twice": two each time, four in all
          e.loads = *e.loads * n.n;
        } else {
          e.loads = n.n;
          if (n.unit == Unit::kTimes) e.times = n.n;
          e.loads_each = n.each;
          e.anaphoric = n.anaphoric;
        }
        break;
    }
  }
  // "send two buckets to the dumping site twice" does it twice: two buckets each time,
  // not two in all ("in two trips" splits a total; "twice" repeats).
  if (repeated && e.loads && !e.per_trip && !e.loads_each && !e.anaphoric) {
    e.per_trip = *e.loads;
    e.loads.reset();
  }
}

}  // namespace tandem::planner::offline::detail
