// The clause reader: one pass over the tokens that recognises the site's place and
// machine names (reader_names.cpp), counts, and verbs by their lemma and class
// (reader_words.cpp), and cuts the instruction into clauses at punctuation, sequencing
// words, subordinating words and at "and" where a new predicate begins.

#include <algorithm>
#include <cmath>

#include "planner/offline/reader.hpp"
#include "site/polygon_cells.hpp"

namespace tandem::planner::offline {
namespace reader {

Reader::Reader(std::string_view instruction, const site::Site& site)
    : tokens_(tokenize(instruction)), site_(site), phrases_(site_phrases(site)) {
  for (const Token& t : tokens_) words_.push_back(t.punct ? std::nullopt : look_up(t.text));
}

Reading Reader::run() {
  for (i_ = 0; i_ < tokens_.size(); ++i_) step();
  close();
  return std::move(out_);
}

const std::string& Reader::text(std::size_t i) const {
  static const std::string kNone;
  return i < tokens_.size() ? tokens_[i].text : kNone;
}

bool Reader::is(std::size_t i, C c) const {
  return i < tokens_.size() && words_[i] && words_[i]->word_class == c;
}

const Word* Reader::word(std::size_t i) const {
  return i < tokens_.size() && words_[i] ? &*words_[i] : nullptr;
}

bool Reader::verb_at(std::size_t i) const { return is(i, C::kVerb) || is(i, C::kLightVerb); }

std::size_t Reader::skip_modifiers(std::size_t i) const {
  while (i < tokens_.size() &&
         (is(i, C::kDeterminer) || is(i, C::kPossessive) || is(i, C::kAdjective)))
    ++i;
  return i;
}

bool Reader::demonstrative_before() const {
  if (i_ == 0) return false;
  const std::string& d = text(i_ - 1);
  return d == "that" || d == "this" || d == "those" || d == "these";
}

bool Reader::machine_noun_at(std::size_t i) const {
  if (is(i, C::kMachine)) return true;
  return (text(i) == "dump" || text(i) == "crawler") && is(i + 1, C::kMachine);
}

bool Reader::machine_number_at(std::size_t i) const {
  return !punct(i) && number_word(text(i)) && !is(i + 1, C::kTime) && !is(i + 1, C::kBucket) &&
         !is(i + 1, C::kTrip) && text(i + 1) != "loads" && text(i + 1) != "more";
}

bool Reader::empty_clause() const {
  return !cur_.action && !cur_.light_verb && cur_.machines.empty() && cur_.places.empty() &&
         cur_.counts.empty() && cur_.named_actions.empty() && !cur_.initial_pose && !cur_.back &&
         !cur_.bed && !cur_.negated && !negation_ && cur_.ordinal_bucket == 0;
}

void Reader::close() {
  // "before that," alone: it orders the clause that follows.
  const bool ordering_only = cur_.earlier_than >= 0 && !has_predicate() && cur_.machines.empty() &&
                             cur_.places.empty() && cur_.counts.empty();
  const int earlier_than = ordering_only ? cur_.earlier_than : -1;
  const bool idiom_only = cur_.framing && cur_.places.empty() && cur_.counts.empty() &&
                          std::all_of(cur_.machines.begin(), cur_.machines.end(),
                                      [](const MachineRef& m) { return m.pronoun; });
  if (!empty_clause() && !ordering_only && !bound_only_ && !idiom_only) {
    if (negation_ && !cur_.action) cur_.negated = true;
    out_.clauses.push_back(std::move(cur_));
  }
  bound_only_ = false;
  cur_ = Clause{};
  cur_.earlier_than = earlier_than;
  negation_ = false;
  prep_ = Prep::kNone;
  passive_aux_ = false;
  quant_ = {};
}

void Reader::next_clause(bool keep_subordinate) {
  const Clause before = cur_;
  close();
  if (keep_subordinate && before.subordinate) {
    cur_.subordinate = true;
    cur_.link = before.link;
    cur_.leading = before.leading;
  }
  sentence_ended_ = false;
}

void Reader::mark_clause_start() {
  if (sentence_ended_) {
    cur_.sentence_start = true;
    if (!out_.clauses.empty()) ++sentence_;
  }
  if (sentence_ended_ || comma_ || group_cut_) ++group_;
  group_cut_ = false;
  cur_.sentence = sentence_;
  cur_.group = group_;
  if (comma_) cur_.comma_start = true;
  if (each_time_next_) cur_.each_time = true;
  each_time_next_ = false;
  sentence_ended_ = false;
  comma_ = false;
}

void Reader::append_text(std::size_t i) {
  if (!cur_.text.empty()) cur_.text += ' ';
  cur_.text += text(i);
}

void Reader::unplaced(std::string word, std::string reason, std::string suggestion) {
  out_.unplaced.push_back({std::move(word), std::move(reason), std::move(suggestion)});
}

void Reader::step() {
  if (punct(i_)) {
    on_punct(text(i_)[0]);
    return;
  }
  if (empty_clause()) mark_clause_start();
  if (multiword()) return;
  if (const std::size_t n = site_phrase(); n > 0) {
    for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
    i_ += n - 1;
    return;
  }
  append_text(i_);
  if (machine_noun_at(i_)) {
    machine_phrase();
    return;
  }
  if (once_as_conjunction()) {
    subordinate(Link::kAfter);
    return;
  }
  const bool counts_next = is(i_ + 1, C::kBucket) || is(i_ + 1, C::kTrip) ||
                           text(i_ + 1) == "load" || is(i_ + 1, C::kTime);
  if (text(i_) == "one" && (quant_.ordinal >= 0 || quant_.other) && !counts_next) {
    // "after dropping the first one": of a verb that puts soil somewhere, the bucket
    if (has_predicate() && cur_.action == Action::kPut && !fills_its_object(cur_.lemma) &&
        cur_.machines.empty()) {
      Count c;
      c.words = quant_.words + " one";
      c.unit = Unit::kBuckets;
      cur_.counts.push_back(c);
      cur_.soil = true;
      quant_ = {};
      return;
    }
    on_pronoun();  // "the first one", "the other one"
    return;
  }
  if (const auto n = number_word(text(i_))) {
    count_phrase(*n);
    return;
  }
  if (text(i_) == "once" || text(i_) == "twice" || text(i_) == "thrice") {
    count_phrase(text(i_) == "once" ? 1 : text(i_) == "twice" ? 2 : 3, /*times=*/true);
    return;
  }
  const Word* w = word(i_);
  if (w == nullptr) {
    unknown_word();
    return;
  }
  on_word(*w);
}

void Reader::on_punct(char mark) {
  if (mark == ',' && i_ == aside_end_) return;  // the comma closing an aside (below)
  if (mark == ',' && has_predicate()) {
    // "place three buckets, one by one, on the temporary site": how the work is done,
    // set off by commas inside its clause, which goes on after it.
    // (Only asides that count nothing: "one at a time" counts a trip's buckets.)
    std::size_t n = 0;
    if (text(i_ + 1) == "one" && text(i_ + 2) == "by" && text(i_ + 3) == "one") n = 3;
    if (text(i_ + 1) == "in" && text(i_ + 2) == "turn") n = 2;
    if (n > 0 && text(i_ + n + 1) == ",") {
      aside_end_ = i_ + n + 1;
      return;
    }
  }
  if (mark == ':') {
    // "Your job: ...", "Okay, so: ...": a heading with no work in it frames what follows.
    drop_framing_heading();
    return;
  }
  close();
  if (mark == ',') {
    comma_ = true;
  } else {
    sentence_ended_ = true;
    comma_ = false;
    sentence_begin_ = out_.clauses.size();
  }
}

void Reader::drop_framing_heading() {
  // "Only the second truck is needed: load it ...": a heading that names machines is
  // kept, as the subject of what follows.
  // A bare pronoun names nobody: "Quick one: ..." is a heading.
  const bool names_machines =
      std::any_of(cur_.machines.begin(), cur_.machines.end(),
                  [](const MachineRef& m) { return !m.excluded && !m.pronoun; });
  // Counts are work too: "Two buckets: drive the truck there" is not framed away.
  const bool work = has_predicate() || names_machines || !cur_.counts.empty() ||
                    std::any_of(out_.clauses.begin() + static_cast<std::ptrdiff_t>(sentence_begin_),
                                out_.clauses.end(), [](const Clause& c) {
                                  return c.action || c.light_verb || !c.places.empty();
                                });
  if (work) {
    close();
    comma_ = true;  // "excavate, load, haul, dump: three times": what follows is said of it
    return;
  }
  out_.clauses.erase(out_.clauses.begin() + static_cast<std::ptrdiff_t>(sentence_begin_),
                     out_.clauses.end());
  cur_ = Clause{};
  negation_ = false;
  sentence_ended_ = true;
}

namespace {

// How far apart two places' zones lie (between their bounding boxes; 0 when they meet).
double gap_between(const site::Place& a, const site::Place& b) {
  const site::PolygonBounds u = site::polygon_bounds(a.zone), v = site::polygon_bounds(b.zone);
  const double dx = std::max({0.0, v.lo.x - u.hi.x, u.lo.x - v.hi.x});
  const double dy = std::max({0.0, v.lo.y - u.hi.y, u.lo.y - v.hi.y});
  return std::hypot(dx, dy);
}

}  // namespace

bool Reader::relation(std::size_t n, bool appended) {
  std::string words;
  for (std::size_t k = 0; k < n; ++k) words += (k ? " " : "") + text(i_ + k);
  // "the temporary area next to the mound": right after a place named, the relation
  // describes that place. It is read as such when the two lie that near each other
  // (within kNear_m), and refused when they do not: the words then say something the
  // site contradicts.
  constexpr double kNear_m = 5.0;
  const auto other = place_named_at(i_ + n);
  const site::Place* named = after_place_ == i_ && !cur_.places.empty()
                                 ? site_.find_place(cur_.places.back().name)
                                 : nullptr;
  const site::Place* relative = other ? site_.find_place(other->first) : nullptr;
  if (named != nullptr && relative != nullptr && named != relative) {
    const double gap = gap_between(*named, *relative);
    if (gap <= kNear_m) {
      for (std::size_t k = appended ? 1 : 0; k < n + other->second; ++k) append_text(i_ + k);
      i_ += n + other->second - 1;
      after_place_ = i_ + 1;
      return true;
    }
    unplaced(words, named->name + " is not " + words + " " + relative->name + " (" +
                        std::to_string(static_cast<int>(std::lround(gap))) +
                        " m apart on this site)");
    i_ += n - 1;
    return true;
  }
  unplaced(words,
           "a place relative to another is not a place of the site; name the place the soil "
           "goes to");
  i_ += n - 1;
  return true;
}

bool Reader::sequencer(std::size_t n, bool appended) {
  for (std::size_t k = appended ? 1 : 0; k < n; ++k) append_text(i_ + k);
  i_ += n - 1;
  // "the truck then unloads": a subject with no verb yet stays with its clause.
  if (has_predicate() || cur_.subordinate) {
    next_clause(false);
    group_cut_ = true;
  }
  return true;
}

void Reader::subordinate(Link link) {
  const bool leading = !has_predicate();
  if (!empty_clause() && has_predicate()) {
    next_clause(false);
    group_cut_ = true;
  }
  cur_.subordinate = true;
  cur_.link = link;
  cur_.leading = leading;
}

bool Reader::once_as_conjunction() const {
  if (text(i_) != "once") return false;
  const std::size_t j = i_ + 1;
  const bool subject = is(j, C::kPronoun) || is(j, C::kDeterminer) || machine_noun_at(j);
  if (!subject || text(j) == "more" || text(j) == "again") return false;
  for (std::size_t k = j + 1; k < std::min(tokens_.size(), j + 5); ++k) {
    if (punct(k)) return false;
    if (is(k, C::kAuxiliary) || is(k, C::kModal) || is(k, C::kVerb) || text(k) == "has" ||
        text(k) == "have" || text(k) == "gets")
      return true;
  }
  return false;
}

void Reader::count_phrase(int n, bool times) {
  // "bucket one goes to the temporary site, bucket two to the truck": the number names
  // a bucket; it counts one.
  // ("a bucket three times": a count of the times)
  const bool named =
      !times && i_ > 0 && is(i_ - 1, C::kBucket) && word(i_ - 1)->form != Form::kPlural &&
      !is(i_ + 1, C::kTime) && text(i_ + 1) != "more" &&
      !(i_ > 1 &&
        (is(i_ - 2, C::kDeterminer) || number_word(text(i_ - 2)) || is(i_ - 2, C::kQuantifier)));
  if (named) {
    Count one;
    one.unit = Unit::kBuckets;
    one.words = text(i_ - 1) + " " + text(i_);
    cur_.counts.push_back(std::move(one));
    return;
  }
  Count c;
  c.n = n;
  c.words = text(i_);
  c.total = total_next_;
  total_next_ = false;
  c.bound = bound_next_;
  bound_next_ = false;
  const std::string& before = i_ > 0 ? text(i_ - 1) : "";
  c.anaphoric = before == "both" || before == "the" || before == "those" || before == "these" ||
                before == "all" || before == "that" || before == "this";
  if (times) c.unit = Unit::kTimes;
  std::size_t j = i_ + 1;
  const auto eat = [&](std::size_t k) {
    for (; j < k; ++j) {
      append_text(j);
      c.words += " " + text(j);
    }
  };
  if (text(j) == "more") {
    c.more = true;
    eat(j + 1);
  }
  // "three equal trips": trips that carry alike
  if ((text(j) == "equal" || text(j) == "even") && (is(j + 1, C::kTrip) || is(j + 1, C::kBucket))) {
    out_.even_trips = text(j);
    eat(j + 1);
  }
  if (!times) {
    if (machine_noun_at(j)) {  // "two dump trucks", "the two trucks"
      quant_.count = n;
      quant_.count_word = text(i_);
      quant_.words += (quant_.words.empty() ? "" : " ") + text(i_);
      if (quant_.first_word.empty()) quant_.first_word = text(i_);
      return;
    }
    // "two loads of three buckets", "three loads of three": trips (truckloads) of that
    // many buckets each
    const std::size_t after_n = j + 3;
    const bool loads_of_buckets =
        (text(j) == "load" || text(j) == "loads") && text(j + 1) == "of" &&
        number_word(text(j + 2)) &&
        (is(after_n, C::kBucket) || after_n >= tokens_.size() || punct(after_n) ||
         text(after_n) == "each" || is(after_n, C::kConjunction) || is(after_n, C::kSequencer));
    if (is(j, C::kTime)) {
      c.unit = Unit::kTimes;
      eat(j + 1);
    } else if (loads_of_buckets) {
      c.unit = Unit::kTrips;
      eat(j + 1);
    } else if (is(j, C::kBucket) || text(j) == "load" || text(j) == "loads" || text(j) == "scoop" ||
               text(j) == "scoops") {
      c.unit = Unit::kBuckets;
      eat(j + 1);
    } else if (is(j, C::kTrip)) {
      c.unit = Unit::kTrips;
      eat(j + 1);
    } else if (text(j) == "thing" || text(j) == "things") {
      // "just one thing: ...", "two things today": a heading, no count of work
      eat(j + 1);
      i_ = j - 1;
      cur_.framing = true;
      return;
    } else if (is(j, C::kActionNoun) || (is(j, C::kVerb) && word(j)->form == Form::kPlural) ||
               is(j, C::kGenericWork)) {
      c.unit = Unit::kTimes;  // "three excavation actions", "two excavations"
    }
  }
  // "then again with three", "truck 2 with two": what a machine goes with is buckets;
  // "in trips of two": each trip's buckets
  if (!times && (c.unit == Unit::kNone || c.unit == Unit::kBuckets)) {
    if (c.unit == Unit::kNone && before == "with") c.unit = Unit::kBuckets;
    const bool after_loads = i_ >= 2 && (text(i_ - 2) == "load" || text(i_ - 2) == "loads") &&
                             !cur_.counts.empty() && cur_.counts.back().unit == Unit::kTrips;
    if (before == "of" && i_ >= 2 && (is(i_ - 2, C::kTrip) || after_loads)) {
      c.unit = Unit::kBuckets;
      c.per_trip = true;
    }
  }
  if (text(j) == "more" || text(j) == "again") {
    c.more = true;
    eat(j + 1);
  }
  // "two of them", "one of those": part of the soil spoken of
  if (!times && text(j) == "of" &&
      (text(j + 1) == "them" || text(j + 1) == "those" || text(j + 1) == "these")) {
    c.part = true;
    if (c.unit == Unit::kNone) c.unit = Unit::kBuckets;
    eat(j + 2);
  }
  // "two buckets on board each time": where the buckets are says nothing more
  if (c.unit == Unit::kBuckets && text(j) == "on" && text(j + 1) == "board") eat(j + 2);
  if (c.unit == Unit::kBuckets && text(j) == "aboard") eat(j + 1);
  // "three runs with one bucket in each": what each of them carries
  if (c.unit == Unit::kBuckets && (text(j) == "in" || text(j) == "on") && text(j + 1) == "each" &&
      (punct(j + 2) || j + 2 >= tokens_.size())) {
    c.each = true;
    eat(j + 2);
  }
  if (text(j) == "per" && machine_noun_at(j + 1)) {
    // "two per truck": each machine's share
    c.per_machine = true;
    if (c.unit == Unit::kNone) c.unit = Unit::kBuckets;
    eat(j + 2);
  } else if (text(j) == "per" && (is(j + 1, C::kTrip) || text(j + 1) == "load")) {
    c.per_trip = true;
    eat(j + 2);
  } else if (text(j) == "a" && is(j + 1, C::kTrip)) {
    c.per_trip = true;
    eat(j + 2);
  } else if (text(j) == "at" && text(j + 1) == "a" && text(j + 2) == "time") {
    c.per_trip = true;
    eat(j + 3);
  } else if (text(j) == "each" && is(j + 1, C::kTime) && c.unit == Unit::kBuckets) {
    c.per_trip = true;  // "two buckets each time": what each of those times carries
    eat(j + 2);
  } else if (text(j) == "apiece" || (text(j) == "each" && !machine_noun_at(j + 1) &&
                                     !is(j + 1, C::kTrip) && text(j + 1) != "of")) {
    c.each = true;
    eat(j + 1);
  }
  if (text(j) == "in" && (text(j + 1) == "total" || text(j + 1) == "all")) {
    c.total = true;
    eat(j + 2);
  }
  // "..., each with one bucket of soil": a load each of them carries.
  const bool each_with = cur_.text.rfind("each with", 0) == 0;
  if (each_with && c.unit == Unit::kBuckets) {
    c.per_trip = true;
    if (text(j) == "of" && is(j + 1, C::kSoil)) eat(j + 2);
  }
  i_ = j - 1;
  // "send the truck there twice, two buckets each time": said after a comma with no
  // verb of its own, it belongs to the clause whose times it divides.
  const bool loads_only = c.per_trip && c.unit == Unit::kBuckets && !has_predicate() &&
                          cur_.comma_start && cur_.machines.empty() && cur_.places.empty() &&
                          cur_.counts.empty() && (j >= tokens_.size() || punct(j));
  if (loads_only && !out_.clauses.empty() &&
      (out_.clauses.back().action || out_.clauses.back().light_verb) &&
      !out_.clauses.back().counts.empty()) {
    const std::string words = cur_.text;
    cur_ = std::move(out_.clauses.back());
    out_.clauses.pop_back();
    cur_.text += ", " + words;
  }
  if (c.bound) c.words = bound_words_ + " " + c.words;
  cur_.counts.push_back(std::move(c));
}

}  // namespace reader

Reading read_clauses(std::string_view instruction, const site::Site& site) {
  return reader::Reader(instruction, site).run();
}

}  // namespace tandem::planner::offline
