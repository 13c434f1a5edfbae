// A truck's dump: of the haul it is on (carried where the dump says when no carry said
// where), of the soil just dug, of buckets counted with it, or of what it carries from the
// start; never twice without a loading between.

#include <algorithm>

#include "planner/offline/interpreter_detail.hpp"

namespace tandem::planner::offline::detail {

bool Interpreter::counted(const Event& e) {
  return e.loads || e.per_trip || (e.trips && *e.trips != 1);
}

void Interpreter::dump(const Event& e) {
  for (const std::string& t : e.machines) {
    Haul* h = last_haul_for({t}, true);
    // "dump one bucket there with the truck, then do it again": a haul dumped already,
    // and this dump counts its own buckets: another haul.
    if (h != nullptr && h->carry && h->dump_said && e.loads && !e.anaphoric) h = nullptr;
    // "load each truck; truck 1 dumps at the dumping site": truck 1's own haul
    const bool all_dump =
        h != nullptr && std::all_of(h->trucks.begin(), h->trucks.end(),
                                    [&](const std::string& k) { return contains(e.machines, k); });
    if (h != nullptr && !h->carry && !all_dump && (h = own_haul(h, t, e.text)) == nullptr) return;
    if (h != nullptr) {
      h->dump_said = true;
      // "put three buckets in the truck and dump two of them": a bed tips all it holds.
      const bool one_load =
          !h->per_trip && !(h->trips && *h->trips > 1) && !e.per_trip && !(e.trips && *e.trips > 1);
      if (one_load && e.loads && *e.loads != h->loads.value_or(1)) {
        fail("'" + e.text + "': " + t + " dumps all it carries (" +
             std::to_string(h->loads.value_or(1)) + " buckets), not " + std::to_string(*e.loads));
        return;
      }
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
    // "dig two buckets and tip them at the dumping site with the truck": the truck dumps
    // the soil just dug (it was left on the temporary site, the truck empty); "dump one
    // bucket at the dumping site with the truck", nothing loaded before: a haul of that
    // many there.
    const bool dug_before = pending_ && pending_->loads > 0 && e.machines.size() == 1 && !e.loads;
    const bool counted_haul = e.loads && !e.trips && !e.per_trip;
    if ((dug_before || counted_haul) && !emptied_.count(t)) {
      Event haul = e;
      haul.kind = Kind::kCarry;
      haul.machines = {t};
      haul.trucks_named = true;
      carry(haul);
      if (!ok()) return;
      hauls_.back().dump_said = true;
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

}  // namespace tandem::planner::offline::detail
