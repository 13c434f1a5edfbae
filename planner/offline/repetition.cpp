// Repetition: "repeat this", "do it again", "N more times", "three times" alone, and
// "do the same for dump truck 2": the events of the work repeated, copied (with the
// machines substituted).

#include <algorithm>

#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

// --- repetition ---
// Whether the clause repeats work ("repeat this", "do it again", "again", "three
// times" alone); if so, the events are copied.
bool EventBuilder::repeat_by_counts(const Clause& c) {
  const bool more =
      std::any_of(c.counts.begin(), c.counts.end(), [](const Count& n) { return n.more; });
  const bool times = std::all_of(c.counts.begin(), c.counts.end(), [](const Count& n) {
    return n.unit == Unit::kTimes && !n.per_trip;
  });
  if (!more && !(times && (c.comma_start || c.sentence_start))) return false;
  if (more && more_of_the_same(c)) return true;
  if (more) {
    const auto [begin, end] = repeated_unit();
    repeat(c, begin, end, additional(c, true), {});
  } else {
    // "Excavate at the mound and put the soil there, three times": the sentence's
    // work, that many times in all ("...; twice.": the sentence before).
    const std::size_t begin = c.sentence_start ? previous_sentence_begin_ : sentence_begin_;
    repeat(c, begin, out_.events.size(), c.counts.front().n - 1, {});
  }
  return true;
}

// "load two buckets, then two more", "two more trips", "put one there, then two more":
// more of what the last counted work counts (buckets or trips), carried or placed as it
// was, not the whole work again that many times ("two more times" is that).
bool EventBuilder::more_of_the_same(const Clause& c) {
  const auto n = std::find_if(c.counts.begin(), c.counts.end(), [](const Count& k) {
    return k.more && (k.unit == Unit::kTrips || k.unit == Unit::kBuckets || k.unit == Unit::kNone);
  });
  if (n == c.counts.end() || c.counts.size() != 1) return false;
  for (auto it = out_.events.rbegin(); it != out_.events.rend(); ++it) {
    const bool counted_work =
        it->kind == Kind::kPut || it->kind == Kind::kDig || it->kind == Kind::kCarry;
    // A load sent on since ("load it and send it there. Then one more."): the whole
    // work again, as "again" would.
    if (it->kind == Kind::kMove || it->kind == Kind::kDump) return false;
    if (!counted_work) continue;
    if (n->unit == Unit::kTrips && it->kind != Kind::kCarry) return false;
    Event e = *it;
    e.text = c.text;
    e.anaphoric = false;
    if (n->unit == Unit::kTrips) {
      e.trips = n->n;
      e.loads.reset();  // each trip carries what a trip carried
      if (!e.per_trip && it->loads && it->trips && *it->trips > 0 && *it->loads % *it->trips == 0)
        e.per_trip = *it->loads / *it->trips;
    } else {
      // A haul of one bucket a trip goes on a bucket a trip; a bigger one takes them all.
      const bool one_a_trip = it->kind == Kind::kCarry &&
                              (it->per_trip == 1 || (it->loads.value_or(1) == 1 && !it->trips));
      e.loads = n->n;
      e.trips.reset();
      e.per_trip.reset();
      if (one_a_trip) e.per_trip = 1;
    }
    out_.events.push_back(std::move(e));
    return true;
  }
  return false;
}

void EventBuilder::each_time(const Clause& c, std::size_t first) {
  // "excavate four times, loading the truck every time": the loading is what was
  // counted; there is nothing after it to repeat.
  if (std::all_of(out_.events.begin() + static_cast<std::ptrdiff_t>(first), out_.events.end(),
                  [](const Event& e) { return e.kind == Kind::kPut || e.kind == Kind::kDig; }))
    return;
  std::size_t at = first;
  while (at > 0) {
    const Event& e = out_.events[at - 1];
    if ((e.kind == Kind::kPut || e.kind == Kind::kDig) && e.loads) break;
    --at;
  }
  if (at == 0) {
    fail("'" + c.text + "': each time of what? say how many times the truck is loaded");
    return;
  }
  Event& counted = out_.events[at - 1];
  // Each time it was counted ("three times"), else each bucket ("after each bucket").
  const int times = counted.times.value_or(*counted.loads);
  if (counted.distributive || counted.loads_each || counted.trips || counted.per_trip ||
      *counted.loads % times != 0) {
    fail("'" + c.text + "': each time of '" + counted.text +
         "'? say how many buckets each trip takes");
    return;
  }
  if (times < 2) return;
  counted.loads = *counted.loads / times;
  counted.times.reset();
  repeat(c, at - 1, out_.events.size(), times - 1, {});
}

// How many more times: "N more", "again", "once more" add N; "do it N times" is N in
// all, and "repeat once" after the work is once more. "Repeat it twice" after the work
// is refused: people mean twice in all as often as twice more, and either reading
// would do the wrong amount of work for the other half.
int EventBuilder::additional(const Clause& c, bool has_work_before) {
  int more = 0;
  std::optional<int> in_all;
  std::string in_all_words;
  bool again = false;
  for (const Count& n : c.counts) {
    if (n.more) {
      more += n.n;
      again = again || n.words == "again";
    } else if (n.unit == Unit::kTimes || n.unit == Unit::kNone) {
      in_all = n.n;
      in_all_words = n.words;
    }
  }
  // "do the same again twice": twice more; "do that again twice more": twice more, not
  // three times
  if (again && more == 1 && in_all) return *in_all;
  if (again && more > 1) return more - 1;
  if (more > 0) return more;
  if (!in_all) return 1;
  if (!has_work_before) return *in_all;
  const bool total =
      std::any_of(c.counts.begin(), c.counts.end(), [](const Count& n) { return n.total; });
  if (*in_all == 1 && !total) return 1;
  if (!total && (c.lemma == "repeat" || c.lemma == "redo")) {
    const std::string w = in_all_words.empty() ? std::to_string(*in_all) + " times" : in_all_words;
    fail("'" + c.text + "': " + w + " more (" + std::to_string(*in_all + 1) + " times in all) or " +
         w + " in all? say '" + w + " more' or '" + w + " in all'");
    return 0;
  }
  return *in_all - 1;
}

void EventBuilder::repeat(const Clause& c, std::size_t begin, std::size_t end, int times,
                          const std::vector<std::string>& substitute) {
  if (begin >= end) {
    fail("'" + c.text + "': repeat what? no work comes before it");
    return;
  }
  const std::vector<Event> unit(out_.events.begin() + static_cast<std::ptrdiff_t>(begin),
                                out_.events.begin() + static_cast<std::ptrdiff_t>(end));
  std::vector<std::string> from;
  for (const Event& e : unit) {
    for (const std::string& id : only_trucks(e.machines)) {
      if (std::find(from.begin(), from.end(), id) == from.end()) from.push_back(id);
    }
  }
  // "put a bucket on the temporary site; do the same for the truck": soil the excavator
  // put on the ground, the same again into that truck.
  const bool onto_ground =
      std::all_of(unit.begin(), unit.end(),
                  [](const Event& e) {
                    return (e.kind == Kind::kDig || e.kind == Kind::kPut) && !e.into_trucks;
                  }) &&
      std::any_of(unit.begin(), unit.end(), [](const Event& e) { return !e.dest.empty(); });
  if (from.empty() && substitute.size() == 1 && onto_ground) {
    for (int n = 0; n < times; ++n) {
      for (Event e : unit) {
        if (!e.dest.empty()) {
          e.into_trucks = true;
          e.machines = substitute;
          e.dest.clear();
        }
        e.text = c.text;
        out_.events.push_back(std::move(e));
      }
    }
    remember(substitute);
    last_unit_ = {begin, end};
    return;
  }
  if (!substitute.empty() && from.size() != 1 && from.size() != substitute.size()) {
    fail("'" + c.text + "': the work before it is for " + std::to_string(from.size()) +
         " trucks; do the same for which?");
    return;
  }
  // "then do it once more with one bucket": each repetition digs that many, if the work
  // repeated counts its buckets one way only.
  std::optional<int> buckets;
  std::string bucket_words;
  for (const Count& n : c.counts) {
    if (n.unit == Unit::kBuckets && !n.more && !n.total && !n.anaphoric) {
      buckets = n.n;
      bucket_words = n.words;
    }
  }
  const auto counted = [](const Event& e) {
    return (e.kind == Kind::kDig || e.kind == Kind::kPut || e.kind == Kind::kCarry) &&
           !e.anaphoric && !e.soil_again;
  };
  if (buckets) {
    std::optional<int> each;
    for (const Event& e : unit) {
      if (!counted(e)) continue;
      const int n = e.loads.value_or(1);
      if ((each && *each != n) || e.trips || e.per_trip || e.distributive) {
        fail("'" + c.text + "': which count of the work before does '" + bucket_words +
             "' replace? say the work in full");
        return;
      }
      each = n;
    }
  }
  // "do the same for carrier 2 and carrier 3": the work of one truck, once for each;
  // for as many trucks as did it: each takes the place of one.
  std::vector<std::vector<std::string>> rounds;
  if (from.size() == 1 && substitute.size() > 1) {
    for (const std::string& s : substitute) rounds.push_back({s});
  } else {
    rounds.push_back(substitute);
  }
  for (const std::vector<std::string>& with : rounds) {
    for (int n = 0; n < times; ++n) {
      for (Event e : unit) {
        if (buckets && counted(e)) {
          e.loads = *buckets;
          e.times.reset();
        }
        for (std::string& id : e.machines) {
          const auto at = std::find(from.begin(), from.end(), id);
          if (at == from.end() || with.empty()) continue;
          const std::string& other = with[static_cast<std::size_t>(at - from.begin())];
          e.dest = own_place_of(other, id, e.dest);
          id = other;
        }
        out_.events.push_back(std::move(e));
      }
    }
  }
  if (!substitute.empty()) remember(substitute);
  // "Again." right after a repetition repeats the same work once more, not all of it.
  last_unit_ = {begin, end};
  after_repeat_ = out_.events.size();
}

// The work "repeat this" and "again" repeat: what was repeated last if nothing came
// since, else everything before.
std::pair<std::size_t, std::size_t> EventBuilder::repeated_unit() const {
  if (after_repeat_ == out_.events.size() && last_unit_.second > last_unit_.first)
    return last_unit_;
  return {0, out_.events.size()};
}

// "dump truck 1 ... comes back to its parking; dump truck 2 does the same": where the
// machine done for started, when `place` is where the machine it stands for started
// (and the two are places of one kind), else `place`.
std::string EventBuilder::own_place_of(const std::string& machine, const std::string& instead_of,
                                       const std::string& place) const {
  const site::Machine* m = site_.find_machine(machine);
  const site::Machine* was = site_.find_machine(instead_of);
  if (m == nullptr || was == nullptr || place.empty() || place != was->initial_place) return place;
  const site::Place* own = site_.find_place(m->initial_place);
  const site::Place* old = site_.find_place(place);
  return own != nullptr && old != nullptr && own->kind == old->kind ? own->name : place;
}

// "drop one there, then load the truck and haul it; repeat the hauling": the last work
// of the kind named (a haul with its loading and dump, a loading, a digging), not all of
// the work before.
std::optional<std::pair<std::size_t, std::size_t>> EventBuilder::named_unit(const Clause& c) const {
  const auto named = [&](Action a) {
    return std::find(c.named_actions.begin(), c.named_actions.end(), a) != c.named_actions.end();
  };
  const bool haul = named(Action::kCarry) || named(Action::kDump);
  const bool load = named(Action::kPut) && !haul;
  const bool dig = named(Action::kDig) && !haul && !load;
  if (!haul && !load && !dig) return std::nullopt;
  const auto matches = [&](const Event& e) {
    return haul   ? e.kind == Kind::kCarry || e.kind == Kind::kDump
           : load ? e.kind == Kind::kPut && e.into_trucks
                  : e.kind == Kind::kDig;
  };
  std::size_t k = out_.events.size();
  while (k > 0 && !matches(out_.events[k - 1])) --k;
  if (k == 0 && haul) {
    // "load it and take it there": a drive of a truck just loaded is its haul
    k = out_.events.size();
    while (k > 1 && !(out_.events[k - 1].kind == Kind::kMove && out_.events[k - 2].into_trucks))
      --k;
    if (k == 1) k = 0;
  }
  if (k == 0) return std::nullopt;
  std::size_t begin = k - 1;
  std::size_t end = k;
  if (haul) {
    // the loads that went into it before, and its dump and drive after
    while (begin > 0 && out_.events[begin - 1].into_trucks) --begin;
    while (end < out_.events.size() &&
           (out_.events[end].kind == Kind::kDump || out_.events[end].kind == Kind::kMove))
      ++end;
  }
  return std::make_pair(begin, end);
}

// "drop two buckets on the temporary site, then do the same at the dumping site with
// the truck", "haul two there and the same to the temporary site": the soil work before,
// once more, to that place: released there by the excavator where it releases, else
// carried there by truck. Work of other kinds in it is not guessed at.
bool EventBuilder::same_elsewhere(const Clause& c, const std::vector<std::string>& ids) {
  const std::string to = place(c, {Prep::kTo, Prep::kAt, Prep::kNone, Prep::kInto}, {});
  if (to.empty() || !c.anaphor) return false;
  const auto [begin, end] = repeated_unit();
  if (begin >= end) return false;
  const std::vector<Event> unit(out_.events.begin() + static_cast<std::ptrdiff_t>(begin),
                                out_.events.begin() + static_cast<std::ptrdiff_t>(end));
  const bool elsewhere = std::any_of(
      unit.begin(), unit.end(), [&](const Event& e) { return !e.dest.empty() && e.dest != to; });
  if (!elsewhere) return false;  // "... at the dumping site; then the same there"
  const bool soil_only = std::all_of(unit.begin(), unit.end(), [](const Event& e) {
    return e.kind == Kind::kPut || e.kind == Kind::kDig || e.kind == Kind::kCarry ||
           e.kind == Kind::kDump;
  });
  const bool by_excavator = excavator_releases_at(to);
  if (!soil_only || (!by_excavator && !trucks_drive_to(to))) {
    fail("'" + c.text + "': the same work, but to " + to +
         (soil_only ? ": neither the excavator nor a truck takes soil there"
                    : ": the work before is more than soil moved; say it in full"));
    return true;
  }
  std::vector<std::string> trucks = only_trucks(ids);
  for (const Event& e : unit) {
    if (trucks.empty() && (e.kind == Kind::kCarry || e.into_trucks)) trucks = e.machines;
  }
  for (Event e : unit) {
    if (e.kind == Kind::kDump) continue;  // a carry to `to` dumps there
    if (e.into_trucks) continue;          // loaded: its carry says where it goes
    e.text = c.text;
    e.dest = to;
    if (by_excavator) {
      e.kind = Kind::kPut;
      e.machines.clear();
      e.trucks_named = false;
      e.distributive = false;
    } else {
      e.kind = Kind::kCarry;
      e.machines = trucks_for(trucks);
      e.trucks_named = true;
    }
    emit(std::move(e));
  }
  return true;
}

void EventBuilder::repeat_clause(const Clause& c, const std::vector<std::string>& ids,
                                 bool written) {
  const bool before = !out_.events.empty();
  // "Repeat the loading and hauling sequence three times": the named work, N times.
  if (!before || (!c.named_actions.empty() && out_.events.empty())) {
    if (c.named_actions.empty()) {
      fail("'" + c.text + "': repeat what? no work comes before it");
      return;
    }
    std::vector<std::string> machines = ids;
    const std::size_t start = out_.events.size();
    Clause work = c;
    work.counts.clear();
    for (Action a : c.named_actions) {
      work.action = a;
      // "the loading": of a truck; "the hauling": by truck
      work.lemma = a == Action::kDig ? "excavate" : a == Action::kPut ? "load" : "";
      work.light_verb = false;
      work.named_actions.clear();
      clause(work, nullptr);
    }
    repeat(c, start, out_.events.size(), additional(c, false) - 1, {});
    return;
  }
  if (same_elsewhere(c, ids)) return;
  // "do the same for dump truck 2": the work before, with that truck.
  std::vector<std::string> substitute;
  if (written) {
    for (const std::string& id : only_trucks(ids)) {
      bool in_unit = false;
      for (std::size_t k = 0; k < out_.events.size(); ++k) {
        const auto& m = out_.events[k].machines;
        in_unit = in_unit || std::find(m.begin(), m.end(), id) != m.end();
      }
      if (!in_unit) substitute.push_back(id);
    }
  }
  // "move to another excavation point and repeat": the move is where, not what.
  const std::size_t end = out_.events.size();
  if (end > 1 && out_.events[end - 1].kind == Kind::kMove && group_begin_ == end - 1) {
    const auto [begin, stop] = std::pair<std::size_t, std::size_t>{0, end - 1};
    repeat(c, begin, stop, additional(c, substitute.empty()), substitute);
    return;
  }
  // "dump truck 2 does the same twice": twice for that truck, not once more.
  const auto [begin, stop] = named_unit(c).value_or(repeated_unit());
  const auto until = std::find_if(c.counts.begin(), c.counts.end(), [](const Count& n) {
    return n.total && (n.unit == Unit::kBuckets || n.unit == Unit::kTrips);
  });
  if (until != c.counts.end() && substitute.empty()) {
    // "repeat until three buckets are delivered", "... until it has made three trips": as
    // many times in all as makes that.
    const bool trips = until->unit == Unit::kTrips;
    const int each = trips ? trips_of(begin, stop) : buckets_of(begin, stop);
    if (trips && each <= 0) {
      fail("'" + c.text + "': the work before counts no trips one can tell; say how many times");
      return;
    }
    if (each <= 0 || until->n % each != 0 || until->n < each) {
      fail("'" + c.text + "': " + std::to_string(until->n) + (trips ? " trips" : " buckets") +
           " are not a whole number " + "of times the work before (" + std::to_string(each) +
           " each time); say how many " + "times");
      return;
    }
    repeat(c, begin, stop, until->n / each - 1, {});
    return;
  }
  repeat(c, begin, stop, additional(c, substitute.empty()), substitute);
}

int EventBuilder::trips_of(std::size_t begin, std::size_t end) const {
  int trips = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const Event& e = out_.events[k];
    const int machines =
        e.distributive ? static_cast<int>(std::max<std::size_t>(1, e.machines.size())) : 1;
    if (e.kind == Kind::kCarry) {
      if (e.per_trip && !e.trips) return 0;  // as many as the loads make: not told here
      trips += e.trips.value_or(1) * machines;
    } else if (e.kind == Kind::kDump && (k == begin || out_.events[k - 1].kind != Kind::kCarry)) {
      trips += e.trips.value_or(1) * machines;  // a dump with no carry before it: its trip
    }
  }
  return trips;
}

int EventBuilder::buckets_of(std::size_t begin, std::size_t end) const {
  int dug = 0, carried = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const Event& e = out_.events[k];
    const int machines =
        e.distributive ? static_cast<int>(std::max<std::size_t>(1, e.machines.size())) : 1;
    if (e.kind == Kind::kDig || e.kind == Kind::kPut) {
      if (e.anaphoric) continue;  // "put them there": the soil dug before
      dug += e.loads.value_or(1) * machines;
    } else if (e.kind == Kind::kCarry) {
      carried += (e.per_trip && e.trips ? *e.per_trip * *e.trips : e.loads.value_or(1)) * machines;
    }
  }
  return dug > 0 ? dug : carried;
}

}  // namespace tandem::planner::offline::detail
