// The clause reader: one pass over the tokens that recognises the site's place and
// machine names (longest first), noun phrases of machines and counts, and verbs by
// their lemma and class (reader_words.cpp), and cuts the instruction into clauses at
// punctuation, sequencing words, subordinating words and at "and" where a new
// predicate begins.

#include <algorithm>

#include "common/suggest.hpp"
#include "planner/offline/reader.hpp"

namespace tandem::planner::offline {
namespace reader {

std::vector<std::string> split(std::string_view name) {
  std::vector<std::string> out;
  for (const Token& t : tokenize(name)) {
    if (!t.punct) out.push_back(t.text);
  }
  return out;
}

std::vector<SitePhrase> site_phrases(const site::Site& site) {
  std::vector<SitePhrase> out;
  for (const site::Place& p : site.places) {
    out.push_back({split(p.name), SitePhrase::Kind::kPlace, p.name, p.kind});
    for (const std::string& s : p.synonyms)
      out.push_back({split(s), SitePhrase::Kind::kPlace, p.name, p.kind});
  }
  for (const site::Machine& m : site.machines)
    out.push_back({split(m.id), SitePhrase::Kind::kMachine, m.id});
  // Places numbered as a group ("depot_1", "depot_2") make the group's word a word for
  // one of them ("its depot", "their depots"), read like a kind.
  for (const site::Place& p : site.places) {
    std::vector<std::string> words = split(p.name);
    if (words.size() < 2 || !number_word(words.back())) continue;
    words.pop_back();
    out.push_back({words, SitePhrase::Kind::kPlaceKind, "", p.kind});
    std::vector<std::string> plural = words;
    plural.back() += "s";
    out.push_back({plural, SitePhrase::Kind::kPlaceKind, "", p.kind});
  }
  for (site::PlaceKind k :
       {site::PlaceKind::kMound, site::PlaceKind::kLoadingSite, site::PlaceKind::kDumpingSite,
        site::PlaceKind::kTemporarySite, site::PlaceKind::kExcavationPoint,
        site::PlaceKind::kLevelingArea, site::PlaceKind::kParking}) {
    out.push_back({split(site::to_string(k)), SitePhrase::Kind::kPlaceKind, "", k});
  }
  // Longest first; among equals, the site's own names before the kind's words.
  std::stable_sort(out.begin(), out.end(), [](const SitePhrase& a, const SitePhrase& b) {
    return a.words.size() > b.words.size();
  });
  return out;
}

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

bool Reader::machine_noun_at(std::size_t i) const {
  if (is(i, C::kMachine)) return true;
  return (text(i) == "dump" || text(i) == "crawler") && is(i + 1, C::kMachine);
}

bool Reader::empty_clause() const {
  return !cur_.action && !cur_.light_verb && cur_.machines.empty() && cur_.places.empty() &&
         cur_.counts.empty() && cur_.named_actions.empty() && !cur_.initial_pose && !cur_.back &&
         !cur_.bed && !cur_.negated && !negation_;
}

void Reader::close() {
  // "before that," alone: it orders the clause that follows.
  const bool ordering_only = cur_.earlier_than >= 0 && !has_predicate() && cur_.machines.empty() &&
                             cur_.places.empty() && cur_.counts.empty();
  const int earlier_than = ordering_only ? cur_.earlier_than : -1;
  if (!empty_clause() && !ordering_only) {
    if (negation_ && !cur_.action) cur_.negated = true;
    out_.clauses.push_back(std::move(cur_));
  }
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
  if (text(i_) == "one" && (quant_.ordinal >= 0 || quant_.other)) {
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
    return;
  }
  out_.clauses.erase(out_.clauses.begin() + static_cast<std::ptrdiff_t>(sentence_begin_),
                     out_.clauses.end());
  cur_ = Clause{};
  negation_ = false;
  sentence_ended_ = true;
}

bool Reader::multiword() {
  const std::string& w = text(i_);
  const auto take = [&](std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
    i_ += n - 1;
    return true;
  };
  if (w == "after" && text(i_ + 1) == "that") return sequencer(2);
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
  if (w == "one" && text(i_ + 1) == "after" && text(i_ + 2) == "the" &&
      (text(i_ + 3) == "other" || text(i_ + 3) == "another")) {
    return take(4);  // the order is the order written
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
  if (w == "carry" && text(i_ + 1) == "out") {
    take(2);
    cur_.light_verb = true;
    return true;
  }
  if (w == "next" && text(i_ + 1) == "to") return relation(2);
  if (w == "in" && text(i_ + 1) == "front" && text(i_ + 2) == "of") return relation(3);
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
  if (w == "where" && (text(i_ + 1) == "it" || text(i_ + 1) == "they") &&
      (text(i_ + 2) == "is" || text(i_ + 2) == "are" || text(i_ + 2) == "stands")) {
    cur_.places.push_back({"", Prep::kAt, has_predicate(), true, std::nullopt, "where it is"});
    return take(3);
  }
  if ((w == "initial" || w == "home" || w == "starting" || w == "original") &&
      (is(i_ + 1, C::kPose) || text(i_ + 1) == "position" || text(i_ + 1) == "state")) {
    cur_.initial_pose = true;
    return take(2);
  }
  if (w == "current" && is(i_ + 1, C::kPlaceWord)) {
    cur_.places.push_back({"", prep_, has_predicate(), true, std::nullopt, "current location"});
    return take(2);
  }
  return false;
}

bool Reader::relation(std::size_t n) {
  std::string words;
  for (std::size_t k = 0; k < n; ++k) words += (k ? " " : "") + text(i_ + k);
  unplaced(words,
           "a place relative to another is not a place of the site; name the place the soil "
           "goes to");
  i_ += n - 1;
  return true;
}

bool Reader::sequencer(std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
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

// "the temporary stock area": a word of one of a place's names that the lexicon does
// not know, before another of its names, is part of that name. The number of such
// words before `p`'s words at `at`, or 0.
std::size_t Reader::blended_prefix(const SitePhrase& p, std::size_t at) const {
  if (p.kind != SitePhrase::Kind::kPlace) return 0;
  for (std::size_t lead = 1; lead <= 2; ++lead) {
    const std::size_t start = at + lead;
    if (start + p.words.size() > tokens_.size()) return 0;
    bool match = true;
    for (std::size_t k = 0; k < p.words.size() && match; ++k)
      match = !punct(start + k) && text(start + k) == p.words[k];
    if (!match) continue;
    for (std::size_t k = at; k < start && match; ++k) {
      match = !punct(k) && !word(k) &&
              std::any_of(phrases_.begin(), phrases_.end(), [&](const SitePhrase& q) {
                return q.kind == SitePhrase::Kind::kPlace && q.id == p.id &&
                       std::find(q.words.begin(), q.words.end(), text(k)) != q.words.end();
              });
    }
    if (match) return lead;
  }
  return 0;
}

std::size_t Reader::site_phrase() {
  for (const SitePhrase& p : phrases_) {
    if (p.words.empty() || i_ + p.words.size() > tokens_.size()) continue;
    bool match = true;
    for (std::size_t k = 0; k < p.words.size() && match; ++k)
      match = !punct(i_ + k) && text(i_ + k) == p.words[k];
    if (!match) {
      if (const std::size_t lead = blended_prefix(p, i_); lead > 0) {
        std::vector<std::string> words;
        for (std::size_t k = 0; k < lead + p.words.size(); ++k) words.push_back(text(i_ + k));
        add_place(p.id, words);
        after_place_ = i_ + words.size();
        return words.size();
      }
      continue;
    }
    // "the second excavator": an id that is also a machine noun, with an ordinal or a
    // count before it, is read as the noun (which checks how many the site has).
    const bool quantified = quant_.ordinal >= 0 || quant_.other || quant_.count > 0;
    if (p.kind == SitePhrase::Kind::kMachine && quantified &&
        is(i_ + p.words.size() - 1, C::kMachine))
      continue;
    const std::size_t after = i_ + p.words.size();
    switch (p.kind) {
      case SitePhrase::Kind::kPlace:
        add_place(p.id, p.words);
        break;
      case SitePhrase::Kind::kMachine: {
        MachineRef m = machine_ref({p.id}, site_.find_machine(p.id)->type, join(p.words));
        add_machine(std::move(m));
        break;
      }
      case SitePhrase::Kind::kPlaceKind:
        if (const auto n = number_word(text(after)); n && !punct(after)) {
          std::vector<std::string> names;
          for (const site::Place& pl : site_.places) {
            if (pl.kind == p.place_kind) names.push_back(pl.name);
          }
          unplaced(text(after), "the site has no " + join(p.words) + " " + text(after) + " (its " +
                                    join(p.words) + "s: " + common::join(names) + ")");
          return p.words.size() + 1;
        }
        add_place_of_kind(p.place_kind, join(p.words));
        break;
    }
    after_place_ = i_ + p.words.size();
    return p.words.size();
  }
  return 0;
}

std::string Reader::join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

void Reader::add_place(const std::string& name, const std::vector<std::string>& words) {
  cur_.places.push_back({name, prep_, has_predicate(), false, std::nullopt, join(words)});
  last_place_ = name;
  prep_ = Prep::kNone;
  possessive_ = false;
}

void Reader::add_place_of_kind(site::PlaceKind kind, const std::string& words) {
  std::vector<std::string> names;
  for (const site::Place& pl : site_.places) {
    if (pl.kind == kind) names.push_back(pl.name);
  }
  if (names.empty()) {
    unplaced(words, "the site has no " + words);
    return;
  }
  if (names.size() == 1 && !possessive_) {
    add_place(names.front(), split(words));
    return;
  }
  cur_.places.push_back({"", prep_, has_predicate(), false, kind, words});
  prep_ = Prep::kNone;
  possessive_ = false;
}

MachineRef Reader::machine_ref(std::vector<std::string> ids, std::optional<site::MachineType> type,
                               std::string words) {
  MachineRef m;
  m.ids = std::move(ids);
  m.type = type;
  m.words = std::move(words);
  m.after_verb = has_predicate();
  m.instrument = instrument_;
  m.destination = prep_ == Prep::kInto || prep_ == Prep::kTo;
  if (negation_ && !has_predicate()) {
    m.excluded = true;
    negation_ = false;
  }
  return m;
}

void Reader::add_machine(MachineRef m) {
  if (!m.excluded && !m.ids.empty()) last_machines_ = m.ids;
  cur_.machines.push_back(std::move(m));
  prep_ = Prep::kNone;
  instrument_ = false;
  quant_ = {};
}

void Reader::machine_phrase() {
  std::string words = quant_.words;
  if (text(i_) == "dump" || text(i_) == "crawler") {
    words += (words.empty() ? "" : " ") + text(i_);
    ++i_;
    append_text(i_);
  }
  const Word& noun = *word(i_);
  const site::MachineType type = *noun.machine;
  const bool plural = noun.form == Form::kPlural;
  words += (words.empty() ? "" : " ") + text(i_);
  // "truck 2", "trucks 1 and 2", "trucks 1, 2"
  std::vector<int> numbers;
  while (true) {
    std::size_t j = i_ + 1;
    if (!numbers.empty() && (text(j) == "and" || text(j) == ",")) ++j;
    const auto n = punct(j) ? std::nullopt : number_word(text(j));
    // A number followed by a count noun counts something else: "the truck 3 times".
    if (!n || is(j + 1, C::kTime) || is(j + 1, C::kBucket) || is(j + 1, C::kTrip) ||
        text(j + 1) == "loads" || text(j + 1) == "more")
      break;
    if (!numbers.empty() && j == i_ + 1) break;
    for (std::size_t k = i_ + 1; k <= j; ++k) append_text(k);
    words += " " + text(j);
    numbers.push_back(*n);
    i_ = j;
  }
  const std::vector<const site::Machine*> all = site_.machines_of_type(type);
  std::vector<std::string> ids;
  const std::string kind = type == site::MachineType::kDumpTruck ? "dump truck" : "excavator";
  const std::string have =
      "the site has " + std::to_string(all.size()) + " " + kind + (all.size() == 1 ? "" : "s");
  bool pronoun = false;
  if (all.empty()) {
    unplaced(text(i_), "the site has no " + kind);
    quant_ = {};
    return;
  }
  if (!numbers.empty()) {
    for (int n : numbers) {
      if (n >= 1 && n <= static_cast<int>(all.size())) {
        ids.push_back(all[static_cast<std::size_t>(n - 1)]->id);
      } else {
        unplaced(std::to_string(n), have);
      }
    }
  } else if (quant_.ordinal >= 0) {
    if (quant_.ordinal < static_cast<int>(all.size())) {
      ids.push_back(all[static_cast<std::size_t>(quant_.ordinal)]->id);
    } else {
      unplaced(quant_.words, have);
    }
  } else if (quant_.other) {
    ids = other_than(all);
    if (ids.empty()) unplaced("other", have);
  } else if (quant_.distributive || quant_.count > 0 || plural) {
    if (quant_.count > 0 && quant_.count != static_cast<int>(all.size())) {
      unplaced(quant_.count_word, have);
    } else if (all.size() < 2 && (quant_.distributive || plural || quant_.count > 1)) {
      unplaced(quant_.words.empty() ? text(i_) : quant_.first_word, have);
    }
    for (const site::Machine* m : all) ids.push_back(m->id);
  } else if (all.size() == 1) {
    ids.push_back(all.front()->id);
  } else {
    pronoun = true;  // "the truck" where the site has several: the one spoken of
  }
  const bool distributive = quant_.distributive;
  MachineRef m = machine_ref(std::move(ids), type, words);
  m.distributive = distributive;
  m.pronoun = pronoun;
  add_machine(std::move(m));
}

std::vector<std::string> Reader::other_than(const std::vector<const site::Machine*>& all) const {
  std::vector<std::string> out;
  for (const site::Machine* m : all) {
    if (std::find(last_machines_.begin(), last_machines_.end(), m->id) == last_machines_.end())
      out.push_back(m->id);
  }
  return out.size() == 1 ? out : std::vector<std::string>{};
}

void Reader::count_phrase(int n, bool times) {
  Count c;
  c.n = n;
  c.words = text(i_);
  c.total = total_next_;
  total_next_ = false;
  const std::string& before = i_ > 0 ? text(i_ - 1) : "";
  c.anaphoric = before == "both" || before == "the" || before == "those" || before == "these" ||
                before == "all";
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
  if (!times) {
    if (machine_noun_at(j)) {  // "two dump trucks", "the two trucks"
      quant_.count = n;
      quant_.count_word = text(i_);
      quant_.words += (quant_.words.empty() ? "" : " ") + text(i_);
      if (quant_.first_word.empty()) quant_.first_word = text(i_);
      return;
    }
    if (is(j, C::kTime)) {
      c.unit = Unit::kTimes;
      eat(j + 1);
    } else if (is(j, C::kBucket) || text(j) == "load" || text(j) == "loads" || text(j) == "scoop" ||
               text(j) == "scoops") {
      c.unit = Unit::kBuckets;
      eat(j + 1);
    } else if (is(j, C::kTrip)) {
      c.unit = Unit::kTrips;
      eat(j + 1);
    } else if (is(j, C::kActionNoun) || (is(j, C::kVerb) && word(j)->form == Form::kPlural) ||
               is(j, C::kGenericWork)) {
      c.unit = Unit::kTimes;  // "three excavation actions", "two excavations"
    }
  }
  if (text(j) == "more" || text(j) == "again") {
    c.more = true;
    eat(j + 1);
  }
  if (text(j) == "per" && (is(j + 1, C::kTrip) || text(j + 1) == "load")) {
    c.per_trip = true;
    eat(j + 2);
  } else if (text(j) == "a" && is(j + 1, C::kTrip)) {
    c.per_trip = true;
    eat(j + 2);
  } else if (text(j) == "at" && text(j + 1) == "a" && text(j + 2) == "time") {
    c.per_trip = true;
    eat(j + 3);
  } else if (text(j) == "each" && !machine_noun_at(j + 1) && !is(j + 1, C::kTrip) &&
             text(j + 1) != "of") {
    c.each = true;
    eat(j + 1);
  }
  if (text(j) == "in" && (text(j + 1) == "total" || text(j + 1) == "all")) {
    c.total = true;
    eat(j + 2);
  }
  i_ = j - 1;
  cur_.counts.push_back(std::move(c));
}

}  // namespace reader

Reading read_clauses(std::string_view instruction, const site::Site& site) {
  return reader::Reader(instruction, site).run();
}

}  // namespace tandem::planner::offline
