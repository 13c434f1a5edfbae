// The clause reader's handling of each word class: verbs and the nouns spelt like
// them, prepositions and adverbs (quantifiers, ordinals and pronouns are in
// reader_quantifiers.cpp, conjunctions and subordinators in reader_connectives.cpp).

#include <algorithm>
#include <cctype>

#include "common/suggest.hpp"
#include "planner/offline/reader.hpp"

namespace tandem::planner::offline::reader {

void Reader::unknown_word() {
  const std::string& word = text(i_);
  if (word.size() > 1 && word[0] == '-' && std::all_of(word.begin() + 1, word.end(), ::isdigit)) {
    unplaced(word, "a count cannot be negative");
    return;
  }
  const bool digits_and_point =
      std::all_of(word.begin(), word.end(), [](char c) { return ::isdigit(c) || c == '.'; });
  if (digits_and_point && word.find('.') != std::string::npos) {
    unplaced(word, "a count is whole: a bucket or a trip is not split into parts");
    return;
  }
  std::vector<std::string> candidates = lexicon_lemmas();
  for (const SitePhrase& p : phrases_) {
    for (const std::string& w : p.words) candidates.push_back(w);
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::string suggestion = common::closest_name(text(i_), candidates);
  if (suggestion == text(i_)) {
    // A word of a place's name, without the rest of one.
    unplaced(text(i_), "it is part of a place's name here, but no name of the site follows it");
    return;
  }
  unplaced(text(i_), "no verb, machine, place or count of the site means that", suggestion);
}

bool Reader::noun_use(std::size_t i) const {
  if (i == 0) return false;
  const std::size_t p = i - 1;
  if (p == floating_quantifier_) return false;
  // "two scoops", "one scoop": a verb's spelling counted is its noun
  const std::optional<int> n = number_word(text(p));
  const Form form = word(i)->form;
  const bool counted =
      n.has_value() && !word(i)->lemma.empty() &&
      (form == Form::kThird || form == Form::kPlural || (*n == 1 && form == Form::kBase)) &&
      !(p > 0 && machine_noun_at(p - 1));
  // "its parking place": a verb's spelling right after a place's name names that place;
  // "only" is an adverb before a verb ("only use truck 1"), a quantifier before a noun
  const bool after_place = i == after_place_ && word(i)->lemma == "place";
  // "once that is done load the truck": "done" and "ready" only follow a verb
  const bool attributive = is(p, C::kAdjective) && text(p) != "done" && text(p) != "ready";
  return is(p, C::kDeterminer) || is(p, C::kPossessive) || counted || attributive || after_place ||
         (is(p, C::kQuantifier) && text(p) != "only") || is(p, C::kActionNoun) ||
         (text(p) == "and" && !cur_.named_actions.empty());
}

void Reader::on_word(const Word& w) {
  switch (w.word_class) {
    case C::kVerb:
      on_verb(w);
      return;
    case C::kActionNoun:
      if (!negation_ || has_predicate()) {
        cur_.named_actions.push_back(*w.action);
        return;
      }
      // "without levelling": the negated action itself.
      set_action(w, Form::kGerund);
      return;
    case C::kLightVerb:
      if (text(i_ + 1) == "not" || (text(i_ + 1) == "never")) return;  // "do not"
      // "haul four buckets, making two runs": a participle that only counts the trips of
      // the clause before it is part of that clause, not more work.
      if (w.form == Form::kGerund && cur_.comma_start && empty_clause() && !out_.clauses.empty() &&
          only_trip_count_from(i_ + 1)) {
        cur_ = std::move(out_.clauses.back());
        out_.clauses.pop_back();
        return;
      }
      if (has_predicate() && !cur_.light_verb) next_clause(true);
      cur_.light_verb = true;
      if (negation_) {
        cur_.negated = true;
        negation_ = false;
      }
      return;
    case C::kPoliteness:
      // "when you get a chance", "if you have a moment": the verb is an idiom's.
      if (i_ > 0 && (text(i_ - 1) == "a" || text(i_ - 1) == "an")) cur_.framing = true;
      return;
    case C::kKeep:
      if (w.lemma == "keep" &&
          (machine_noun_at(skip_modifiers(i_ + 1)) || is(i_ + 1, C::kPronoun))) {
        // "keep the truck where it is", "keep it at the loading site": it stays
        Word stay = w;
        stay.word_class = C::kVerb;
        stay.action = Action::kStay;
        on_verb(stay);
      } else if (w.lemma == "keep" &&
                 (is(skip_modifiers(i_ + 1), C::kSoil) || text(skip_modifiers(i_ + 1)) == "load")) {
        cur_.keeps_soil = true;  // "keep the load in the truck": where it is, no work
      }
      return;
    case C::kModal:
      // "the truck can take two per trip": what a machine is able to do, not work
      // ("can you load it": a request)
      if ((w.lemma == "can" || w.lemma == "could") && !has_predicate() && !cur_.machines.empty())
        cur_.ability = true;
      return;
    case C::kManner:
    case C::kCausative:
    case C::kAttitude:
    case C::kSpeaker:
    case C::kDiscourse:
      return;
    case C::kAuxiliary:
      if ((w.lemma == "hold" || w.lemma == "contain") && empty_clause()) {
        // "hold the truck there": a command tandem has no verb for.
        unplaced(text(i_),
                 "read only as a state ('until it holds two buckets'); say what the "
                 "machine is to do");
        return;
      }
      passive_aux_ = true;
      return;
    case C::kDistribute:
      on_distribute(w);
      return;
    case C::kGenericWork:
      return;  // "the whole thing", "the same sequence": read with the verb
    case C::kMachine:
      return;  // handled as a phrase
    case C::kSoil:
      cur_.soil = true;
      cur_.soil_again = cur_.soil_again || demonstrative_before();
      prep_ = Prep::kNone;
      return;
    case C::kBed:
      cur_.bed = true;
      prep_ = Prep::kNone;
      return;
    case C::kPose:
      return;
    case C::kBucket:
      cur_.soil = true;  // "the bucket", "every bucket", "that bucket"
      if (quant_.ordinal >= 0) {
        cur_.ordinal_bucket = quant_.ordinal + 1;  // "the second bucket"
        // "put the first bucket there and the second one in the truck": buckets in order
        soil_in_order_ = true;
      }
      cur_.soil_again = cur_.soil_again || demonstrative_before();
      return;
    case C::kTrip:
      cur_.trip_word = true;
      return;
    case C::kTime:
    case C::kPlaceWord:
      return;
    case C::kDeterminer:
      if (text(i_) == "some" || text(i_) == "any") {
        // "haul some buckets", "a few trips": how many is not said; one is not guessed
        const Word* noun = word(skip_modifiers(i_ + 1));
        const bool counted_noun = noun != nullptr && noun->form == Form::kPlural &&
                                  (noun->word_class == C::kBucket || noun->word_class == C::kTrip ||
                                   noun->word_class == C::kTime || noun->lemma == "load");
        if (counted_noun) {
          unplaced(text(i_), "how many? say the number of " + text(skip_modifiers(i_ + 1)));
          return;
        }
      }
      if (text(i_) == "a" || text(i_) == "an") {
        if (is(i_ + 1, C::kBucket) || is(i_ + 1, C::kTrip) || text(i_ + 1) == "load") {
          count_phrase(1);
          return;
        }
        if (text(i_ + 1) == "single" && (is(i_ + 2, C::kTrip) || is(i_ + 2, C::kBucket))) {
          ++i_;
          append_text(i_);
          count_phrase(1);
          return;
        }
      }
      if ((text(i_) == "any" || text(i_) == "every") && machine_noun_at(skip_modifiers(i_ + 1))) {
        quant_.distributive = true;  // "without using any carrier"
        quant_.words += (quant_.words.empty() ? "" : " ") + text(i_);
        if (quant_.first_word.empty()) quant_.first_word = text(i_);
        return;
      }
      if (text(i_) == "the" && text(i_ + 1) == "dump" && !machine_noun_at(i_ + 1)) {
        append_text(i_ + 1);
        ++i_;
        add_place_of_kind(site::PlaceKind::kDumpingSite, "dump");
        return;
      }
      if (text(i_) == "that" || text(i_) == "this") {
        const std::size_t j = i_ + 1;
        const bool noun = is(j, C::kBucket) || is(j, C::kSoil) || is(j, C::kGenericWork) ||
                          machine_noun_at(j) || is(j, C::kTrip) || text(j) == "load";
        if (!noun) cur_.anaphor = true;
      }
      return;
    case C::kPossessive:
      possessive_ = true;
      return;
    case C::kPronoun:
      on_pronoun();
      return;
    case C::kSize:
      // "just a small job:": the size of the request; "a small load" is no count.
      if (!is(i_ + 1, C::kDiscourse))
        unplaced(text(i_), "a size tandem does not measure; say how many buckets");
      return;
    case C::kRelative: {
      // "into the truck, which then dumps": the machine just named does what follows; a
      // relative clause of the soil or a place is not read.
      std::size_t p = i_;
      if (p > 0 && text(p - 1) == ",") --p;
      const bool machine = p > 0 && (machine_noun_at(p - 1) || is(p - 1, C::kMachine) ||
                                     (p > 1 && number_word(text(p - 1)) && machine_noun_at(p - 2)));
      if (!machine) {
        unplaced(text(i_),
                 "a relative clause is read only of the machine just named; say what "
                 "is done in a clause of its own");
        return;
      }
      on_pronoun();
      return;
    }
    case C::kPreposition:
      on_preposition();
      return;
    case C::kConjunction:
      on_conjunction();
      return;
    case C::kSequencer:
      sequencer(1, /*appended=*/true);
      return;
    case C::kSubordinator:
      on_subordinator();
      return;
    case C::kNegation:
      if (text(i_) == "no" && is(i_ + 1, C::kPlaceWord)) return;
      negation_ = true;  // "without the truck": the machine phrase that follows is excluded
      return;
    case C::kQuantifier:
      on_quantifier();
      return;
    case C::kOrdinal:
      on_ordinal();
      return;
    case C::kAdverb:
      on_adverb();
      return;
    case C::kAdjective:
      if (text(i_) == "same") cur_.anaphor = true;
      if (text(i_) == "parked") {
        cur_.places.push_back(
            {"", Prep::kAt, has_predicate(), true, std::nullopt, "parked", false});
      }
      return;
    case C::kNumber:
      return;
  }
}

void Reader::set_action(const Word& w, Form form) {
  const Action a = *w.action;
  cur_.lemma = w.lemma;
  cur_.action = a;
  cur_.form = form;
  if (negation_) cur_.negated = true;
  negation_ = false;
  const bool after_subject = !cur_.machines.empty() || passive_aux_;
  cur_.passive = form == Form::kPast && after_subject;
  passive_aux_ = false;
  prep_ = Prep::kNone;
}

void Reader::on_verb(const Word& w) {
  // "into the truck waiting at the loading zone": a participle of staying right after
  // the machine it describes says where that machine is, not more work.
  if (*w.action == Action::kStay && w.form == Form::kGerund && has_predicate() && i_ > 0 &&
      (is(i_ - 1, C::kMachine) || (i_ > 1 && machine_noun_at(i_ - 2))))
    return;
  // "send the loaded truck": a past participle before a machine's noun describes it.
  if (w.form == Form::kPast && i_ > 0 &&
      (is(i_ - 1, C::kDeterminer) || is(i_ - 1, C::kPossessive)) && machine_noun_at(i_ + 1))
    return;
  // "make two trips to the dumping site, carrying one bucket per trip": a participle
  // that only says what each trip carries is part of the clause before it.
  if (w.form == Form::kGerund && cur_.comma_start && empty_clause() && !out_.clauses.empty() &&
      only_load_per_trip_from(i_ + 1)) {
    cur_ = std::move(out_.clauses.back());
    out_.clauses.pop_back();
    return;
  }
  // "drive the truck to the dumping site empty", "send it back empty": how a machine
  // travels, not a dump; "... and empty it" is the verb.
  const bool travels = cur_.action == Action::kDrive || cur_.action == Action::kConvey ||
                       cur_.action == Action::kReturn;
  if (w.lemma == "empty" && w.form == Form::kBase && travels && i_ > 0 && !punct(i_ - 1) &&
      !is(i_ - 1, C::kConjunction) && !is(i_ - 1, C::kSequencer) && !is(i_ - 1, C::kModal) &&
      text(i_ - 1) != "to")
    return;
  // "truck 2 stays loaded", "leave it loaded at the loading site": the state it is
  // left in, not more work.
  if (w.form == Form::kPast && (cur_.action == Action::kStay || cur_.action == Action::kLeave) &&
      i_ > 0 && (verb_at(i_ - 1) || machine_noun_at(i_ - 1) || is(i_ - 1, C::kPronoun)))
    return;
  // "the truck stays put": an idiom of staying, not a put
  if (w.lemma == "put" && cur_.action == Action::kStay && i_ > 0 && verb_at(i_ - 1)) return;
  // Nouns spelt like verbs: "the load", "two loads", "its place", "the dumping".
  if (noun_use(i_) && (w.form != Form::kPast || text(i_ - 1) != "the")) {
    const NounSense sense = noun_sense(w.lemma);
    if (sense == NounSense::kSoil && w.form != Form::kGerund) {
      cur_.soil = true;  // "the load", "its load"
      return;
    }
    if (sense == NounSense::kNothing || w.form == Form::kPast) return;  // "the empty truck"
    if (w.form == Form::kGerund || w.form == Form::kBase || w.form == Form::kPlural) {
      cur_.named_actions.push_back(*w.action);  // "the loading and hauling sequence"
      return;
    }
  }
  // "get the excavator to dig": the machine does the verb that follows; "get the truck
  // loaded": the participle after the machine is the work, done to it.
  // "six buckets must get to the dumping site": they arrive there
  if (w.lemma == "get" && text(i_ + 1) == "to" && !verb_at(i_ + 2) && cur_.machines.empty()) {
    Word arrive = w;
    arrive.action = Action::kArrive;
    arrive.lemma = "arrive";
    on_verb(arrive);
    return;
  }
  if (*w.action == Action::kReceive) {
    for (std::size_t k = i_ + 1; k < std::min(tokens_.size(), i_ + 7) && !punct(k); ++k) {
      if (text(k) == "to" && verb_at(k + 1)) return;
      const bool machine_before = k > i_ + 1 && (machine_noun_at(k - 1) || is(k - 1, C::kMachine) ||
                                                 is(k - 1, C::kPronoun));
      if (machine_before && is(k, C::kVerb) && word(k)->form == Form::kPast) return;
      // "get the truck to the dumping site", "get it back": the machine is brought there.
      const bool brought = text(k) == "to" || text(k) == "back" || text(k) == "over";
      if (w.lemma == "get" && machine_before && brought) {
        Word bring = w;
        bring.action = Action::kDrive;
        on_verb(bring);
        return;
      }
      if (!(is(k, C::kDeterminer) || machine_noun_at(k) || is(k, C::kMachine) ||
            number_word(text(k)) || is(k, C::kOrdinal) || (k == i_ + 1 && is(k, C::kPronoun))))
        break;
    }
  }
  // "the truck loaded once": a past participle right after its object is passive.
  if (*w.action == Action::kReceive && verb_at(i_ + 1) && word(i_ + 1)->form == Form::kPast) {
    passive_aux_ = true;  // "gets loaded"
    return;
  }
  if (*w.action == Action::kUse && has_predicate() && !negation_) {
    instrument_ = true;  // "carry five buckets ... using dump truck 1"
    return;
  }
  if (has_predicate()) {
    if (cur_.action == Action::kUse && !cur_.light_verb) {
      // "use two dump trucks to excavate": the machines do the work that follows.
      for (MachineRef& m : cur_.machines) {
        m.instrument = true;
        m.distributive = false;  // the trucks share the work
      }
      set_action(w, w.form);
      return;
    }
    if (cur_.light_verb && !cur_.action && cur_.named_actions.empty()) {
      set_action(w, w.form);
      return;
    }
    // A second verb: a new clause ("send it to the dumping site to unload").
    const bool negation = negation_;
    next_clause(true);
    negation_ = negation;
  }
  set_action(w, w.form);
}

void Reader::on_preposition() {
  const std::string& w = text(i_);
  if (w == "to" && (verb_at(i_ + 1) || is(i_ + 1, C::kKeep))) return;  // an infinitive
  if (w == "of" || w == "via" || w == "through") return;
  if (w == "with" || w == "by") {
    instrument_ = true;
    return;
  }
  if (w == "between") {
    // "back and forth between the loading site and the dumping site": from one to the
    // other
    const std::size_t first = place_words_at(i_ + 1);
    std::size_t at = i_ + 1 + first;
    while (at < tokens_.size() && is(at, C::kDeterminer)) ++at;
    // (of a drive or haul only: "put one between the mound and the pit" is a place
    // relative to others)
    const bool goes =
        cur_.trip_word ||
        (cur_.action && (*cur_.action == Action::kDrive || *cur_.action == Action::kCarry ||
                         *cur_.action == Action::kConvey || *cur_.action == Action::kArrive));
    if (goes && first > 0 && text(at) == "and" && place_words_at(at + 1) > 0) {
      prep_ = Prep::kFrom;
      between_and_ = at;
      return;
    }
  }
  if (w == "between" || w == "near" || w == "beside") {
    relation(1, true);
    return;
  }
  if (w == "in" && is(i_ + 1, C::kTrip)) return;
  // "send it to the." names no destination: the clause's end comes where its place
  // should be. Refused, not planned to a default place (a bare "from." is left alone:
  // "where it came from" ends a clause so).
  const std::size_t object = skip_modifiers(i_ + 1);
  const bool at_end = object >= tokens_.size() || punct(object);
  const bool destination =
      w == "to" || w == "into" || w == "onto" || w == "toward" || w == "towards" || w == "inside";
  if (at_end && (destination || object > i_ + 1)) {
    std::string words = w;
    for (std::size_t k = i_ + 1; k < object; ++k) words += " " + text(k);
    unplaced(words, "nothing after it names the place or machine it means");
    return;
  }
  prep_ = w == "at" || w == "in" || w == "on"           ? Prep::kAt
          : w == "into" || w == "onto" || w == "inside" ? Prep::kInto
          : w == "from"                                 ? Prep::kFrom
                                                        : Prep::kTo;
  if (w == "in" || w == "on") {
    // "put it in the truck", "load it on the truck": a container is a destination.
    const std::size_t j = skip_modifiers(i_ + 1);
    if (machine_noun_at(j) || is(j, C::kBed) || is(j, C::kPronoun)) prep_ = Prep::kInto;
  }
}

bool Reader::only_trip_count_from(std::size_t j) const {
  const bool counted = text(j) == "a" || number_word(text(j)).has_value();
  if (!counted) return false;
  ++j;
  if (text(j) == "single") ++j;
  return is(j, C::kTrip) && (j + 1 >= tokens_.size() || punct(j + 1));
}

bool Reader::only_load_per_trip_from(std::size_t j) const {
  const bool counted = text(j) == "a" || number_word(text(j)).has_value();
  if (!counted) return false;
  ++j;
  if (text(j) == "single") ++j;
  if (!(is(j, C::kBucket) || text(j) == "load" || text(j) == "loads")) return false;
  ++j;
  if (!(text(j) == "per" || text(j) == "each" || text(j) == "every" || text(j) == "a"))
    return false;
  ++j;
  return is(j, C::kTrip) && (j + 1 >= tokens_.size() || punct(j + 1));
}

bool Reader::counted_after_machine(std::size_t j) const {
  std::size_t k = j;
  while (k < tokens_.size() && (machine_noun_at(k) || is(k, C::kMachine))) ++k;
  if (number_word(text(k)) && !is(k + 1, C::kTime) && !is(k + 1, C::kBucket)) ++k;
  return verb_at(k) || number_word(text(k)).has_value() || text(k) == "once" ||
         text(k) == "twice" || text(k) == "thrice" || is(k, C::kModal) || is(k, C::kQuantifier);
}

void Reader::on_adverb() {
  const std::string& w = text(i_);
  if (w == "evenly" || w == "equally" || w == "equal") out_.even_trips = w;
  if (w == "there") {
    if (!last_place_.empty()) {
      cur_.places.push_back(
          {last_place_, Prep::kAt, has_predicate(), false, std::nullopt, "there"});
    }
  } else if (w == "here") {
    cur_.places.push_back({"", Prep::kAt, has_predicate(), true, std::nullopt, "here", false});
  } else if (w == "back") {
    cur_.back = true;
    // "and back again": back, not the work once more
    if (text(i_ + 1) == "again") append_text(++i_);
  } else if (w == "anywhere") {
    cur_.nothing = true;
    if (text(i_ + 1) == "else") cur_.elsewhere = true;
  } else if (w == "elsewhere") {
    cur_.elsewhere = true;
  }
}

}  // namespace tandem::planner::offline::reader
