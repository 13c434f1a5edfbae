// The clause reader's phrases of several words: connectives ("after that", "as soon
// as", "followed by"), fixed counts ("a couple of", "a total of", "at a time"), bounds
// ("no more than once"), politeness ("if it's no trouble") and relations ("next to").

#include <algorithm>

#include "planner/offline/reader.hpp"

namespace tandem::planner::offline::reader {

bool Reader::multiword() {
  const std::string& w = text(i_);
  const auto take = [&](std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
    i_ += n - 1;
    return true;
  };
  if (w == "after" && text(i_ + 1) == "that") return sequencer(2);
  if (w == "heads" && text(i_ + 1) == "up") return take(2);  // framing: "heads up: ..."
  // "goes back and forth twice": trips, counted as the times say
  if (w == "back" && text(i_ + 1) == "and" && text(i_ + 2) == "forth") {
    cur_.trip_word = true;
    return take(3);
  }
  // "just to be clear", "to be safe": framing
  if (w == "to" && text(i_ + 1) == "be" &&
      (text(i_ + 2) == "clear" || text(i_ + 2) == "safe" || text(i_ + 2) == "honest" ||
       text(i_ + 2) == "sure") &&
      punct(i_ + 3))
    return take(3);
  // "at the end, bring it back", "in the end": the last step, as "finally"
  if ((w == "at" || w == "in") && text(i_ + 1) == "the" && text(i_ + 2) == "end" &&
      text(i_ + 3) != "of")
    return sequencer(3);
  // "as few trips as possible", "as quickly as you can": how, not what; the fewest
  // trips is what the plan makes anyway
  if (w == "as" &&
      (text(i_ + 1) == "few" || text(i_ + 1) == "little" || text(i_ + 1) == "fast" ||
       text(i_ + 1) == "quickly" || text(i_ + 1) == "soon" || text(i_ + 1) == "safely")) {
    std::size_t k = i_ + 2;
    if (is(k, C::kTrip) || is(k, C::kBucket) || text(k) == "moves") ++k;
    if (text(k) == "as" && (text(k + 1) == "possible" || text(k + 1) == "needed"))
      return take(k + 2 - i_);
    if (text(k) == "as" && text(k + 1) == "you" && text(k + 2) == "can") return take(k + 3 - i_);
  }
  if (w == "listen" && text(i_ + 1) == "up") return take(2);  // "okay team, listen up:"
  // "if you don't mind", "if you do not mind": politeness, not a negation
  if (w == "if" && text(i_ + 1) == "you") {
    std::size_t k = i_ + 2;
    if (text(k) == "do" || text(k) == "would") ++k;
    if (text(k) == "not" || text(k) == "n't") ++k;
    if (text(k) == "mind" && (punct(k + 1) || k + 1 >= tokens_.size())) return take(k + 1 - i_);
  }
  // "three buckets between them", "among the three": shared, a total for all of them
  if ((w == "between" || w == "among") && !cur_.counts.empty() &&
      (text(i_ + 1) == "them" || text(i_ + 1) == "themselves" ||
       (text(i_ + 1) == "the" && number_word(text(i_ + 2)) && punct(i_ + 3)))) {
    cur_.counts.back().total = true;
    return take(text(i_ + 1) == "the" ? 3 : 2);
  }
  // "that's all", "that is it", "that's everything": the end of the instruction
  if (w == "that" && text(i_ + 1) == "is" &&
      (text(i_ + 2) == "all" || text(i_ + 2) == "it" || text(i_ + 2) == "everything") &&
      (punct(i_ + 3) || i_ + 3 >= tokens_.size()))
    return take(3);
  // "take a bucket out of the soil pile": from it
  if (w == "out" && text(i_ + 1) == "of") {
    take(2);
    prep_ = Prep::kFrom;
    return true;
  }
  // "zero point five buckets": a part of a bucket
  if (w == "point" && i_ > 0 && number_word(text(i_ - 1)) && number_word(text(i_ + 1))) {
    unplaced(w, "a part of a bucket; tandem counts whole buckets");
    return take(1);
  }
  if (each_time_phrase()) return true;
  // "one bucket ends up at the temporary site": where it arrives
  if ((w == "end" || w == "ends" || w == "ended") && text(i_ + 1) == "up") {
    take(2);
    on_verb(Word{C::kVerb, Action::kArrive, std::nullopt, "arrive",
                 w == "ended" ? Word::Form::kPast : Word::Form::kBase});
    return true;
  }
  // "and after it, truck 2 ...", "after them,": after the work just said
  if (w == "after" && (text(i_ + 1) == "it" || text(i_ + 1) == "them" || text(i_ + 1) == "this") &&
      punct(i_ + 2))
    return sequencer(2);
  // "last, bring it back", "at last": the last step, as "finally" ("the last truck",
  // "the last two" and "put it there last" are read as ordinals).
  if (w == "at" && text(i_ + 1) == "last" && (punct(i_ + 2) || verb_at(i_ + 2)))
    return sequencer(2);
  if (w == "last" && empty_clause() && (punct(i_ + 1) || verb_at(i_ + 1)) &&
      !(i_ > 0 && text(i_ - 1) == "the"))
    return sequencer(1);
  if (w == "before" &&
      (text(i_ + 1) == "that" || text(i_ + 1) == "this" || text(i_ + 1) == "then")) {
    sequencer(2);
    cur_.earlier_than = cur_.sentence_start ? cur_.sentence - 1 : cur_.sentence;
    return true;
  }
  if (w == "as" && text(i_ + 1) == "soon" && text(i_ + 2) == "as") {
    i_ += 2;
    subordinate(Link::kAfter);
    return true;
  }
  if (w == "as" && text(i_ + 1) == "well") return take(2);
  // "one after the other", "one after another": the order is the order written
  if (w == "one" && text(i_ + 1) == "after") {
    const std::size_t k = text(i_ + 2) == "the" ? i_ + 3 : i_ + 2;
    if (text(k) == "other" || text(k) == "another") return take(k + 1 - i_);
  }
  if (w == "one" && text(i_ + 1) == "by" && text(i_ + 2) == "one") return take(3);
  if (w == "in" && (text(i_ + 1) == "turn" || text(i_ + 1) == "turns")) return take(2);
  // "taking turns", "take turns": the trucks share the trips, as they do anyway
  if ((w == "take" || w == "taking" || w == "takes") && text(i_ + 1) == "turns") return take(2);
  if (w == "go" && text(i_ + 1) == "ahead") return take(2);
  // "if it's not too much trouble", "if it's no bother": politeness, not a condition.
  if (w == "if" && text(i_ + 1) == "it" && text(i_ + 2) == "is") {
    std::size_t k = i_ + 3;
    if (text(k) == "not" || text(k) == "no") ++k;
    if (text(k) == "too" && text(k + 1) == "much") k += 2;
    if (text(k) == "trouble" || text(k) == "bother" || text(k) == "problem")
      return take(k + 1 - i_);
  }
  if (w == "make" && text(i_ + 1) == "sure") return take(2);
  // "arrange for one bucket to be placed there", "see to it that the truck is loaded"
  if (w == "arrange" && text(i_ + 1) == "for") return take(2);
  if (w == "see" && text(i_ + 1) == "to" && text(i_ + 2) == "it") return take(3);
  if (w == "carry" && text(i_ + 1) == "out") {
    take(2);
    cur_.light_verb = true;
    return true;
  }
  if (w == "next" && text(i_ + 1) == "to") return relation(2);
  // "put two in the truck and the rest on the temporary site": what is left of the soil
  const bool after_the = i_ > 0 && text(i_ - 1) == "the";
  if (after_the &&
      (w == "rest" || w == "remainder" || (w == "remaining" && !number_word(text(i_ + 1))))) {
    cur_.rest = true;
    cur_.soil = true;
    std::size_t n = 1;
    if (w == "remaining" &&
        (is(i_ + 1, C::kBucket) || is(i_ + 1, C::kSoil) || text(i_ + 1) == "ones"))
      n = 2;  // "the remaining buckets"
    else if (text(i_ + 1) == "of" && (is(i_ + 2, C::kPronoun) || is(i_ + 2, C::kSoil)))
      n = 3;  // "the rest of them", "the rest of soil"
    else if (text(i_ + 1) == "of" && is(i_ + 2, C::kDeterminer) &&
             (is(i_ + 3, C::kSoil) || is(i_ + 3, C::kBucket)))
      n = 4;  // "the rest of the soil"
    return take(n);
  }
  // "the next two into the truck": the soil after what was spoken of, counted
  if ((w == "next" || w == "remaining") && i_ > 0 && text(i_ - 1) == "the" &&
      number_word(text(i_ + 1)).has_value())
    return take(1);
  if (w == "in" && text(i_ + 1) == "front" && text(i_ + 2) == "of") return relation(3);
  // "don't dig more than that", "no more than needed": the work asked for keeps it.
  if (w == "more" && text(i_ + 1) == "than" && (negation_ || cur_.negated) &&
      (text(i_ + 2) == "that" || text(i_ + 2) == "this" || text(i_ + 2) == "needed" ||
       text(i_ + 2) == "necessary" || text(i_ + 2) == "required" || text(i_ + 2) == "asked")) {
    bound_only_ = true;
    return take(3);
  }
  // "at most two buckets per trip", "up to three at a time", "no more than two a
  // trip": a limit on each trip, the trips taken as few as it allows.
  const bool at_most = (w == "at" && text(i_ + 1) == "most") || (w == "up" && text(i_ + 1) == "to");
  const bool no_more = w == "more" && text(i_ + 1) == "than" && negation_ && !cur_.negated &&
                       i_ > 0 && text(i_ - 1) == "no";
  if ((at_most || no_more) && number_word(text(i_ + 2))) {
    if (no_more) negation_ = false;
    bound_next_ = true;
    bound_words_ = no_more ? "no more than" : w + " " + text(i_ + 1);
    return take(2);
  }
  // "do not dig more than once", "no more than two buckets": a bound on the work.
  if (w == "more" && text(i_ + 1) == "than" && (negation_ || cur_.negated)) {
    const std::string& n = text(i_ + 2);
    std::optional<int> bound = number_word(n);
    if (n == "once" || n == "twice" || n == "thrice")
      bound = n == "once" ? 1 : n == "twice" ? 2 : 3;
    if (bound) {
      std::size_t k = 3;
      if (is(i_ + k, C::kTime) || is(i_ + k, C::kBucket)) ++k;
      cur_.at_most = *bound;
      return take(k);
    }
  }
  // "a dozen buckets", "half a dozen buckets": twelve, six
  if ((w == "a" && text(i_ + 1) == "dozen") ||
      (w == "half" && text(i_ + 1) == "a" && text(i_ + 2) == "dozen")) {
    const bool half = w == "half";
    take(half ? 3 : 2);  // now at "dozen"
    count_phrase(half ? 6 : 12);
    cur_.counts.back().words = half ? "half a dozen" : "a dozen";
    if (text(i_ + 1) == "of") ++i_;  // "a dozen of them"
    return true;
  }
  // "a couple of buckets", "a pair of buckets": two of them
  if (w == "a" && (text(i_ + 1) == "couple" || text(i_ + 1) == "pair") && text(i_ + 2) == "of") {
    const std::string noun = text(i_ + 1);
    take(3);  // now at "of"
    count_phrase(2);
    Count& c = cur_.counts.back();
    c.words = "a " + noun + " " + c.words;
    return true;
  }
  // "for the record,", "thanks in advance": framing
  if (w == "for" && text(i_ + 1) == "the" && text(i_ + 2) == "record") return take(3);
  if (w == "in" && text(i_ + 1) == "advance" && i_ > 0 && is(i_ - 1, C::kPoliteness))
    return take(2);
  // "send them all there in one go": one trip
  if (w == "in" && (text(i_ + 1) == "one" || text(i_ + 1) == "a") &&
      (text(i_ + 2) == "go" || (text(i_ + 2) == "single" && text(i_ + 3) == "go"))) {
    const std::size_t n = text(i_ + 2) == "go" ? 3 : 4;
    take(n);
    Count c;
    c.unit = Unit::kTrips;
    c.words = n == 3 ? "in one go" : "in a single go";
    cur_.counts.push_back(c);
    return true;
  }
  // "a load of two buckets": the count is the buckets; the load is what they make.
  if (w == "a" && (text(i_ + 1) == "load" || is(i_ + 1, C::kTrip)) && text(i_ + 2) == "of" &&
      number_word(text(i_ + 3)) && is(i_ + 4, C::kBucket))
    return take(3);
  // "three times in a row", "back to back": the order written, as the times are anyway
  if (w == "in" && text(i_ + 1) == "a" && text(i_ + 2) == "row") return take(3);
  if (w == "back" && text(i_ + 1) == "to" && text(i_ + 2) == "back") return take(3);
  if (w == "in" && text(i_ + 1) == "succession") return take(2);
  // "followed by dump truck 1 with two buckets": then that, as "then dump truck 1 ..."
  if (w == "followed" && text(i_ + 1) == "by") return sequencer(2);
  // "under no circumstances dump there", "at no time", "by no means": never
  const bool never = (w == "under" && text(i_ + 1) == "no" && text(i_ + 2) == "circumstances") ||
                     (w == "at" && text(i_ + 1) == "no" && text(i_ + 2) == "time") ||
                     (w == "by" && text(i_ + 1) == "no" && text(i_ + 2) == "means") ||
                     (w == "in" && text(i_ + 1) == "no" && text(i_ + 2) == "case");
  if (never) {
    take(3);
    negation_ = true;
    return true;
  }
  // "the same way", "in the same way": the work before, as "the same"
  if (w == "same" && (text(i_ + 1) == "way" || text(i_ + 1) == "manner")) {
    cur_.anaphor = true;
    return take(2);
  }
  if (w == "a" && text(i_ + 1) == "total" && text(i_ + 2) == "of") {
    total_next_ = true;
    return take(3);
  }
  if ((w == "in" && (text(i_ + 1) == "total" || text(i_ + 1) == "all")) || w == "altogether") {
    if (!cur_.counts.empty()) cur_.counts.back().total = true;
    return take(w == "in" ? 2 : 1);
  }
  if (w == "at" && text(i_ + 1) == "a" && text(i_ + 2) == "time") {
    if (!cur_.counts.empty()) cur_.counts.back().per_trip = true;
    return take(3);
  }
  if ((w == "per" || w == "each" || w == "every") &&
      (is(i_ + 1, C::kTrip) || text(i_ + 1) == "load" || text(i_ + 1) == "visit")) {
    if (!cur_.counts.empty()) cur_.counts.back().per_trip = true;
    return take(2);
  }
  if (w == "each" && text(i_ + 1) == "time") return take(2);
  // "at any other place", "in another spot": elsewhere than the places named
  if ((w == "other" || w == "another") && (text(i_ + 1) == "place" || text(i_ + 1) == "places" ||
                                           text(i_ + 1) == "spot" || text(i_ + 1) == "location")) {
    cur_.elsewhere = true;
    return take(2);
  }
  // "every two buckets", "after every second bucket", "every bucket": a trip each time
  // that many are loaded.
  // "putting every bucket into the truck": all of them, the object of the put.
  if (w == "every" && is(i_ + 1, C::kBucket) && cur_.action == Action::kPut) {
    cur_.soil = true;
    return take(2);
  }
  if (w == "every") {
    std::optional<int> n =
        is(i_ + 1, C::kBucket) ? std::optional<int>(1) : number_word(text(i_ + 1));
    if (!n) n = ordinal_word(text(i_ + 1));  // "every second": every two
    const std::size_t unit = is(i_ + 1, C::kBucket) ? i_ + 1 : i_ + 2;
    if (n && *n > 0 && (is(unit, C::kBucket) || text(unit) == "load" || text(unit) == "loads")) {
      Count c;
      c.n = *n;
      c.unit = Unit::kBuckets;
      c.per_trip = true;
      for (std::size_t k = i_; k <= unit; ++k) c.words += (k == i_ ? "" : " ") + text(k);
      cur_.counts.push_back(std::move(c));
      return take(unit + 1 - i_);
    }
  }
  // "where it is", and "the truck stays where it is (was, gets) loaded": where it is
  // then, no loading of its own
  const std::string& be = text(i_ + 2);
  const Word* done = word(i_ + 3);
  const bool participle = done != nullptr && done->word_class == C::kVerb &&
                          done->form == Word::Form::kPast && !punct(i_ + 3);
  const bool is_now = be == "is" || be == "are" || be == "stands";
  const bool was = be == "was" || be == "were" || be == "gets" || be == "got";
  if (w == "where" && (text(i_ + 1) == "it" || text(i_ + 1) == "they") &&
      (is_now || (was && participle))) {
    cur_.places.push_back(
        {"", Prep::kAt, has_predicate(), true, std::nullopt, "where it is", false});
    return take(participle ? 4 : 3);
  }
  // "return the truck to where it started", "to its starting point": the place the
  // machine spoken of started at.
  const bool they = text(i_ + 1) == "it" || text(i_ + 1) == "they";
  if (w == "where" && they &&
      (text(i_ + 2) == "started" || text(i_ + 2) == "began" ||
       (text(i_ + 2) == "came" && text(i_ + 3) == "from"))) {
    cur_.places.push_back(
        {"", prep_, has_predicate(), false, std::nullopt, "where it started", true});
    return take(text(i_ + 2) == "came" ? 4 : 3);
  }
  const bool start_word = w == "initial" || w == "home" || w == "starting" || w == "original";
  const auto truck = [](const MachineRef& m) { return m.type == site::MachineType::kDumpTruck; };
  // "truck 2 ... and returns to its starting position": whose, by the machines named last
  const bool its =
      i_ > 0 && is(i_ - 1, C::kPossessive) && cur_.machines.empty() && !last_machines_.empty() &&
      std::all_of(last_machines_.begin(), last_machines_.end(), [&](const std::string& id) {
        const site::Machine* m = site_.find_machine(id);
        return m != nullptr && m->type == site::MachineType::kDumpTruck;
      });
  const bool of_truck = std::any_of(cur_.machines.begin(), cur_.machines.end(), truck) || its;
  if (start_word && of_truck &&
      (text(i_ + 1) == "position" || text(i_ + 1) == "point" || text(i_ + 1) == "place" ||
       text(i_ + 1) == "spot" || text(i_ + 1) == "location")) {
    cur_.places.push_back(
        {"", prep_, has_predicate(), false, std::nullopt, w + " " + text(i_ + 1), true});
    return take(2);
  }
  if (start_word &&
      (is(i_ + 1, C::kPose) || text(i_ + 1) == "position" || text(i_ + 1) == "state")) {
    cur_.initial_pose = true;
    return take(2);
  }
  if (w == "current" && is(i_ + 1, C::kPlaceWord)) {
    cur_.places.push_back(
        {"", prep_, has_predicate(), true, std::nullopt, "current location", false});
    return take(2);
  }
  return false;
}

bool Reader::each_time_phrase() {
  const std::string& w = text(i_);
  const auto each = [](const std::string& s) { return s == "each" || s == "every"; };
  std::size_t n = 0;
  if (each(w) && is(i_ + 1, C::kTime)) {
    n = 2;  // "each time", "every time"
  } else if (w == "after" && each(text(i_ + 1)) &&
             (is(i_ + 2, C::kBucket) || is(i_ + 2, C::kTime) || text(i_ + 2) == "load" ||
              text(i_ + 2) == "loading" || text(i_ + 2) == "one")) {
    n = 3;  // "after each load", "after every bucket"
  } else {
    return false;
  }
  const bool empty = empty_clause();
  for (std::size_t k = 0; k < n; ++k) {
    if (!empty) append_text(i_ + k);
  }
  i_ += n - 1;
  // "each time it is loaded," "every time the truck gets a bucket": a clause of its
  // own, of the loading it counts; it names no more work.
  const std::size_t first = i_ + 1;
  const bool subject =
      is(first, C::kPronoun) || is(first, C::kDeterminer) || machine_noun_at(first);
  std::size_t end = first;
  bool verb = false;
  while (end < tokens_.size() && !punct(end)) {
    verb = verb || verb_at(end) || is(end, C::kAuxiliary);
    ++end;
  }
  if (subject && verb) {
    for (std::size_t k = first; k < end; ++k) {
      const Word* v = word(k);
      const bool loading = v == nullptr || v->word_class != C::kVerb ||
                           *v->action == Action::kPut || *v->action == Action::kDig ||
                           *v->action == Action::kReceive;
      if (!loading) {
        unplaced(text(k),
                 "'each time' is read only of the loading before it ('each time it "
                 "is loaded'); say what is done after each load");
        return true;
      }
    }
    i_ = end - 1;
  }
  if (has_predicate()) {
    cur_.each_time = true;
  } else {
    each_time_next_ = true;
  }
  return true;
}

}  // namespace tandem::planner::offline::reader
