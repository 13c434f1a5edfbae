#pragma once
// The clause reader's state and its steps, shared by reader.cpp (tokens, clauses,
// counts), reader_names.cpp (the site's places and machines, noun phrases of machines),
// reader_words.cpp (the words of each class) and reader_quantifiers.cpp. Internal to
// the offline planner: read_clauses() in reading.hpp is its interface.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/offline/reading.hpp"
#include "planner/offline/tokens.hpp"

namespace tandem::planner::offline::reader {

using C = WordClass;
using Form = Word::Form;

/// The words of a name ("dump_truck_1" -> dump, truck, 1).
[[nodiscard]] std::vector<std::string> split(std::string_view name);

// A name of the site as words: a place (name or synonym), a machine id, or the words
// of a place kind ("parking", "dumping site") for a site that names its places otherwise.
struct SitePhrase {
  std::vector<std::string> words;
  enum class Kind { kPlace, kMachine, kPlaceKind } kind;
  std::string id;
  site::PlaceKind place_kind = site::PlaceKind::kParking;
};

/// Every name of the site as words, longest first.
[[nodiscard]] std::vector<SitePhrase> site_phrases(const site::Site& site);

class Reader {
 public:
  Reader(std::string_view instruction, const site::Site& site);

  Reading run();

 private:
  // --- tokens ------------------------------------------------------------------------
  [[nodiscard]] const std::string& text(std::size_t i) const;
  [[nodiscard]] bool punct(std::size_t i) const { return i < tokens_.size() && tokens_[i].punct; }
  [[nodiscard]] bool is(std::size_t i, C c) const;
  [[nodiscard]] const Word* word(std::size_t i) const;
  [[nodiscard]] bool verb_at(std::size_t i) const;
  // The first index from i that is not a determiner, possessive or adjective.
  [[nodiscard]] std::size_t skip_modifiers(std::size_t i) const;
  [[nodiscard]] bool machine_noun_at(std::size_t i) const;
  // Whether the number at i, after a machine's name, numbers the machine ("truck 2")
  // rather than counting the work that follows ("the truck 3 times", "2 buckets").
  [[nodiscard]] bool machine_number_at(std::size_t i) const;

  // --- clauses -----------------------------------------------------------------------
  [[nodiscard]] bool has_predicate() const { return cur_.action || cur_.light_verb; }
  [[nodiscard]] bool empty_clause() const;
  void close();
  // Starts a clause; a clause cut by "and" inside a subordinate one stays subordinate.
  void next_clause(bool keep_subordinate);
  void mark_clause_start();
  void append_text(std::size_t i);

  void unplaced(std::string word, std::string reason, std::string suggestion = "");

  // --- the pass ----------------------------------------------------------------------
  void step();

  void on_punct(char mark);

  void drop_framing_heading();

  // Fixed expressions: read as one unit.
  bool multiword();

  /// `appended`: the first word's text is in the clause already.
  bool relation(std::size_t n, bool appended = false);

  /// `appended`: the word's text is in the clause already.
  bool sequencer(std::size_t n, bool appended = false);

  void subordinate(Link link);

  // "once" opens a clause ("once it is full", "once the truck has arrived") when a
  // subject and a verb follow; otherwise it is a count ("load it once and haul it").
  [[nodiscard]] bool once_as_conjunction() const;

  std::size_t site_phrase();
  /// The phrase of a place's name (or kind) that starts at `at`, after any determiner,
  /// and the words it takes with them (`taken`); nullptr when none does.
  [[nodiscard]] const SitePhrase* place_phrase_at(std::size_t at, std::size_t& taken) const;
  /// How many words of a place's name (or kind) start at `at`, after any determiner; 0
  /// when none does.
  [[nodiscard]] std::size_t place_words_at(std::size_t at) const;
  /// The site place named at `at` (after any determiner: by a name, or by a kind the
  /// site has one place of), with the words it takes; nullopt when none is.
  [[nodiscard]] std::optional<std::pair<std::string, std::size_t>> place_named_at(
      std::size_t at) const;

  static std::string join(const std::vector<std::string>& words);

  void add_place(const std::string& name, const std::vector<std::string>& words);
  // "the parking", "its parking place": the only place of that kind, or for a site with
  // several, the one the machine spoken of started at.
  void add_place_of_kind(site::PlaceKind kind, const std::string& words);

  // --- machines ----------------------------------------------------------------------
  MachineRef machine_ref(std::vector<std::string> ids, std::optional<site::MachineType> type,
                         std::string words);
  void add_machine(MachineRef m);

  void machine_phrase();

  // The machines of `all` not spoken of last ("the other truck").
  std::vector<std::string> other_than(const std::vector<const site::Machine*>& all) const;

  // --- counts ------------------------------------------------------------------------
  void count_phrase(int n, bool times = false);

  // --- words -------------------------------------------------------------------------
  void unknown_word();

  // Whether the token at i is a noun in a verb's spelling: "the load", "its place",
  // "two loads", "the loading and hauling sequence".
  [[nodiscard]] bool noun_use(std::size_t i) const;

  void on_word(const Word& w);

  void set_action(const Word& w, Form form);

  void on_verb(const Word& w);
  void on_distribute(const Word& w);

  void on_pronoun();

  void on_preposition();

  void on_conjunction();

  // Whether the machine phrase at j is followed by a count or a verb of its own ("and
  // dump truck 2 once", "and truck 2 dumps"): a clause of its own.
  [[nodiscard]] bool counted_after_machine(std::size_t j) const;
  /// Only a count of trips from `j` to the clause's end ("two runs", "a single trip").
  [[nodiscard]] bool only_trip_count_from(std::size_t j) const;
  /// "one bucket per trip" to the end of the clause: what each trip carries.
  [[nodiscard]] bool only_load_per_trip_from(std::size_t j) const;
  [[nodiscard]] std::size_t blended_prefix(const SitePhrase& p, std::size_t at) const;
  std::size_t modified_place_noun();

  void on_subordinator();

  /// "that bucket", "those buckets", "this soil": the noun at i_ after a demonstrative.
  [[nodiscard]] bool demonstrative_before() const;

  /// "dump it each time", "after each load", "each time it is loaded,": marks the clause
  /// it belongs to as done once per time of the counted loading before it.
  bool each_time_phrase();

  void on_quantifier();

  void on_ordinal();
  // "two trips: the first with three buckets": whether an ordinal with no noun after it
  // means a trip (trips were counted last, at least k + 1), rather than a truck.
  [[nodiscard]] bool ordinal_is_a_trip(int k) const;

  void on_adverb();

  struct Quant {
    bool distributive = false;
    int count = 0;
    int ordinal = -1;
    std::vector<int> coordinated;  ///< "the first and the second carrier": those before the last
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
  bool except_ = false;  ///< "all trucks except": the machine named next is taken out
  bool possessive_ = false;
  /// "don't dig more than that": a bound the work asked for keeps anyway; the clause
  /// asks for nothing.
  bool bound_only_ = false;
  bool total_next_ = false;
  bool bound_next_ = false;      // "at most two buckets per trip": the count that follows
  std::string bound_words_;      // "at most", "up to", "no more than"
  bool each_time_next_ = false;  ///< "each time it is loaded, dump it": for the next clause
  bool sentence_ended_ = true;
  bool comma_ = false;
  bool group_cut_ = false;  // a sequencer or subordinator starts a new group
  int sentence_ = 0;
  int group_ = 0;
  std::size_t sentence_begin_ = 0;
  std::string last_place_;
  std::size_t after_place_ = 0;                           // the token after the last place name
  std::size_t aside_end_ = static_cast<std::size_t>(-1);  // the comma closing an aside
  // "the first three ..." was read: the soil is being shared out in the order written, so
  // "the last one" is a bucket, not a machine
  bool soil_in_order_ = false;
  // "between the loading site and the dumping site": the "and" that leads to the second
  // place (read as "to"), or npos
  std::size_t between_and_ = static_cast<std::size_t>(-1);
  std::size_t floating_quantifier_ =
      static_cast<std::size_t>(-1);  ///< "carriers 1 and 3 each take"
  std::vector<std::string> last_machines_;
};

}  // namespace tandem::planner::offline::reader
