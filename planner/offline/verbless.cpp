// A clause with no verb of its own: "two buckets into the truck", "then off to the
// dumping site", "then truck 2", "not at the temporary site". What it asks for follows
// from what it names and from the clause before it.

#include <algorithm>

#include "common/suggest.hpp"
#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

// "one bucket per carrier, all three carriers, to the tipping area": counts, then the
// machines and the place they are said of, each after a comma, make one clause.
void EventBuilder::join_verbless_parts(std::vector<Clause>& clauses, std::size_t k) {
  Clause& c = clauses[k];
  const bool buckets = std::all_of(c.counts.begin(), c.counts.end(),
                                   [](const Count& n) { return n.unit == Unit::kBuckets; });
  if (predicate(c) || !c.machines.empty() || !c.places.empty() || c.counts.empty() || c.negated ||
      !buckets)
    return;
  // The parts that follow, up to the first that is none; joined only if machines are
  // among them (a count and a place alone are read as they are).
  std::size_t end = k + 1;
  bool machines = false;
  for (; end < clauses.size(); ++end) {
    const Clause& t = clauses[end];
    const bool part = !predicate(t) && !t.negated && !t.back && t.counts.empty() && t.comma_start &&
                      t.sentence == c.sentence && (t.machines.empty() != t.places.empty());
    if (!part) break;
    machines = machines || !t.machines.empty();
  }
  if (!machines) return;
  for (std::size_t n = k + 1; n < end; ++n) {
    c.machines.insert(c.machines.end(), clauses[n].machines.begin(), clauses[n].machines.end());
    c.places.insert(c.places.end(), clauses[n].places.begin(), clauses[n].places.end());
    c.text += ", " + clauses[n].text;
  }
  clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(k + 1),
                clauses.begin() + static_cast<std::ptrdiff_t>(end));
}

// What a clause says after a comma about the clause before it, taken into that clause:
// "carry two loads there, one per trip, with dump truck 2" (the machine doing the work),
// "we move one bucket, from the mound to the temporary site" (its places).
void EventBuilder::attach_trailing(std::vector<Clause>& clauses, std::size_t k) {
  Clause& c = clauses[k];
  // "do it once more, but with one bucket", "repeat it, with two buckets this time": the
  // buckets the work is done with again, said after the repetition.
  if ((c.action == Action::kRepeat || (c.light_verb && c.anaphor)) && k + 1 < clauses.size()) {
    const Clause& t = clauses[k + 1];
    const bool with = t.text.rfind("with ", 0) == 0 || t.text.rfind("but with ", 0) == 0;
    const bool buckets_only =
        !t.counts.empty() && std::all_of(t.counts.begin(), t.counts.end(), [](const Count& n) {
          return n.unit == Unit::kBuckets && !n.more && !n.total;
        });
    if (with && buckets_only && !predicate(t) && t.sentence == c.sentence && t.places.empty() &&
        t.machines.empty() && !t.negated) {
      c.counts.insert(c.counts.end(), t.counts.begin(), t.counts.end());
      c.text += ", " + t.text;
      clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(k + 1));
    }
  }
  // "carry two loads there, one per trip, with dump truck 2": the machine that does the
  // work, said after it.
  for (std::size_t n = k + 1; predicate(c) && n < clauses.size(); ++n) {
    const Clause& t = clauses[n];
    if (t.sentence != c.sentence || predicate(t) || !t.places.empty() || t.negated) break;
    const bool with = t.text.rfind("with ", 0) == 0 || t.text.rfind("using ", 0) == 0 ||
                      t.text.rfind("by ", 0) == 0;
    const bool instruments = with && !t.anaphor && !t.machines.empty() && t.counts.empty() &&
                             std::all_of(t.machines.begin(), t.machines.end(),
                                         [](const MachineRef& m) { return m.instrument; });
    if (!instruments) {
      if (only_counts(t)) continue;  // "one per trip" between them
      break;
    }
    c.machines.insert(c.machines.end(), t.machines.begin(), t.machines.end());
    c.text += ", " + t.text;
    clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(n));
    break;
  }
  // "move soil from the stockpile to the dump site: two buckets by truck": the count
  // (and the machine) of uncounted work, said after it.
  const bool moves_soil = c.action == Action::kDig || c.action == Action::kPut ||
                          c.action == Action::kCarry || c.action == Action::kConvey ||
                          c.action == Action::kReceive || c.action == Action::kDump;
  if (moves_soil && k + 1 < clauses.size() &&
      std::none_of(c.counts.begin(), c.counts.end(), [](const Count& n) {
        return n.unit == Unit::kBuckets || n.unit == Unit::kNone;
      })) {
    const Clause& t = clauses[k + 1];
    const bool counts_it =
        !predicate(t) && !t.back && !t.negated && t.places.empty() && t.comma_start &&
        !t.trip_ordinal && t.sentence == c.sentence && !t.counts.empty() &&
        std::all_of(t.counts.begin(), t.counts.end(),
                    [](const Count& n) { return n.unit == Unit::kBuckets && !n.more; }) &&
        std::all_of(t.machines.begin(), t.machines.end(),
                    [](const MachineRef& m) { return m.instrument || m.destination; });
    if (counts_it) {
      c.counts.insert(c.counts.end(), t.counts.begin(), t.counts.end());
      c.machines.insert(c.machines.end(), t.machines.begin(), t.machines.end());
      c.text += ": " + t.text;
      clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(k + 1));
    }
  }
  // "truck 2 takes three buckets and truck 1 takes two, both to the dumping site": the
  // place, said once after the clauses it belongs to, for each of them.
  std::size_t end = k;
  while (end < clauses.size() && predicate(clauses[end]) && clauses[end].places.empty() &&
         clauses[end].sentence == c.sentence)
    ++end;
  if (end > k + 1 && end < clauses.size()) {
    const Clause& t = clauses[end];
    const bool shared_place =
        !predicate(t) && !t.back && !t.negated && t.counts.empty() && t.sentence == c.sentence &&
        t.comma_start && !t.places.empty() && !t.machines.empty() &&
        std::all_of(t.machines.begin(), t.machines.end(),
                    [](const MachineRef& m) { return m.pronoun && m.distributive; }) &&
        std::all_of(t.places.begin(), t.places.end(),
                    [](const PlaceRef& p) { return p.prep == Prep::kTo; });
    if (shared_place) {
      for (std::size_t n = k; n < end; ++n) {
        clauses[n].places = t.places;
        clauses[n].text += " (" + t.text + ")";
      }
      clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(end));
    }
  }
  // "we move one bucket, from the mound to the temporary site": places set after the
  // clause they belong to, which names none.
  if (predicate(c) && c.places.empty() && k + 1 < clauses.size()) {
    const Clause& n = clauses[k + 1];
    const bool trailing = !predicate(n) && !n.back && n.machines.empty() && n.counts.empty() &&
                          !n.places.empty() && !n.negated && n.comma_start &&
                          n.sentence == c.sentence &&
                          std::any_of(n.places.begin(), n.places.end(),
                                      [](const PlaceRef& p) { return p.prep == Prep::kFrom; });
    if (trailing) {
      c.places = n.places;
      c.text += ", " + n.text;
      clauses.erase(clauses.begin() + static_cast<std::ptrdiff_t>(k + 1));
    }
  }
}

void EventBuilder::verbless(const Clause& c, const std::vector<std::string>& ids,
                            const Clause* before) {
  if (c.initial_pose) {
    pose();
    return;
  }
  if (c.negated && c.named_actions.size() == 1) {
    negated(c, c.named_actions.front(), ids);  // "skip the levelling", "no loading"
    return;
  }
  if (c.negated && c.named_actions.empty()) {
    // "dump them at the dumping site, not at the temporary site": the verb before, not
    // done there.
    if (before == nullptr || !before->action) {
      fail("'" + c.text + "': not what? say which work is not to be done");
      return;
    }
    negated(c, *before->action, ids.empty() ? last_ : ids);
    return;
  }
  // "put two in the truck and the rest on the temporary site": put where it says
  if (c.rest && c.counts.empty()) {
    const bool into_truck = std::any_of(c.machines.begin(), c.machines.end(),
                                        [](const MachineRef& m) { return m.destination; });
    put(c, ids, into_truck);
    return;
  }
  // "haul two buckets and one more to the dumping site": the noun the count leaves out
  // is the buckets the work before it counted.
  const bool elliptic =
      has_unit(c, Unit::kNone) && !out_.events.empty() && out_.events.back().loads &&
      (out_.events.back().kind == Kind::kDig || out_.events.back().kind == Kind::kPut ||
       out_.events.back().kind == Kind::kCarry);
  if (elliptic) {
    Clause counted = c;
    for (Count& n : counted.counts) {
      if (n.unit == Unit::kNone) n.unit = Unit::kBuckets;
    }
    verbless(counted, ids, before);
    return;
  }
  const bool buckets = has_unit(c, Unit::kBuckets);
  // "the excavator digs; the truck carries; two buckets in total to the dumping site": a
  // total counts the uncounted work of its sentence, not more of it.
  const bool total = std::any_of(c.counts.begin(), c.counts.end(), [](const Count& n) {
    return n.total && n.unit == Unit::kBuckets;
  });
  const std::size_t said_before = c.sentence_start ? previous_sentence_begin_ : sentence_begin_;
  if (total && c.machines.empty() && out_.events.size() > said_before) {
    Event& last = out_.events.back();
    const bool uncounted =
        (last.kind == Kind::kCarry || last.kind == Kind::kPut || last.kind == Kind::kDig) &&
        !last.loads && !last.trips && !last.per_trip;
    if (uncounted) {
      const std::string to = place(c, {Prep::kTo, Prep::kNone, Prep::kAt}, last.machines);
      if (!to.empty() && !last.dest.empty() && to != last.dest) {
        fail("'" + c.text + "': to " + to + ", but '" + last.text + "' goes to " + last.dest);
        return;
      }
      if (!to.empty()) last.dest = to;
      apply_counts(last, c.counts, last.kind);
      for (auto it = out_.events.rbegin() + 1; it != out_.events.rend(); ++it) {
        if (it->kind != Kind::kDig || it->loads) break;
        it->loads = last.loads;  // "the excavator digs" that many
      }
      return;
    }
  }
  const bool into = std::any_of(c.machines.begin(), c.machines.end(),
                                [](const MachineRef& m) { return m.destination; });
  if ((buckets || has_unit(c, Unit::kNone)) && into && !c.counts.empty()) {
    put(c, ids, true);  // "two buckets into the truck", "then one into the truck"
    return;
  }
  // "two trips to the dumping site, one bucket each", "three buckets to the dumping
  // site": soil counted to a place trucks drive to and the excavator does not release
  // at is carried there, by the trucks spoken of (or given to use).
  const bool counted = buckets || has_unit(c, Unit::kTrips);
  const bool named_place = std::any_of(c.places.begin(), c.places.end(), [](const PlaceRef& p) {
    return !p.name.empty() && !p.own_kind &&
           (p.prep == Prep::kTo || p.prep == Prep::kNone || p.prep == Prep::kAt);
  });
  // "5 buckets at the dumping site": there, where only trucks take soil
  const std::string to =
      counted && named_place && !c.back ? place(c, {Prep::kTo, Prep::kNone, Prep::kAt}, {}) : "";
  if (!to.empty() && trucks_drive_to(to) && !excavator_releases_at(to)) {
    const std::vector<std::string> trucks = only_trucks(!ids.empty()            ? ids
                                                        : !instruments_.empty() ? instruments_
                                                                                : last_);
    const std::size_t events_before = out_.events.size();
    carry(c, trucks, std::any_of(c.machines.begin(), c.machines.end(), [](const MachineRef& m) {
            return m.distributive;
          }));
    // "put one in the truck and one on the dumping site": a count of its own, after
    // other work, is more soil.
    if (buckets && events_before > sentence_begin_ && out_.events.size() > events_before &&
        out_.events.back().kind == Kind::kCarry && !out_.events.back().anaphoric)
      out_.events.back().own_soil = true;
    return;
  }
  if (buckets && !c.places.empty() && c.machines.empty()) {
    put(c, ids, false);  // "what I want is two buckets on the temporary site"
    return;
  }
  if (c.anaphor && !ids.empty() && !out_.events.empty()) {
    repeat_clause(c, ids, true);  // "then the same with dump truck 1"
    return;
  }
  if (c.anaphor && !out_.events.empty() && same_elsewhere(c, ids)) return;  // "the same there"
  std::string haul_to;  // a place named, not one of a machine's own ("its depot")
  for (const PlaceRef& p : c.places) {
    if (p.prep == Prep::kTo && !p.name.empty() && haul_to.empty()) haul_to = p.name;
  }
  if (!haul_to.empty() && !c.back && c.machines.empty() && c.counts.empty() &&
      out_.events.size() > sentence_begin_ && out_.events.back().kind == Kind::kCarry &&
      out_.events.back().dest.empty()) {
    // "use the trucks for two trips each, one bucket per trip, to the dumping site":
    // where the haul goes.
    out_.events.back().dest = haul_to;
    last_destination_ = haul_to;
    return;
  }
  if (!c.places.empty() || c.back) {
    // "then off to the dumping site", "and back to excavation point 1"; a count there
    // counts nothing a move does.
    if (!c.counts.empty()) {
      fail("'" + c.text + "': '" + c.counts.front().words +
           "' of what? say what is counted (buckets, trips)");
      return;
    }
    move(c, ids.empty() ? last_ : ids, c.back);
    return;
  }
  // "both trucks take one bucket each, truck 2 first", "..., first truck 1, then truck
  // 2": an order among the machines of the work before, not more work.
  if (!ids.empty() && c.counts.empty() && c.places.empty() && !out_.events.empty() &&
      (c.goes_first || (c.comma_start && before != nullptr && before->sentence == c.sentence))) {
    Event& last = out_.events.back();
    const bool among =
        last.machines.size() > 1 && std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
          return std::find(last.machines.begin(), last.machines.end(), id) != last.machines.end();
        });
    if (!among && c.goes_first) {
      fail("'" + c.text + "': first of which? " + common::join(ids) +
           " does not do the work before");
      return;
    }
    if (among) {
      if (order_event_ != out_.events.size()) order_named_.clear();
      order_event_ = out_.events.size();
      order_named_.insert(order_named_.end(), ids.begin(), ids.end());
      // The machines named first, in the order named; the rest after them, as they were.
      const auto rank = [&](const std::string& id) {
        return std::find(order_named_.begin(), order_named_.end(), id) - order_named_.begin();
      };
      std::stable_sort(
          last.machines.begin(), last.machines.end(),
          [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
      return;
    }
  }
  // "carrier 2 does the same, then carrier 3": the same again, for these machines.
  const bool same_before = before != nullptr && before->anaphor &&
                           (before->light_verb || before->action == Action::kRepeat);
  if (same_before && !ids.empty() && !out_.events.empty()) {
    repeat_clause(c, ids, true);
    return;
  }
  // "then truck 2", "and dump truck 2 once": the verb before, for these machines
  // ("carrier 1 with one bucket, carrier 2 with two, and carrier 3 with three": the verb
  // of the last clause of the sentence that had one).
  if (before != nullptr && !before->action && !verb_clause_.text.empty() &&
      verb_clause_.sentence == c.sentence && before->sentence == c.sentence)
    before = &verb_clause_;
  if (before != nullptr && before->action && !ids.empty()) {
    Clause again = c;
    again.action = before->action;
    again.lemma = before->lemma;
    again.light_verb = false;
    // "carrier 1 takes two buckets there. Carrier 2 too.": the same work, counted alike
    if (again.counts.empty()) again.counts = before->counts;
    // "send truck 1 to the dumping site with two buckets and truck 2 with one": there too
    if (again.places.empty() && !again.back) again.places = before->places;
    again.soil = again.soil || before->soil;
    for (MachineRef& m : again.machines) m.after_verb = true;
    clause(again, nullptr);
    return;
  }
  // Counts with no work they count are not dropped in silence.
  if (!c.counts.empty())
    fail("'" + c.text + "': a count with no work to count; say what is to be done that many times");
  // Nor are machines named with nothing to do.
  if (c.counts.empty() && !ids.empty() &&
      std::none_of(c.machines.begin(), c.machines.end(),
                   [](const MachineRef& m) { return m.pronoun || m.excluded; }))
    fail("'" + c.text + "': what is " + common::join(ids) + " to do? say it");
}

}  // namespace tandem::planner::offline::detail
