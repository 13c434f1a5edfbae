#include "planner/offline/clause_order.hpp"

#include <algorithm>

#include "planner/offline/lexicon.hpp"

namespace tandem::planner::offline {
namespace {

using site::MachineType;

bool predicate(const Clause& c) { return c.action || c.light_verb; }

// Buckets held, not a clock: "after every second bucket" counts trips.
bool counts_buckets(const Clause& c) {
  return std::any_of(c.counts.begin(), c.counts.end(),
                     [](const Count& n) { return n.unit == Unit::kBuckets && !n.per_trip; });
}

// "once it has one bucket", "when the truck holds two buckets": the truck's load so far,
// a state of the loading before it (given that count if it has none) and no more work.
// With no loading before it, the state is the loading, ordered as the clause is; a
// loading that puts another number in contradicts it. True when the state was read
// into `out`.
bool read_load_state(Clause& state, std::vector<Clause>& out) {
  if (predicate(state) || state.link != Link::kAfter || !counts_buckets(state)) return false;
  int stated = 0;
  for (const Count& n : state.counts) stated += n.unit == Unit::kBuckets ? n.n : 0;
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    if (it->action == Action::kDig) continue;
    if (it->action != Action::kPut && it->action != Action::kReceive) break;
    if (it->counts.empty()) {
      it->counts = state.counts;
      for (Count& n : it->counts) n.total = true;
      return true;
    }
    const bool simple = std::all_of(it->counts.begin(), it->counts.end(), [](const Count& n) {
      return (n.unit == Unit::kBuckets || n.unit == Unit::kTimes) && !n.per_trip && !n.each &&
             !n.more;
    });
    int put = 0;
    for (const Count& n : it->counts) put += n.n;
    if (!simple || put != stated) {
      state.subordinate = false;
      state.contradicts = true;
      out.push_back(state);
    }
    return true;
  }
  // Placed as any "once X" clause: before its main clause, or first when it leads.
  state.action = Action::kPut;
  state.lemma = "load";
  state.passive = true;
  return false;
}

// The type of machine a clause's pronoun must be, or nullopt when either may be.
std::optional<MachineType> fitting_type(const Clause& c, const site::Site& site) {
  if (c.initial_pose) return MachineType::kExcavator;
  if (!c.action) return std::nullopt;
  switch (*c.action) {
    case Action::kPut:
    case Action::kReceive:
      return fills_its_object(c.lemma) ? std::optional(MachineType::kDumpTruck) : std::nullopt;
    case Action::kDump:
    case Action::kCarry:
      return MachineType::kDumpTruck;
    case Action::kDig:
    case Action::kGather:
      return MachineType::kExcavator;
    case Action::kConvey:
    case Action::kDrive:
    case Action::kReturn:
    case Action::kLeave:
    case Action::kArrive:
      for (const PlaceRef& p : c.places) {
        const site::Place* place = site.find_place(p.name);
        if (place == nullptr) continue;
        return place->kind == site::PlaceKind::kExcavationPoint ? MachineType::kExcavator
                                                                : MachineType::kDumpTruck;
      }
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

bool all_of_type(const std::vector<std::string>& ids, MachineType type, const site::Site& site) {
  return !ids.empty() && std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
    const site::Machine* m = site.find_machine(id);
    return m != nullptr && m->type == type;
  });
}

}  // namespace

void resolve_references(std::vector<Clause>& clauses, const site::Site& site) {
  std::vector<std::vector<std::string>> mentioned;  // machines named, most recent last
  for (Clause& c : clauses) {
    const std::optional<MachineType> fits = fitting_type(c, site);
    const std::size_t first = mentioned.size();
    std::vector<std::string> excepted;
    for (MachineRef& m : c.machines) {
      if (m.excepted) excepted.insert(excepted.end(), m.ids.begin(), m.ids.end());
      if (m.excluded || m.excepted) continue;
      if (!m.pronoun || !m.ids.empty()) {
        if (!m.ids.empty()) mentioned.push_back(m.ids);
        continue;
      }
      const std::optional<MachineType> type = m.type ? m.type : fits;
      const bool plural = m.words == "them" || m.words == "they" || m.words == "both" ||
                          m.words == "each" || m.words == "all" || m.words == "their";
      for (auto it = mentioned.rbegin(); it != mentioned.rend(); ++it) {
        if (type && !all_of_type(*it, *type, site)) continue;
        if (!plural || it->size() > 1) {
          m.ids = *it;
          break;
        }
        // "load truck 1 three times and truck 2 once, and send both": the machines
        // named one by one before it, together.
        for (const std::string& id : *it) {
          if (std::find(m.ids.begin(), m.ids.end(), id) == m.ids.end())
            m.ids.insert(m.ids.begin(), id);
        }
        if (m.ids.size() > 1) break;
      }
    }
    // "all trucks except truck 1 ... send them": those named, less the ones left out.
    for (std::size_t k = first; k < mentioned.size(); ++k) {
      std::erase_if(mentioned[k], [&](const std::string& id) {
        return std::find(excepted.begin(), excepted.end(), id) != excepted.end();
      });
    }
    std::erase_if(mentioned, [](const std::vector<std::string>& ids) { return ids.empty(); });
  }
}

namespace {

// Where a clause's work goes: the places it names (but where from), and for soil put
// into trucks, "truck" (which truck is the references' business).
std::vector<std::string> destinations(const Clause& c) {
  std::vector<std::string> out;
  for (const PlaceRef& p : c.places) {
    if (p.prep != Prep::kFrom && !p.name.empty()) out.push_back(p.name);
  }
  // "into the truck", or the truck a put fills ("load the truck", "the truck has been
  // loaded twice")
  const bool put = c.action == Action::kPut;
  const bool truck = std::any_of(c.machines.begin(), c.machines.end(), [&](const MachineRef& m) {
    return m.type == site::MachineType::kDumpTruck && !m.instrument &&
           (m.destination || (put && (m.after_verb || c.passive)));
  });
  if (out.empty() && truck) out.push_back("truck");
  return out;
}

}  // namespace

std::vector<Clause> in_work_order(std::vector<Clause> clauses) {
  // "send the truck there, but only after it has three buckets": a subordinate clause
  // that restricts the main clause before it ("but", "only"), with no main clause after
  // it in its sentence, follows that main clause. ("..., and once that is done load the
  // truck" leads what it holds.)
  for (std::size_t k = 0; k < clauses.size(); ++k) {
    if (!clauses[k].subordinate || !clauses[k].leading || k == 0) continue;
    const std::string& t = clauses[k].text;
    if (t.rfind("but ", 0) != 0 && t.rfind("only ", 0) != 0) continue;
    bool main_after = false;
    for (std::size_t n = k + 1; n < clauses.size() && clauses[n].sentence == clauses[k].sentence;
         ++n)
      main_after = main_after || !clauses[n].subordinate;
    const Clause& before = clauses[k - 1];
    if (!main_after && before.sentence == clauses[k].sentence && !before.subordinate)
      clauses[k].leading = false;
  }
  std::vector<Clause> out;
  std::vector<Clause> held;  // leading subordinate clauses waiting for their main clause
  // Work of one kind to other places is other work: "load the truck after putting one
  // bucket on the temporary site" is two puts (the temporary site's was dropped).
  const auto same_work = [](const Clause& a, const Clause& b) {
    if (!a.action || a.action != b.action) return false;
    const std::vector<std::string> to_a = destinations(a), to_b = destinations(b);
    if (to_a.empty() || to_b.empty()) return true;
    return std::any_of(to_a.begin(), to_a.end(), [&](const std::string& d) {
      return std::find(to_b.begin(), to_b.end(), d) != to_b.end();
    });
  };
  const auto absorb = [&](Clause& sub, std::vector<Clause>& mains) {
    // The work a subordinate clause names is already in a main one: it only orders.
    for (Clause& m : mains) {
      if (!m.subordinate && same_work(sub, m)) {
        // "drop one there twice more after dropping the first one": the work the more
        // follows, counted on its own, where the main clause puts it.
        const bool more =
            std::any_of(m.counts.begin(), m.counts.end(), [](const Count& n) { return n.more; });
        if (more && !sub.counts.empty()) {
          if (sub.places.empty()) sub.places = m.places;
          return false;
        }
        if (m.counts.empty()) m.counts = sub.counts;
        return true;
      }
    }
    return false;
  };
  for (std::size_t k = 0; k < clauses.size(); ++k) {
    Clause& c = clauses[k];
    if (!c.subordinate) {
      out.push_back(c);
      for (Clause& h : held) out.push_back(std::move(h));
      held.clear();
      continue;
    }
    if (c.link == Link::kUntil && c.counts.empty()) {
      c.subordinate = false;
      c.condition = true;  // "until it is full": refused where it is read as an event
      out.push_back(c);
      continue;
    }
    if (!predicate(c) && c.counts.empty()) {
      // "when that is done", "once it is full": an order the plan keeps; but "after the
      // second bucket" with no work before it names a moment nothing makes.
      const auto loads = [](const Clause& w) {
        return w.action == Action::kDig || w.action == Action::kPut ||
               w.action == Action::kReceive || w.action == Action::kCarry ||
               w.action == Action::kConvey || w.action == Action::kRepeat;
      };
      // (a trailing "after ..." follows its main clause, which is not before it)
      const auto end = c.leading || out.empty() ? out.end() : out.end() - 1;
      const bool work_before = std::any_of(out.begin(), end, loads);
      if (c.ordinal_bucket > 0 && !work_before) {
        c.subordinate = false;
        c.unmade = true;
        out.push_back(c);
      }
      continue;
    }
    if (c.link == Link::kUntil) {
      // "keep loading until it has two buckets": the count is the main clause's.
      Clause* main = c.leading ? nullptr : (out.empty() ? nullptr : &out.back());
      if (c.leading) {
        for (std::size_t n = k + 1; n < clauses.size() && !main; ++n) {
          if (!clauses[n].subordinate) main = &clauses[n];
        }
      }
      const bool holds_buckets = !predicate(c) && counts_buckets(c);
      if (main != nullptr && !c.leading && main->action == Action::kStay && holds_buckets) {
        // "the truck waits until it holds two buckets": it is loaded with them.
        c.subordinate = false;
        c.link = Link::kSequence;
        c.action = Action::kPut;
        c.lemma = "load";
        c.passive = true;
        if (c.machines.empty()) c.machines = main->machines;
        *main = c;
        continue;
      }
      if (main != nullptr && !c.leading && main->action == Action::kStay && predicate(c)) {
        // "the truck should wait until it has been loaded once": the waiting is the order
        // the plan keeps anyway; the work waited for is the work.
        c.subordinate = false;
        c.link = Link::kSequence;
        *main = c;
        continue;
      }
      if (main != nullptr) {
        for (Count& n : c.counts) n.total = true;
        main->counts.insert(main->counts.end(), c.counts.begin(), c.counts.end());
        // "excavate until two buckets are in the truck", "dig until the truck has three
        // buckets": into that truck
        const bool main_goes =
            std::any_of(main->places.begin(), main->places.end(),
                        [](const PlaceRef& p) { return p.prep != Prep::kFrom; }) ||
            std::any_of(main->machines.begin(), main->machines.end(),
                        [](const MachineRef& m) { return m.destination; });
        const bool state = !predicate(c);
        for (MachineRef m : c.machines) {
          const bool holds =
              m.destination || (state && !m.pronoun && m.type == site::MachineType::kDumpTruck);
          if (!holds || main_goes) continue;
          m.destination = true;
          m.after_verb = true;
          main->machines.push_back(m);
        }
      }
      continue;
    }
    if (read_load_state(c, out)) continue;
    c.subordinate = false;
    if (c.link == Link::kAfter) {
      if (c.leading) {
        // "load the truck with two buckets, and when it is loaded, drive it there": the
        // work just said, uncounted, only orders what follows.
        if (c.counts.empty() && !out.empty() && !out.back().subordinate && same_work(c, out.back()))
          continue;
        // "after dropping the first one, drop two more there": where the main clause puts it
        for (std::size_t n = k + 1; n < clauses.size() && c.places.empty(); ++n) {
          if (clauses[n].subordinate) continue;
          if (same_work(c, clauses[n]) && !c.counts.empty()) c.places = clauses[n].places;
          break;
        }
        out.push_back(c);  // "after X, Y": X first, as written
      } else {
        // "Y once X": X first.
        std::size_t at = out.size();
        if (at > 0) --at;
        // The main clause may itself be several clauses joined by "and"; X comes before
        // the first of them.
        while (at > 0 && out[at - 1].group == out[at].group) --at;
        std::vector<Clause> rest(out.begin() + static_cast<std::ptrdiff_t>(at), out.end());
        if (absorb(c, rest)) continue;
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), c);
      }
      continue;
    }
    // kBefore
    if (c.leading) {
      // "before X, Y": Y first, then X unless Y names it.
      std::vector<Clause> later(clauses.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                                clauses.end());
      if (absorb(c, later)) {
        for (std::size_t n = k + 1; n < clauses.size(); ++n) clauses[n] = later[n - k - 1];
        continue;
      }
      held.push_back(c);
    } else {
      out.push_back(c);  // "Y before X": Y was written first
    }
  }
  for (Clause& h : held) out.push_back(std::move(h));
  // "before that, Y": Y, to the end of its sentence, goes before what "that" is.
  for (std::size_t k = 0; k < out.size(); ++k) {
    const int that = out[k].earlier_than;
    if (that < 0) continue;
    out[k].earlier_than = -1;
    std::size_t end = k;
    while (end < out.size() && out[end].sentence == out[k].sentence) ++end;
    std::size_t at = 0;
    while (at < k && out[at].sentence != that) ++at;
    if (at == k) continue;  // nothing said before it: the order written
    std::rotate(out.begin() + static_cast<std::ptrdiff_t>(at),
                out.begin() + static_cast<std::ptrdiff_t>(k),
                out.begin() + static_cast<std::ptrdiff_t>(end));
  }
  // "dump one bucket there last; first, haul two": after the rest of the work, with the
  // clauses joined to it by "and".
  std::vector<std::pair<int, int>> last;  // (sentence, group)
  for (const Clause& c : out) {
    if (c.goes_last) last.emplace_back(c.sentence, c.group);
  }
  std::stable_partition(out.begin(), out.end(), [&](const Clause& c) {
    return std::find(last.begin(), last.end(), std::make_pair(c.sentence, c.group)) == last.end();
  });
  return out;
}

}  // namespace tandem::planner::offline
