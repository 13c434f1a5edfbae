// The clause reader's connectives: conjunctions that join clauses or phrases,
// subordinators that order a clause against its main one, and the verbs that share soil
// out over trips.

#include "planner/offline/reader.hpp"

namespace tandem::planner::offline::reader {

void Reader::on_conjunction() {
  if (i_ == between_and_) {
    prep_ = Prep::kTo;  // "between A and B": to B
    return;
  }
  // "all but truck 2", "every carrier except the first": those named before, less these.
  if (text(i_) == "but" || text(i_) == "except") {
    std::size_t j = i_ + 1;
    if (text(j) == "for") ++j;
    const bool plural_before = !cur_.machines.empty() && (cur_.machines.back().distributive ||
                                                          cur_.machines.back().ids.size() > 1);
    const std::size_t noun = skip_modifiers(j);
    const bool machine_next = machine_noun_at(noun) || is(noun, C::kMachine) ||
                              (is(noun, C::kOrdinal) && text(noun + 1) == "one");
    if (plural_before && is(noun, C::kOrdinal) && !machine_next) {
      unplaced(text(noun), "say which machine is left out by its name ('except truck 1')");
      return;
    }
    if (plural_before && machine_next) {
      except_ = true;
      while (i_ + 1 < j) append_text(++i_);
      return;
    }
    if (text(i_) == "except") {
      unplaced("except",
               "read only of machines ('all trucks except truck 2'); say what is to "
               "be done");
      return;
    }
  }
  if (text(i_) == "or") {
    // "two or three buckets", "truck 1 or truck 2": a choice tandem does not make.
    unplaced("or", "a choice between alternatives; say which one");
    return;
  }
  if (!has_predicate()) {
    // "one scoop onto the truck and have it dumped": counted work with no verb is a
    // clause of its own when a verb follows; "truck 1 and truck 2" are machines joined.
    const std::size_t j = i_ + 1;
    const bool counted_work =
        !cur_.counts.empty() && (!cur_.places.empty() || !cur_.machines.empty());
    const bool verb_follows =
        is(j, C::kCausative) || is(j, C::kModal) || (verb_at(j) && word(j)->form != Form::kGerund);
    // "one onto the temporary area and one into the truck": counted work, and more
    // counted work after it
    std::size_t n = is(j, C::kSequencer) ? j + 1 : j;  // "and then two more"
    if (text(n) == "the" &&
        (is(n + 1, C::kOrdinal) || text(n + 1) == "next" || text(n + 1) == "remaining"))
      n += 2;  // "the first two into the truck and the last one onto the temporary site"
    const bool rest_follows =
        text(n) == "the" &&
        (text(n + 1) == "rest" || text(n + 1) == "remainder" || text(n + 1) == "others");
    const bool counted_follows =
        number_word(text(n)).has_value() || text(n) == "another" || rest_follows;
    if (counted_work && (verb_follows || counted_follows)) next_clause(true);
    return;
  }
  // "it must not dump at the temporary site but at the dumping site": the negated work,
  // then the same work where the rest says instead.
  if (text(i_) == "but" && cur_.negated && cur_.action && is(i_ + 1, C::kPreposition)) {
    Clause instead;
    instead.action = cur_.action;
    instead.lemma = cur_.lemma;
    instead.form = cur_.form;
    instead.machines = cur_.machines;
    instead.soil = cur_.soil;
    next_clause(false);
    mark_clause_start();
    const int sentence = cur_.sentence, group = cur_.group;
    cur_ = std::move(instead);
    cur_.sentence = sentence;
    cur_.group = group;
    cur_.text = "but";
    return;
  }
  std::size_t j = skip_modifiers(i_ + 1);
  while (j < tokens_.size() && (text(j) == "then" || is(j, C::kPoliteness))) ++j;
  const bool prev_action_noun =
      !cur_.named_actions.empty() && i_ > 0 && (is(i_ - 1, C::kActionNoun) || is(i_ - 1, C::kVerb));
  // "the excavator and dump truck pair", "truck 1 and truck 2": machines joined.
  const bool after_machine = i_ > 0 && !cur_.machines.empty() &&
                             (machine_noun_at(i_ - 1) || number_word(text(i_ - 1)).has_value());
  if (after_machine && machine_noun_at(j) && !counted_after_machine(j)) return;
  if (prev_action_noun &&
      (is(j, C::kActionNoun) || (is(j, C::kVerb) && word(j)->form == Form::kGerund))) {
    return;  // "the loading and hauling sequence"
  }
  const bool predicate =
      verb_at(j) || is(j, C::kNegation) || is(j, C::kModal) || is(j, C::kCausative) ||
      is(j, C::kSubordinator) || is(j, C::kAdverb) || is(j, C::kSequencer) || is(j, C::kKeep) ||
      is(j, C::kPronoun) || machine_noun_at(j) || text(j) == "once" || text(j) == "twice" ||
      text(j) == "again" || text(j) == "another" || punct(j) || j >= tokens_.size() ||
      is(j, C::kOrdinal) || is(j, C::kQuantifier) || is(j, C::kSpeaker) ||
      ((text(j) == "next" || text(j) == "remaining") && number_word(text(j + 1))) ||
      text(j) == "rest" || text(j) == "remainder" || text(j) == "remaining";
  // "deliver two buckets to the dumping site and 2 to the temporary site": a second count
  // after work that has its own is the same verb's other work (read as verbless).
  const std::size_t k = i_ + 1, unit = i_ + 2;
  const bool counted = (number_word(text(k)) || text(k) == "a" || text(k) == "an") &&
                       !cur_.counts.empty() &&
                       (is(unit, C::kBucket) || text(unit) == "load" || text(unit) == "loads" ||
                        is(unit, C::kPreposition));
  if (predicate || counted) next_clause(true);
}

void Reader::on_distribute(const Word& w) {
  // Only soil shared out over trips is read: "split over two trips", "divided into three
  // runs"; shared between trucks, a count for each is asked for.
  bool trips = false;
  for (std::size_t j = i_ + 1; j < tokens_.size() && !punct(j) && !trips; ++j)
    trips = is(j, C::kTrip) && (number_word(text(j - 1)) || text(j - 1) == "a");
  if (!trips) {
    unplaced(text(i_),
             "read only as soil split over a number of trips; say how many buckets "
             "each truck or trip takes");
    return;
  }
  // "four buckets are loaded into the truck, split evenly over two trips": the clause
  // before, in that many trips.
  if (cur_.comma_start && empty_clause() && !out_.clauses.empty()) {
    cur_ = std::move(out_.clauses.back());
    out_.clauses.pop_back();
    return;
  }
  Word carry = w;  // "split four buckets over two trips to the dumping site": a haul
  carry.word_class = C::kVerb;
  carry.action = Action::kCarry;
  on_verb(carry);
}

void Reader::on_subordinator() {
  const std::string& w = text(i_);
  if (w == "as" || w == "soon") return;
  if (w == "if") {
    if (has_predicate()) {
      unplaced("if", "a plan does not branch on a condition; say what to do in every case");
    } else {
      cur_ = Clause{};  // "it would be great if ...": the wish frames what follows
      negation_ = false;
    }
    return;
  }
  if (w == "while") {
    sequencer(1, /*appended=*/true);
    return;
  }
  subordinate(w == "before"                   ? Link::kBefore
              : (w == "until" || w == "till") ? Link::kUntil
                                              : Link::kAfter);
}

}  // namespace tandem::planner::offline::reader
