// Quantifiers, ordinals and pronouns: "each truck", "both", "each of them", "another bucket",
// "the second truck", "the other one", and ordinals that only order the clauses.

#include <algorithm>

#include "planner/offline/reader.hpp"

namespace tandem::planner::offline::reader {

void Reader::on_quantifier() {
  const std::string& w = text(i_);
  // "either truck", "either of them": one of them, a choice; "not there either": also.
  if (w == "either") {
    const bool choice = machine_noun_at(skip_modifiers(i_ + 1)) || text(i_ + 1) == "of" ||
                        is(i_ + 1, C::kBucket) || is(i_ + 1, C::kPlaceWord);
    if (choice) unplaced(w, "one of them, a choice tandem does not make; say which one");
    return;
  }
  if (w == "each" || w == "every" || w == "both" || w == "all") {
    std::size_t j = i_ + 1;
    // "repeat both steps", "do all the steps again": the work spoken of
    const std::size_t step = text(i_ + 1) == "the" ? i_ + 2 : i_ + 1;
    if (text(step) == "step" || text(step) == "steps") {
      cur_.anaphor = true;
      while (i_ < step) append_text(++i_);
      return;
    }
    if (text(j) == "of") j = skip_modifiers(j + 1);
    if (number_word(text(j)) && machine_noun_at(j + 1)) ++j;
    if (machine_noun_at(skip_modifiers(j))) {
      quant_.distributive = true;
      quant_.words += (quant_.words.empty() ? "" : " ") + w;
      if (quant_.first_word.empty()) quant_.first_word = w;
      return;
    }
    // "each one", "each of them": the machines spoken of, each of them
    const bool each_one =
        text(i_ + 1) == "one" || (text(i_ + 1) == "of" && is(i_ + 2, C::kPronoun));
    if (each_one) {
      const std::size_t end = text(i_ + 1) == "one" ? i_ + 1 : i_ + 2;
      while (i_ < end) append_text(++i_);
    } else if (is(j, C::kBucket) || is(j, C::kSoil) || number_word(text(j)) || is(j, C::kTrip) ||
               text(j) == "load" || text(j) == "loads") {
      return;  // "each bucket", "both buckets": read with the noun
    } else if (w == "each" && text(j) == "with" &&
               (number_word(text(j + 1)) || text(j + 1) == "a")) {
      return;  // "three trips, each with one bucket": read with the count
    }
    // "carriers 1 and 3 each take two buckets": a quantifier after the machines it
    // counts, before their verb, makes them each do the work; it names no one more.
    if (!has_predicate() && !cur_.machines.empty() && verb_at(i_ + 1) &&
        (w == "each" || w == "both" || w == "all")) {
      for (MachineRef& named : cur_.machines) {
        if (!named.excluded) named.distributive = true;
      }
      floating_quantifier_ = i_;  // the verb after it is a verb, not a noun
      return;
    }
    // "dig two and put both into the truck", "drop all on the temporary site": after a
    // verb that puts soil, before where it goes, the soil spoken of
    const std::string& to = text(i_ + 1);
    const bool where_to = to == "into" || to == "onto" || to == "on" || to == "in" || to == "at" ||
                          to == "to" || to == "inside";
    // (and "haul both to the dumping site" where the site has one truck: the buckets)
    const bool hauls = cur_.action == Action::kCarry || cur_.action == Action::kConvey;
    const bool one_truck = site_.machines_of_type(site::MachineType::kDumpTruck).size() < 2;
    const bool soil_before =
        std::any_of(out_.clauses.begin(), out_.clauses.end(),
                    [](const Clause& c) { return !c.counts.empty() || c.soil; });
    if (w != "each" && has_predicate() && where_to && cur_.machines.empty() &&
        (cur_.action == Action::kPut || (hauls && w == "both" && one_truck && soil_before))) {
      cur_.soil = true;
      return;
    }
    // "send both", "both go", "load each once": the trucks spoken of, each of them.
    MachineRef m;
    m.pronoun = true;
    m.distributive = true;
    m.words = w;
    m.after_verb = has_predicate();
    const auto trucks = site_.machines_of_type(site::MachineType::kDumpTruck);
    if (w == "all" && (text(i_ + 1) == "but" || text(i_ + 1) == "except")) {
      for (const site::Machine* t : trucks) m.ids.push_back(t->id);  // "all but truck 2"
      m.pronoun = false;
      m.type = site::MachineType::kDumpTruck;
    }
    if (w == "both" && trucks.size() < 2) {
      unplaced(w, "the site has " + std::to_string(trucks.size()) + " dump truck" +
                      (trucks.size() == 1 ? "" : "s"));
    }
    cur_.machines.push_back(std::move(m));
    return;
  }
  if (w == "another") {
    Count c;
    c.n = 1;
    c.more = true;
    c.words = w;
    // "another two", "another 3 buckets": that many more
    if (const auto n = number_word(text(i_ + 1)); n && !punct(i_ + 1)) {
      c.n = *n;
      ++i_;
      append_text(i_);
      c.words += " " + text(i_);
    }
    if (is(i_ + 1, C::kBucket) || text(i_ + 1) == "load") {
      c.unit = Unit::kBuckets;
    } else if (is(i_ + 1, C::kTrip)) {
      c.unit = Unit::kTrips;
    }
    if (text(i_ + 1) == "one" || c.unit != Unit::kNone || is(i_ + 1, C::kTime)) {
      ++i_;
      append_text(i_);
    }
    cur_.counts.push_back(c);
    return;
  }
  if (w == "again") {
    cur_.counts.push_back(
        {1, Unit::kTimes, false, false, false, true, false, false, false, false, w});
    return;
  }
  if (w == "single" && (is(i_ + 1, C::kTrip) || is(i_ + 1, C::kBucket))) {
    count_phrase(1);
    return;
  }
  // only, more, else, total, per: restrictive or read with a count
}

void Reader::on_ordinal() {
  const std::string& w = text(i_);
  // "dig three buckets: one onto the temporary site, the others into the truck": with no
  // machines spoken of, the rest of the soil.
  if (w == "others" && i_ > 0 && text(i_ - 1) == "the" && last_machines_.empty() &&
      cur_.machines.empty()) {
    cur_.rest = true;
    cur_.soil = true;
    return;
  }
  // "the others stay in their depots": the trucks other than those spoken of last.
  if (w == "others" && i_ > 0 && text(i_ - 1) == "the") {
    std::vector<std::string> ids;
    for (const site::Machine* m : site_.machines_of_type(site::MachineType::kDumpTruck)) {
      if (std::find(last_machines_.begin(), last_machines_.end(), m->id) == last_machines_.end())
        ids.push_back(m->id);
    }
    if (last_machines_.empty() || ids.empty()) {
      unplaced(w, "the others than which? name the machines");
      return;
    }
    add_machine(machine_ref(std::move(ids), site::MachineType::kDumpTruck, "the others"));
    return;
  }
  // "First, ...", "second, load it": the order of the clauses, as written.
  const bool after_the = i_ > 0 && text(i_ - 1) == "the";
  // "the first three go into the truck and the last one onto the temporary site": which
  // of the soil goes where is the order written; the count says how much.
  // ("the first one" is a machine, as "the second one", unless soil is being shared so.)
  const std::optional<int> n_after = number_word(text(i_ + 1));
  const bool counted = n_after && (*n_after > 1 || soil_in_order_) && !machine_noun_at(i_ + 2) &&
                       !is(i_ + 2, C::kTrip) && !is(i_ + 2, C::kMachine);
  // "the first trip takes three, the second one": a count after the ordinal of a trip
  // is that trip's
  if (const std::optional<int> n = ordinal_word(w);
      n && after_the && n_after && ordinal_is_a_trip(*n - 1)) {
    cur_.trip_ordinal = *n - 1;
    return;
  }
  if (after_the && counted) {
    soil_in_order_ = true;
    return;
  }
  if (w == "last" || w == "final") {
    // "dump one bucket on the temporary site last": after the rest of the work
    if (!after_the) {
      cur_.goes_last = true;
      return;
    }
    // "the last truck": the highest-numbered of them
    if (const Word* noun = word(i_ + 1);
        noun != nullptr && noun->word_class == C::kMachine && noun->machine) {
      quant_.ordinal = static_cast<int>(site_.machines_of_type(*noun->machine).size()) - 1;
      quant_.words += (quant_.words.empty() ? "" : " ") + w;
      if (quant_.first_word.empty()) quant_.first_word = w;
      return;
    }
    unplaced(w, "the last of what? say how many (\"the last two buckets\")");
    return;
  }
  // "a second bucket", "a third one": one bucket more, as "another" is (not the second
  // truck)
  if (ordinal_word(w) && i_ > 0 && text(i_ - 1) == "a" &&
      (is(i_ + 1, C::kBucket) || text(i_ + 1) == "one" || text(i_ + 1) == "load")) {
    Count c;
    c.n = 1;
    c.more = true;
    c.unit = Unit::kBuckets;
    c.words = "a " + w + " " + text(i_ + 1);
    append_text(++i_);
    cur_.counts.push_back(c);
    return;
  }
  // ("the first goes to the dumping site": a truck)
  const bool discourse = empty_clause() && !after_the && !machine_noun_at(i_ + 1) &&
                         (punct(i_ + 1) || verb_at(i_ + 1) || is(i_ + 1, C::kLightVerb));
  if (discourse) return;
  // "load the first truck with two buckets and the second with two": the noun left out
  // is a truck's, as in "the second one".
  const std::size_t j = i_ + 1;
  const bool noun_follows = machine_noun_at(j) || text(j) == "one" || is(j, C::kPlaceWord) ||
                            is(j, C::kBucket) || is(j, C::kTrip) || is(j, C::kTime) ||
                            is(j, C::kAdjective) || is(j, C::kSoil);
  // "three trips; the first trip takes two buckets": that trip
  // ("haul four buckets; the first trip takes three, the second one": the trip noun says
  // so, with no count of trips before it)
  if (const std::optional<int> n = ordinal_word(w); n && after_the && is(j, C::kTrip)) {
    cur_.trip_ordinal = *n - 1;
    append_text(++i_);
    return;
  }
  // "both take one bucket, truck 2 first": the machine just named goes first
  const bool after_machine =
      i_ > 0 && !cur_.machines.empty() &&
      (machine_noun_at(i_ - 1) || is(i_ - 1, C::kMachine) || number_word(text(i_ - 1)));
  if (w == "first" && after_machine && (punct(j) || j >= tokens_.size())) {
    cur_.goes_first = true;
    return;
  }
  if (!noun_follows && !after_the) return;  // "first the truck goes ...": the order written
  if (!noun_follows && after_the && w != "other" && (has_predicate() || !out_.clauses.empty())) {
    const auto trucks = site_.machines_of_type(site::MachineType::kDumpTruck);
    if (const std::optional<int> n = ordinal_word(w)) {
      const int k = *n - 1;
      if (ordinal_is_a_trip(k)) {
        cur_.trip_ordinal = k;
        return;
      }
      if (k >= static_cast<int>(trucks.size())) {
        unplaced(w, "the site has " + std::to_string(trucks.size()) + " dump truck" +
                        (trucks.size() == 1 ? "" : "s"));
        return;
      }
      MachineRef m = machine_ref({trucks[static_cast<std::size_t>(k)]->id},
                                 site::MachineType::kDumpTruck, "the " + w);
      add_machine(std::move(m));
    }
    return;
  }
  if (w == "other") {
    quant_.other = true;
  } else {
    if (const std::optional<int> n = ordinal_word(w)) {
      // "the first and (the) second carrier": both ordinals name machines of the noun.
      const bool coordinated =
          quant_.ordinal >= 0 && i_ > 0 &&
          (text(i_ - 1) == "and" || (i_ > 1 && text(i_ - 1) == "the" && text(i_ - 2) == "and"));
      if (coordinated) quant_.coordinated.push_back(quant_.ordinal);
      quant_.ordinal = *n - 1;
    }
  }
  quant_.words += (quant_.words.empty() ? "" : " ") + w;
  if (quant_.first_word.empty()) quant_.first_word = w;
}

bool Reader::ordinal_is_a_trip(int k) const {
  // The nearest clause that counts trips or names several machines decides; one that
  // does both ("both trucks make two trips: the first ...") is read as machines.
  const auto decides = [k](const Clause& c, bool* trip) {
    const bool machines =
        std::any_of(c.machines.begin(), c.machines.end(),
                    [](const MachineRef& m) { return m.distributive || m.ids.size() > 1; });
    // ("the first trip takes three, the second one": a trip named by its ordinal says
    // the ordinals after it are trips too)
    const bool trips = c.trip_ordinal.has_value() ||
                       std::any_of(c.counts.begin(), c.counts.end(), [k](const Count& n) {
                         return n.unit == Unit::kTrips && n.n > k && n.n > 1;
                       });
    *trip = trips && !machines;
    return trips || machines;
  };
  bool trip = false;
  if (decides(cur_, &trip)) return trip;
  for (auto c = out_.clauses.rbegin(); c != out_.clauses.rend(); ++c) {
    if (decides(*c, &trip)) return trip;
  }
  return false;
}

void Reader::on_pronoun() {
  const std::string& w = text(i_);
  if (w == "everything" || w == "anything" || w == "nothing" || w == "none") {
    if (w == "everything") cur_.soil = true;
    if (w == "anything" || w == "nothing") cur_.nothing = true;
    // "put nothing in the truck", "... and none for the truck": no soil there, as "do
    // not put any" would say (not a bucket, as a noun phrase alone would be read);
    // "nothing else", "do nothing" and "nothing goes there" (a subject, its verb after
    // it) keep their own readings.
    const std::string& next = text(i_ + 1);
    const bool subject =
        !has_predicate() && (verb_at(i_ + 1) || is(i_ + 1, C::kModal) || is(i_ + 1, C::kAuxiliary));
    const bool object_of_work = !subject && next != "else" && next != "more" && next != "further" &&
                                !(cur_.light_verb && !cur_.action);
    if ((w == "nothing" || w == "none") && object_of_work) {
      cur_.negated = true;
      cur_.soil = true;
    }
    return;
  }
  if (w == "that" || w == "this") {
    cur_.anaphor = true;
    return;
  }
  MachineRef m;
  m.pronoun = true;
  m.words = w;
  m.after_verb = has_predicate();
  m.instrument = instrument_;
  m.destination = prep_ == Prep::kInto || prep_ == Prep::kTo;
  if (w == "one" && quant_.ordinal >= 0) {
    // "the first one", "the second one": the trucks spoken of
    const auto all = site_.machines_of_type(site::MachineType::kDumpTruck);
    if (quant_.ordinal < static_cast<int>(all.size())) {
      m.ids = {all[static_cast<std::size_t>(quant_.ordinal)]->id};
      m.pronoun = false;
    }
  } else if (w == "one" && quant_.other) {
    m.ids = other_than(site_.machines_of_type(site::MachineType::kDumpTruck));
    m.pronoun = m.ids.empty();
  } else if (w == "one") {
    return;  // "another one": the count was read
  }
  if (negation_ && !has_predicate()) {
    m.excluded = true;
    negation_ = false;
  }
  cur_.anaphor = cur_.anaphor || (w == "it" && cur_.light_verb);
  m.excepted = except_;  // "every truck but the first one"
  except_ = false;
  cur_.machines.push_back(std::move(m));
  prep_ = Prep::kNone;
  quant_ = {};
}

}  // namespace tandem::planner::offline::reader
