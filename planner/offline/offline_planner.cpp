#include "planner/offline/offline_planner.hpp"

#include <algorithm>
#include <map>

#include "planner/offline/instruction_reader.hpp"
#include "planner/sync/task.hpp"

namespace tandem::planner {
namespace {

using site::MachineType;
using site::PlaceKind;
using Kind = TaskStep::Kind;

// Where the reading goes: the task, and the first thing that stops it.
struct TaskWriter {
  const site::Site& site;
  Task task;
  std::string error;

  [[nodiscard]] bool ok() const { return error.empty(); }
  void fail(const std::string& message) {
    if (error.empty()) error = message;
  }
  void add(TaskStep::Kind kind, std::string machine = "", std::string place = "", int count = 1) {
    if (ok()) task.steps.push_back({kind, std::move(machine), std::move(place), count});
  }
  // The site's excavator; fails when it has none.
  std::string excavator() {
    const auto all = site.machines_of_type(MachineType::kExcavator);
    if (all.empty()) {
      fail("the site has no excavator");
      return "";
    }
    return all.front()->id;
  }
  // The first place of this kind; fails when the site has none.
  std::string place_of_kind(PlaceKind kind) {
    if (auto name = first_place_of_kind(site, kind)) return *name;
    fail("the site has no " + std::string(site::to_string(kind)));
    return "";
  }
};

bool has(const Clause& c, Verb v) {
  return std::find(c.verbs.begin(), c.verbs.end(), v) != c.verbs.end();
}

// The place a clause names of one of `kinds`, or empty.
std::string place_in(const Clause& c, const site::Site& site,
                     std::initializer_list<PlaceKind> kinds) {
  for (const std::string& name : c.places) {
    const site::Place* p = site.find_place(name);
    if (p != nullptr && std::find(kinds.begin(), kinds.end(), p->kind) != kinds.end()) return name;
  }
  return "";
}

// The trucks a clause is about: those it names, else the one truck of the site, else
// the truck the instruction spoke of last.
std::vector<std::string> trucks_of(const Clause& c, const site::Site& site,
                                   const std::vector<std::string>& last) {
  if (!c.trucks.empty()) return c.trucks;
  if (!last.empty()) return last;
  const auto all = site.machines_of_type(MachineType::kDumpTruck);
  if (all.size() == 1) return {all.front()->id};
  return {};
}

// The first count of zero in a clause, named as the instruction put it ("0 trips"),
// or empty. A count of zero is no work to plan, and reading on would divide by it.
std::string zero_count(const Clause& c) {
  if (c.count && *c.count < 1) return std::to_string(*c.count) + " times";
  if (c.total && *c.total < 1) return "a total of " + std::to_string(*c.total) + " times";
  if (c.per_trip && *c.per_trip < 1) return std::to_string(*c.per_trip) + " loads per trip";
  if (c.trips && *c.trips < 1) return std::to_string(*c.trips) + " trips";
  if (c.buckets && *c.buckets < 1) return std::to_string(*c.buckets) + " buckets";
  return "";
}

}  // namespace

OfflinePlan plan_offline(std::string_view instruction, const site::Site& site) {
  OfflinePlan out;
  ReadResult read = read_instruction(instruction, site);
  // "Excavate once and load the soil at the temporary site": the load is where the
  // excavated soil goes, not a second excavation. Merge such pairs.
  for (std::size_t k = 0; k + 1 < read.clauses.size(); ++k) {
    Clause& a = read.clauses[k];
    const Clause& b = read.clauses[k + 1];
    if (has(a, Verb::kExcavate) && !has(a, Verb::kLoad) && has(b, Verb::kLoad) &&
        !has(b, Verb::kExcavate)) {
      for (Verb v : b.verbs) {
        if (!has(a, v)) a.verbs.push_back(v);
      }
      a.places.insert(a.places.end(), b.places.begin(), b.places.end());
      a.trucks.insert(a.trucks.end(), b.trucks.begin(), b.trucks.end());
      if (!a.count) a.count = b.count;
      if (!a.total) a.total = b.total;
      if (!a.per_trip) a.per_trip = b.per_trip;
      read.clauses.erase(read.clauses.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    }
  }
  if (!read.unknown_words.empty()) {
    std::string quoted;
    for (const std::string& w : read.unknown_words)
      quoted += (quoted.empty() ? "'" : ", '") + w + "'";
    out.diagnostics.push_back({common::Severity::kError, "instruction", 0, 0, "",
                               "could not place the words " + quoted +
                                   " (no verb, machine, place or count of the site means that)"});
    return out;
  }
  for (const Clause& c : read.clauses) {
    if (const std::string zero = zero_count(c); !zero.empty()) {
      out.diagnostics.push_back(
          {common::Severity::kError, "instruction", 0, 0, "",
           "the instruction asks for " + zero + ": a count must be at least one"});
      return out;
    }
  }
  const bool mentions_truck = std::any_of(
      read.clauses.begin(), read.clauses.end(),
      [](const Clause& c) { return !c.trucks.empty() || c.truck_bed || has(c, Verb::kTransport); });
  TaskWriter writer{site, {}, ""};
  std::vector<std::string> last_trucks;
  // A move: to an excavation point (or with the excavator named) it is the
  // excavator's; otherwise the trucks'.
  const auto move_to = [&](const Clause& c, const std::vector<std::string>& trucks) {
    if (c.places.empty()) {
      writer.fail("a move with no destination the site knows");
      return;
    }
    const std::string& to = c.places.back();
    if (site.find_place(to)->kind == PlaceKind::kExcavationPoint ||
        (c.excavator && c.trucks.empty())) {
      writer.add(Kind::kMove, writer.excavator(), to);
    } else {
      for (const std::string& t : trucks) writer.add(Kind::kMove, t, to);
    }
  };
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < read.clauses.size(); ++k) todo.push_back(k);
  std::vector<std::size_t> consumed;  // clauses another clause has taken in
  for (std::size_t step = 0; step < todo.size() && writer.ok(); ++step) {
    const std::size_t k = todo[step];
    if (std::find(consumed.begin(), consumed.end(), k) != consumed.end()) continue;
    const Clause& c = read.clauses[k];
    if (c.truck_unspecified && c.trucks.empty() && last_trucks.empty()) {
      writer.fail("the instruction does not say which dump truck (the site has " +
                  std::to_string(site.machines_of_type(MachineType::kDumpTruck).size()) +
                  "): name it, as 'dump truck 1', 'the second truck' or 'each of the trucks'");
      break;
    }
    const std::vector<std::string> trucks = trucks_of(c, site, last_trucks);
    const bool work = has(c, Verb::kExcavate) || has(c, Verb::kLoad) || has(c, Verb::kTransport) ||
                      has(c, Verb::kDump) || has(c, Verb::kLevel) || has(c, Verb::kGather);
    if (has(c, Verb::kRepeat) && !work) {
      // "move to another excavation point and repeat the same sequence once": the
      // move first, then the work of the clauses before this one, again.
      if (has(c, Verb::kMove) && !c.places.empty()) move_to(c, trucks);
      std::vector<std::size_t> again;
      for (int n = 0; n < c.count.value_or(1); ++n) {
        for (std::size_t r = 0; r < k; ++r) {
          const Clause& before = read.clauses[r];
          const bool only_moves = has(before, Verb::kMove) && before.verbs.size() == 1;
          if (!only_moves && !has(before, Verb::kRepeat)) again.push_back(r);
        }
      }
      todo.insert(todo.begin() + static_cast<std::ptrdiff_t>(step) + 1, again.begin(), again.end());
      continue;
    }
    if (!c.trucks.empty()) last_trucks = c.trucks;
    // "Move to excavation point 2 and dig there": the move comes first.
    if (work && has(c, Verb::kMove)) {
      const std::string point = place_in(c, site, {PlaceKind::kExcavationPoint});
      if (!point.empty()) writer.add(Kind::kMove, writer.excavator(), point);
    }
    const int times = c.count.value_or(1);
    const std::string dest =
        place_in(c, site,
                 {PlaceKind::kDumpingSite, PlaceKind::kTemporarySite, PlaceKind::kParking,
                  PlaceKind::kLoadingSite, PlaceKind::kLevelingArea, PlaceKind::kMound});
    const bool excavate = has(c, Verb::kExcavate);
    const bool load = has(c, Verb::kLoad);
    const bool carry = has(c, Verb::kTransport);
    const bool dump = has(c, Verb::kDump);
    // "Transport soil three times": carrying so often means loading each time.
    const bool counted_carry = carry && (c.count || c.total || c.trips);
    if ((excavate || load || counted_carry) && (carry || mentions_truck) && !trucks.empty() &&
        place_in(c, site, {PlaceKind::kTemporarySite}).empty()) {
      // Truck work: loads, then (if asked) trips to the destination. "Load the truck
      // three times and haul it in one trip": the count is of loads in that trip; "with
      // two buckets of soil": two loads, in one trip unless a per-trip count says more.
      const int loads = c.buckets.value_or(times);
      int trips = c.trips ? *c.trips : c.buckets ? 1 : c.total.value_or(times);
      int per_trip = c.per_trip.value_or(c.trips ? std::max(1, loads / *c.trips) : 1);
      // "Excavate twice into the truck and deliver the soil": two loads, one trip.
      const bool loads_counted = c.buckets || !(carry || dump) || (c.count_of_loads && !c.total);
      if (loads_counted && !c.trips) {
        // Loads with no trip in the clause ("load the truck twice, then send it") are
        // one visit.
        per_trip = c.per_trip.value_or(loads);
        trips = std::max(1, loads / per_trip);
      }
      // "N loads per trip" may come in a later sentence; that sentence says no more.
      for (std::size_t n = k + 1; n < read.clauses.size() && !c.per_trip; ++n) {
        if (read.clauses[n].per_trip) {
          per_trip = *read.clauses[n].per_trip;
          consumed.push_back(n);
          break;
        }
      }
      // "Load each of the two trucks twice": each truck once, loaded that many times.
      const bool each_truck_once = !c.total && !c.trips && trucks.size() > 1;
      if (each_truck_once && !c.per_trip && !c.buckets) per_trip = times;
      const int rounds = each_truck_once ? static_cast<int>(trucks.size()) : trips;
      for (int r = 0; r < rounds && writer.ok(); ++r) {
        const std::string& t = trucks[static_cast<std::size_t>(r) % trucks.size()];
        writer.add(Kind::kLoad, t, "", per_trip);
        if (carry || dump) {
          writer.add(Kind::kTransport, t,
                     place_in(c, site, {PlaceKind::kDumpingSite, PlaceKind::kTemporarySite}));
        }
      }
    } else if (excavate || (load && !dest.empty())) {
      // Soil goes somewhere other than where it is dug ("dig at the mound and put it at
      // the temporary site").
      const std::string to =
          place_in(c, site,
                   {PlaceKind::kTemporarySite, PlaceKind::kDumpingSite, PlaceKind::kParking,
                    PlaceKind::kLoadingSite, PlaceKind::kLevelingArea});
      writer.add(Kind::kExcavateTo, "",
                 to.empty() ? writer.place_of_kind(PlaceKind::kTemporarySite) : to, times);
      if (c.initial_pose) writer.add(Kind::kInitialPose);
    } else if (carry) {
      for (const std::string& t : trucks) writer.add(Kind::kTransport, t, dest);
    } else if (dump) {
      for (const std::string& t : trucks) writer.add(Kind::kDumpAt, t, dest);
    } else if (has(c, Verb::kLevel)) {
      if (c.truck_bed && !trucks.empty()) {
        writer.add(Kind::kLevelBed, trucks.front());
      } else {
        writer.add(Kind::kLevelPlace, "", dest.empty() ? "leveling_area" : dest);
      }
    } else if (has(c, Verb::kGather)) {
      writer.add(Kind::kGather, "", dest.empty() ? "mound" : dest);
    } else if ((has(c, Verb::kReturn) || has(c, Verb::kMove)) && c.initial_pose) {
      writer.add(Kind::kInitialPose);
    } else if (has(c, Verb::kMove) || has(c, Verb::kReturn)) {
      const std::string to = c.places.empty() ? "" : c.places.back();
      if (to.empty()) {
        writer.fail("'" + c.text + "': move where?");
      } else if (site.find_place(to)->kind == PlaceKind::kExcavationPoint ||
                 (c.excavator && c.trucks.empty())) {
        writer.add(Kind::kMove, writer.excavator(), to);
      } else {
        for (const std::string& t : trucks) writer.add(Kind::kMove, t, to);
      }
    }
  }
  if (!writer.ok()) {
    out.diagnostics.push_back({common::Severity::kError, "instruction", 0, 0, "", writer.error});
    return out;
  }
  CoordinatedPlan plan = coordinate(writer.task, site);
  if (!plan.sequence) {
    out.diagnostics.push_back({common::Severity::kError, "instruction", 0, 0, "", plan.error});
    return out;
  }
  out.sequence = std::move(plan.sequence);
  if (out.sequence->steps.empty()) {
    out.diagnostics.push_back({common::Severity::kError, "instruction", 0, 0, "",
                               "found no action to plan in the instruction"});
    out.sequence.reset();
  }
  return out;
}

}  // namespace tandem::planner
