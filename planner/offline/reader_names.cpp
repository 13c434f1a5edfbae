// The site's names in an instruction: its places and machines by name, synonym or
// kind (longest first, "the temporary stock area" with a word the lexicon does not
// know), and noun phrases of machines ("dump trucks 1 and 2", "the other truck").

#include <algorithm>

#include "common/suggest.hpp"
#include "planner/offline/reader.hpp"

namespace tandem::planner::offline::reader {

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
    // "pile the soil at the temporary site": a place's one-word name where a verb
    // stands (nothing done yet, its object next) is the verb.
    const auto verb_here = [&] {
      const Word* w = word(i_);
      const std::size_t j = i_ + 1;
      return p.words.size() == 1 && w != nullptr && w->word_class == C::kVerb && !has_predicate() &&
             !(i_ > 0 && (is(i_ - 1, C::kDeterminer) || is(i_ - 1, C::kPossessive) ||
                          is(i_ - 1, C::kPreposition))) &&
             (is(j, C::kDeterminer) || is(j, C::kPossessive) || is(j, C::kPronoun) ||
              is(j, C::kSoil) || is(j, C::kBucket) || number_word(text(j)).has_value());
    };
    if (match && verb_here()) continue;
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
    const std::size_t after = i_ + p.words.size();
    // So is one with a number after it ("dump truck 3" where the site's one truck is
    // "dump_truck"): the number names a truck, not a count of the work.
    if (p.kind == SitePhrase::Kind::kMachine && (quantified || machine_number_at(after)) &&
        is(i_ + p.words.size() - 1, C::kMachine))
      continue;
    // "dumping site 2" where the site has one: a number right after a place's name, and
    // the phrase ending there, names a place (not "the dumping site 2 times", "the
    // loading site one after the other").
    const bool ends_after = after + 1 >= tokens_.size() || punct(after + 1) ||
                            is(after + 1, C::kConjunction) || is(after + 1, C::kSequencer);
    const bool numbered = p.kind != SitePhrase::Kind::kMachine && !punct(after) &&
                          number_word(text(after)).has_value() && ends_after;
    switch (p.kind) {
      case SitePhrase::Kind::kPlace:
        if (numbered) {
          unplaced(text(after), "the site has no " + join(p.words) + " " + text(after) + " (" +
                                    join(p.words) + " is " + p.id + ")");
          return p.words.size() + 1;
        }
        add_place(p.id, p.words);
        break;
      case SitePhrase::Kind::kMachine: {
        MachineRef m = machine_ref({p.id}, site_.find_machine(p.id)->type, join(p.words));
        add_machine(std::move(m));
        break;
      }
      case SitePhrase::Kind::kPlaceKind:
        if (numbered) {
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
  return modified_place_noun();
}

const SitePhrase* Reader::place_phrase_at(std::size_t at, std::size_t& taken) const {
  std::size_t start = at;
  while (start < tokens_.size() && is(start, C::kDeterminer)) ++start;
  for (const SitePhrase& p : phrases_) {
    if (p.kind == SitePhrase::Kind::kMachine || p.words.empty() ||
        start + p.words.size() > tokens_.size())
      continue;
    bool match = true;
    for (std::size_t k = 0; k < p.words.size() && match; ++k)
      match = !punct(start + k) && text(start + k) == p.words[k];
    if (!match) continue;
    taken = start - at + p.words.size();
    return &p;
  }
  return nullptr;
}

std::optional<std::pair<std::string, std::size_t>> Reader::place_named_at(std::size_t at) const {
  std::size_t taken = 0;
  const SitePhrase* p = place_phrase_at(at, taken);
  if (p == nullptr) return std::nullopt;
  if (p->kind != SitePhrase::Kind::kPlaceKind) return std::pair{p->id, taken};
  std::vector<std::string> of_kind;
  for (const site::Place& pl : site_.places) {
    if (pl.kind == p->place_kind) of_kind.push_back(pl.name);
  }
  if (of_kind.size() != 1) return std::nullopt;
  return std::pair{of_kind.front(), taken};
}

std::size_t Reader::place_words_at(std::size_t at) const {
  std::size_t taken = 0;
  return place_phrase_at(at, taken) != nullptr ? taken : 0;
}

// "the temporary yard", "the disposal spot", "the temp site": a word the lexicon does not
// know that is in the names of one place only (or the start of such a word, four letters
// or more), before a noun for a place, names that place.
std::size_t Reader::modified_place_noun() {
  if (punct(i_) || word(i_) != nullptr || !is(i_ + 1, C::kPlaceWord)) return 0;
  const std::string& w = text(i_);
  const auto names = [&](const std::string& name_word) {
    return name_word == w ||
           (w.size() >= 4 && name_word.size() > w.size() && name_word.compare(0, w.size(), w) == 0);
  };
  std::string id;
  for (const SitePhrase& p : phrases_) {
    if (p.kind != SitePhrase::Kind::kPlace || std::none_of(p.words.begin(), p.words.end(), names))
      continue;
    if (!id.empty() && id != p.id) return 0;  // "excavation point": which one?
    id = p.id;
  }
  if (id.empty()) return 0;
  add_place(id, {text(i_), text(i_ + 1)});
  after_place_ = i_ + 2;
  return 2;
}

std::string Reader::join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

void Reader::add_place(const std::string& name, const std::vector<std::string>& words) {
  cur_.places.push_back({name, prep_, has_predicate(), false, std::nullopt, join(words), false});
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
  cur_.places.push_back({"", prep_, has_predicate(), false, kind, words, false});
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
  m.excepted = except_;
  except_ = false;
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
    // "truck number 2", "trucks no. 1 and 2": the noun of the numeral
    const bool number_noun = text(j) == "number" || text(j) == "numbers" || text(j) == "no" ||
                             text(j) == "nos" || text(j) == "#";
    if (number_noun && number_word(text(j + 1))) ++j;
    // A number followed by a count noun counts something else: "the truck 3 times".
    if (!machine_number_at(j)) break;
    const int n = *number_word(text(j));
    if (!numbers.empty() && j == i_ + 1 + (number_noun ? 1 : 0)) break;
    // "three buckets into truck 1 and two into truck 2": a count of the work that follows
    const bool into_machine =
        is(j + 1, C::kPreposition) && (machine_noun_at(j + 2) || machine_noun_at(j + 3) ||
                                       is(j + 2, C::kMachine) || is(j + 3, C::kMachine));
    if (!numbers.empty() && !cur_.counts.empty() && into_machine) break;
    for (std::size_t k = i_ + 1; k <= j; ++k) append_text(k);
    words += " " + text(j);
    numbers.push_back(n);
    i_ = j;
  }
  const bool from_ordinals = numbers.empty() && !quant_.coordinated.empty();
  if (from_ordinals) {
    for (int k : quant_.coordinated) numbers.push_back(k + 1);
    numbers.push_back(quant_.ordinal + 1);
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
        unplaced(from_ordinals ? quant_.words : std::to_string(n), have);
      }
    }
  } else if (quant_.ordinal == 0 && quant_.count > 0) {
    // "the first two carriers": the first that many
    if (quant_.count > static_cast<int>(all.size())) {
      unplaced(quant_.count_word, have);
    } else {
      for (int k = 0; k < quant_.count; ++k) ids.push_back(all[static_cast<std::size_t>(k)]->id);
    }
  } else if (quant_.ordinal > 0 && quant_.count > 0) {
    unplaced(quant_.words, "say which " + kind + "s by number");  // "the second two trucks"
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

}  // namespace tandem::planner::offline::reader
