// The clause reader: one pass over the tokens that recognises the site's place and
// machine names (longest first), noun phrases of machines and counts, and verbs by
// their lemma and class, and cuts the instruction into clauses at punctuation,
// sequencing words, subordinating words and at "and" where a new predicate begins.

#include <algorithm>

#include "common/suggest.hpp"
#include "planner/offline/reading.hpp"
#include "planner/offline/tokens.hpp"

namespace tandem::planner::offline {
namespace {

using C = WordClass;
using Form = Word::Form;

std::vector<std::string> split(std::string_view name) {
  std::vector<std::string> out;
  for (const Token& t : tokenize(name)) {
    if (!t.punct) out.push_back(t.text);
  }
  return out;
}

// A name of the site as words: a place (name or synonym), a machine id, or the words
// of a place kind ("parking", "dumping site") for a site that names its places otherwise.
struct SitePhrase {
  std::vector<std::string> words;
  enum class Kind { kPlace, kMachine, kPlaceKind } kind;
  std::string id;
  site::PlaceKind place_kind = site::PlaceKind::kParking;
};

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

class Reader {
 public:
  Reader(std::string_view instruction, const site::Site& site)
      : tokens_(tokenize(instruction)), site_(site), phrases_(site_phrases(site)) {
    for (const Token& t : tokens_) words_.push_back(t.punct ? std::nullopt : look_up(t.text));
  }

  Reading run() {
    for (i_ = 0; i_ < tokens_.size(); ++i_) step();
    close();
    return std::move(out_);
  }

 private:
  // --- tokens ------------------------------------------------------------------------
  [[nodiscard]] const std::string& text(std::size_t i) const {
    static const std::string kNone;
    return i < tokens_.size() ? tokens_[i].text : kNone;
  }
  [[nodiscard]] bool punct(std::size_t i) const { return i < tokens_.size() && tokens_[i].punct; }
  [[nodiscard]] bool is(std::size_t i, C c) const {
    return i < tokens_.size() && words_[i] && words_[i]->word_class == c;
  }
  [[nodiscard]] const Word* word(std::size_t i) const {
    return i < tokens_.size() && words_[i] ? &*words_[i] : nullptr;
  }
  [[nodiscard]] bool verb_at(std::size_t i) const {
    return is(i, C::kVerb) || is(i, C::kLightVerb);
  }
  // The first index from i that is not a determiner, possessive or adjective.
  [[nodiscard]] std::size_t skip_modifiers(std::size_t i) const {
    while (i < tokens_.size() &&
           (is(i, C::kDeterminer) || is(i, C::kPossessive) || is(i, C::kAdjective)))
      ++i;
    return i;
  }
  [[nodiscard]] bool machine_noun_at(std::size_t i) const {
    if (is(i, C::kMachine)) return true;
    return (text(i) == "dump" || text(i) == "crawler") && is(i + 1, C::kMachine);
  }

  // --- clauses -----------------------------------------------------------------------
  [[nodiscard]] bool has_predicate() const { return cur_.action || cur_.light_verb; }
  [[nodiscard]] bool empty_clause() const {
    return !cur_.action && !cur_.light_verb && cur_.machines.empty() && cur_.places.empty() &&
           cur_.counts.empty() && cur_.named_actions.empty() && !cur_.initial_pose && !cur_.back &&
           !cur_.bed && !cur_.negated && !negation_;
  }
  void close() {
    if (!empty_clause()) {
      if (negation_ && !cur_.action) cur_.negated = true;
      out_.clauses.push_back(std::move(cur_));
    }
    cur_ = Clause{};
    negation_ = false;
    prep_ = Prep::kNone;
    passive_aux_ = false;
    quant_ = {};
  }
  // Starts a clause; a clause cut by "and" inside a subordinate one stays subordinate.
  void next_clause(bool keep_subordinate) {
    const Clause before = cur_;
    close();
    if (keep_subordinate && before.subordinate) {
      cur_.subordinate = true;
      cur_.link = before.link;
      cur_.leading = before.leading;
    }
    sentence_ended_ = false;
  }
  void mark_clause_start() {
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
  void append_text(std::size_t i) {
    if (!cur_.text.empty()) cur_.text += ' ';
    cur_.text += text(i);
  }

  void unplaced(std::string word, std::string reason, std::string suggestion = "") {
    out_.unplaced.push_back({std::move(word), std::move(reason), std::move(suggestion)});
  }

  // --- the pass ----------------------------------------------------------------------
  void step() {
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

  void on_punct(char mark) {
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

  void drop_framing_heading() {
    const bool work =
        has_predicate() ||
        std::any_of(out_.clauses.begin() + static_cast<std::ptrdiff_t>(sentence_begin_),
                    out_.clauses.end(),
                    [](const Clause& c) { return c.action || c.light_verb || !c.places.empty(); });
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

  // Fixed expressions: read as one unit.
  bool multiword() {
    const std::string& w = text(i_);
    const auto take = [&](std::size_t n) {
      for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
      i_ += n - 1;
      return true;
    };
    if (w == "after" && text(i_ + 1) == "that") return sequencer(2);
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
    if (w == "go" && text(i_ + 1) == "ahead") return take(2);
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

  bool relation(std::size_t n) {
    std::string words;
    for (std::size_t k = 0; k < n; ++k) words += (k ? " " : "") + text(i_ + k);
    unplaced(words,
             "a place relative to another is not a place of the site; name the place the soil "
             "goes to");
    i_ += n - 1;
    return true;
  }

  bool sequencer(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) append_text(i_ + k);
    i_ += n - 1;
    // "the truck then unloads": a subject with no verb yet stays with its clause.
    if (has_predicate() || cur_.subordinate) {
      next_clause(false);
      group_cut_ = true;
    }
    return true;
  }

  void subordinate(Link link) {
    const bool leading = !has_predicate();
    if (!empty_clause() && has_predicate()) {
      next_clause(false);
      group_cut_ = true;
    }
    cur_.subordinate = true;
    cur_.link = link;
    cur_.leading = leading;
  }

  // "once" opens a clause ("once it is full", "once the truck has arrived") when a
  // subject and a verb follow; otherwise it is a count ("load it once and haul it").
  [[nodiscard]] bool once_as_conjunction() const {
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

  std::size_t site_phrase() {
    for (const SitePhrase& p : phrases_) {
      if (p.words.empty() || i_ + p.words.size() > tokens_.size()) continue;
      bool match = true;
      for (std::size_t k = 0; k < p.words.size() && match; ++k)
        match = !punct(i_ + k) && text(i_ + k) == p.words[k];
      if (!match) continue;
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
            unplaced(text(after), "the site has no " + join(p.words) + " " + text(after) +
                                      " (its " + join(p.words) + "s: " + common::join(names) + ")");
            return p.words.size() + 1;
          }
          add_place_of_kind(p.place_kind, join(p.words));
          break;
      }
      last_place_words_ = join(p.words);
      return p.words.size();
    }
    return 0;
  }

  static std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
    return out;
  }

  void add_place(const std::string& name, const std::vector<std::string>& words) {
    cur_.places.push_back({name, prep_, has_predicate(), false, std::nullopt, join(words)});
    last_place_ = name;
    prep_ = Prep::kNone;
    possessive_ = false;
  }
  // "the parking", "its parking place": the only place of that kind, or for a site with
  // several, the one the machine spoken of started at.
  void add_place_of_kind(site::PlaceKind kind, const std::string& words) {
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

  // --- machines ----------------------------------------------------------------------
  MachineRef machine_ref(std::vector<std::string> ids, std::optional<site::MachineType> type,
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
  void add_machine(MachineRef m) {
    if (!m.excluded && !m.ids.empty()) last_machines_ = m.ids;
    cur_.machines.push_back(std::move(m));
    prep_ = Prep::kNone;
    instrument_ = false;
    quant_ = {};
  }

  void machine_phrase() {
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

  // The machines of `all` not spoken of last ("the other truck").
  std::vector<std::string> other_than(const std::vector<const site::Machine*>& all) const {
    std::vector<std::string> out;
    for (const site::Machine* m : all) {
      if (std::find(last_machines_.begin(), last_machines_.end(), m->id) == last_machines_.end())
        out.push_back(m->id);
    }
    return out.size() == 1 ? out : std::vector<std::string>{};
  }

  // --- counts ------------------------------------------------------------------------
  void count_phrase(int n, bool times = false) {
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
      } else if (is(j, C::kBucket) || text(j) == "load" || text(j) == "loads") {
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

  // --- words -------------------------------------------------------------------------
  void unknown_word() {
    std::vector<std::string> candidates = lexicon_lemmas();
    for (const SitePhrase& p : phrases_) {
      for (const std::string& w : p.words) candidates.push_back(w);
    }
    unplaced(text(i_), "no verb, machine, place or count of the site means that",
             common::closest_name(text(i_), candidates));
  }

  // Whether the token at i is a noun in a verb's spelling: "the load", "its place",
  // "two loads", "the loading and hauling sequence".
  [[nodiscard]] bool noun_use(std::size_t i) const {
    if (i == 0) return false;
    const std::size_t p = i - 1;
    const bool counted = number_word(text(p)).has_value() && !word(i)->lemma.empty() &&
                         (word(i)->form == Form::kThird || word(i)->form == Form::kPlural) &&
                         !(p > 0 && machine_noun_at(p - 1));
    return is(p, C::kDeterminer) || is(p, C::kPossessive) || counted || is(p, C::kAdjective) ||
           is(p, C::kQuantifier) || is(p, C::kActionNoun) ||
           (text(p) == "and" && !cur_.named_actions.empty());
  }

  void on_word(const Word& w) {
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
        if (has_predicate() && !cur_.light_verb) next_clause(true);
        cur_.light_verb = true;
        if (negation_) {
          cur_.negated = true;
          negation_ = false;
        }
        return;
      case C::kCausative:
      case C::kAttitude:
      case C::kKeep:
      case C::kModal:
      case C::kPoliteness:
      case C::kSpeaker:
      case C::kDiscourse:
        return;
      case C::kAuxiliary:
        passive_aux_ = true;
        return;
      case C::kGenericWork:
        cur_.generic_work = true;
        return;
      case C::kMachine:
        return;  // handled as a phrase
      case C::kSoil:
        cur_.soil = true;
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
        return;
      case C::kTrip:
        cur_.trip_word = true;
        return;
      case C::kTime:
      case C::kPlaceWord:
        return;
      case C::kDeterminer:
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
      case C::kPreposition:
        on_preposition();
        return;
      case C::kConjunction:
        on_conjunction();
        return;
      case C::kSequencer:
        sequencer(1);
        return;
      case C::kSubordinator:
        on_subordinator();
        return;
      case C::kNegation:
        if (text(i_) == "no" && is(i_ + 1, C::kPlaceWord)) return;
        negation_ = true;
        if (text(i_) == "without" && !verb_at(i_ + 1) && !is(i_ + 1, C::kActionNoun)) {
          // "without the truck": the machine is excluded (read at the phrase)
        }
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
        if (text(i_) == "full") cur_.full = true;
        if (text(i_) == "same") cur_.anaphor = true;
        if (text(i_) == "whole" || text(i_) == "entire") cur_.generic_work = true;
        if (text(i_) == "parked") {
          cur_.places.push_back({"", Prep::kAt, has_predicate(), true, std::nullopt, "parked"});
        }
        return;
      case C::kNumber:
        return;
    }
  }

  void set_action(const Word& w, Form form) {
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

  void on_verb(const Word& w) {
    // Nouns spelt like verbs: "the load", "two loads", "its place", "the dumping".
    if (noun_use(i_) && (w.form != Form::kPast || text(i_ - 1) != "the")) {
      if (w.lemma == "load" && w.form != Form::kGerund) {
        cur_.soil = true;  // "the load", "its load"
        return;
      }
      if (w.lemma == "place" || w.lemma == "park") return;      // "its parking place"
      if (w.lemma == "empty" || w.form == Form::kPast) return;  // "the empty truck"
      if (w.form == Form::kGerund || w.form == Form::kBase || w.form == Form::kPlural) {
        cur_.named_actions.push_back(*w.action);  // "the loading and hauling sequence"
        return;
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

  void on_pronoun() {
    const std::string& w = text(i_);
    if (w == "everything" || w == "anything" || w == "nothing" || w == "none") {
      if (w == "everything") cur_.soil = true;
      if (w == "anything" || w == "nothing") cur_.nothing = true;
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
    cur_.machines.push_back(std::move(m));
    prep_ = Prep::kNone;
    quant_ = {};
  }

  void on_preposition() {
    const std::string& w = text(i_);
    if (w == "to" && (verb_at(i_ + 1) || is(i_ + 1, C::kKeep))) return;  // an infinitive
    if (w == "of" || w == "via" || w == "through") return;
    if (w == "with" || w == "by") {
      instrument_ = true;
      return;
    }
    if (w == "between" || w == "near" || w == "beside") {
      relation(1);
      return;
    }
    if (w == "in" && is(i_ + 1, C::kTrip)) return;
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

  void on_conjunction() {
    if (!has_predicate()) return;  // "truck 1 and truck 2", "dump trucks 1 and 2"
    std::size_t j = skip_modifiers(i_ + 1);
    while (j < tokens_.size() && (text(j) == "then" || is(j, C::kPoliteness))) ++j;
    const bool prev_action_noun = !cur_.named_actions.empty() && i_ > 0 &&
                                  (is(i_ - 1, C::kActionNoun) || is(i_ - 1, C::kVerb));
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
        is(j, C::kOrdinal) || is(j, C::kQuantifier) || is(j, C::kSpeaker);
    if (predicate) next_clause(true);
  }

  // Whether the machine phrase at j is followed by a count or a verb of its own ("and
  // dump truck 2 once", "and truck 2 dumps"): a clause of its own.
  [[nodiscard]] bool counted_after_machine(std::size_t j) const {
    std::size_t k = j;
    while (k < tokens_.size() && (machine_noun_at(k) || is(k, C::kMachine))) ++k;
    if (number_word(text(k)) && !is(k + 1, C::kTime) && !is(k + 1, C::kBucket)) ++k;
    return verb_at(k) || number_word(text(k)).has_value() || text(k) == "once" ||
           text(k) == "twice" || text(k) == "thrice" || is(k, C::kModal) || is(k, C::kQuantifier);
  }

  void on_subordinator() {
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
      sequencer(1);
      return;
    }
    subordinate(w == "before"                   ? Link::kBefore
                : (w == "until" || w == "till") ? Link::kUntil
                                                : Link::kAfter);
  }

  void on_quantifier() {
    const std::string& w = text(i_);
    if (w == "each" || w == "every" || w == "both" || w == "all" || w == "either") {
      std::size_t j = i_ + 1;
      if (text(j) == "of") j = skip_modifiers(j + 1);
      if (number_word(text(j)) && machine_noun_at(j + 1)) ++j;
      if (machine_noun_at(skip_modifiers(j))) {
        quant_.distributive = true;
        quant_.words += (quant_.words.empty() ? "" : " ") + w;
        if (quant_.first_word.empty()) quant_.first_word = w;
        return;
      }
      if (is(j, C::kBucket) || is(j, C::kSoil) || number_word(text(j)) || is(j, C::kTrip) ||
          text(j) == "load" || text(j) == "loads") {
        return;  // "each bucket", "both buckets": read with the noun
      }
      // "send both", "both go", "load each once": the trucks spoken of, each of them.
      MachineRef m;
      m.pronoun = true;
      m.distributive = true;
      m.words = w;
      m.after_verb = has_predicate();
      const auto trucks = site_.machines_of_type(site::MachineType::kDumpTruck);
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
      cur_.counts.push_back({1, Unit::kTimes, false, false, false, true, false, w});
      return;
    }
    if (w == "single" && (is(i_ + 1, C::kTrip) || is(i_ + 1, C::kBucket))) {
      count_phrase(1);
      return;
    }
    // only, more, else, total, per: restrictive or read with a count
  }

  void on_ordinal() {
    const std::string& w = text(i_);
    static const char* kOrdinals[] = {"first", "second", "third", "fourth", "fifth"};
    // "First, ...", "second, load it": the order of the clauses, as written.
    const bool discourse =
        empty_clause() && (punct(i_ + 1) || verb_at(i_ + 1) || is(i_ + 1, C::kLightVerb));
    if (discourse) return;
    if (w == "other") {
      quant_.other = true;
    } else {
      for (int k = 0; k < 5; ++k) {
        if (w == kOrdinals[k]) quant_.ordinal = k;
      }
    }
    quant_.words += (quant_.words.empty() ? "" : " ") + w;
    if (quant_.first_word.empty()) quant_.first_word = w;
  }

  void on_adverb() {
    const std::string& w = text(i_);
    if (w == "there") {
      if (!last_place_.empty()) {
        cur_.places.push_back(
            {last_place_, Prep::kAt, has_predicate(), false, std::nullopt, "there"});
      }
    } else if (w == "here") {
      cur_.places.push_back({"", Prep::kAt, has_predicate(), true, std::nullopt, "here"});
    } else if (w == "back") {
      cur_.back = true;
    } else if (w == "anywhere") {
      cur_.nothing = true;
    }
  }

  struct Quant {
    bool distributive = false;
    int count = 0;
    int ordinal = -1;
    bool other = false;
    std::string words;
    std::string first_word;
    std::string count_word;  // "four" in "all four carriers"
  };

  std::vector<Token> tokens_;
  std::vector<std::optional<Word>> words_;
  const site::Site& site_;
  std::vector<SitePhrase> phrases_;
  std::size_t i_ = 0;
  Reading out_;
  Clause cur_;
  Quant quant_;
  Prep prep_ = Prep::kNone;
  bool negation_ = false;
  bool passive_aux_ = false;
  bool instrument_ = false;
  bool possessive_ = false;
  bool total_next_ = false;
  bool sentence_ended_ = true;
  bool comma_ = false;
  bool group_cut_ = false;  // a sequencer or subordinator starts a new group
  int sentence_ = 0;
  int group_ = 0;
  std::size_t sentence_begin_ = 0;
  std::string last_place_;
  std::string last_place_words_;
  std::vector<std::string> last_machines_;
};

}  // namespace

Reading read_clauses(std::string_view instruction, const site::Site& site) {
  return Reader(instruction, site).run();
}

}  // namespace tandem::planner::offline
