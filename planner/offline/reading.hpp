#pragma once
// What the offline reader makes of an instruction before any planning: clauses, each
// one predicate with its arguments (machines, places, counts) and how it is ordered
// against the others. Internal to the offline planner; the interpreter turns clauses
// into a task.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/offline/lexicon.hpp"
#include "site/site.hpp"

namespace tandem::planner::offline {

/// A reference to machines: "dump truck 2", "both trucks", "each of the two trucks",
/// "it", "the first one".
struct MachineRef {
  std::vector<std::string> ids;  ///< resolved site ids; empty for a pronoun not yet resolved
  bool distributive = false;     ///< each, both, all: a count applies to every one
  bool pronoun = false;          ///< it, them, one: refers to machines named before
  bool excluded = false;         ///< "not dump truck 1", "truck 1 is not used"
  bool excepted = false;         ///< "all trucks but truck 2": taken out of the others named
  bool after_verb = false;       ///< object (or instrument) rather than subject
  bool instrument = false;       ///< with, by, using: the machine that does the work
  bool destination = false;      ///< into, onto: "into the truck"
  std::optional<site::MachineType> type;
  std::string words;  ///< as written, for messages
};

enum class Prep { kNone, kAt, kFrom, kTo, kInto, kNear };

/// A place: a site place, "there" (the place named last), "here" (where the machine is).
struct PlaceRef {
  std::string name;  ///< site place name; empty for "here"
  Prep prep = Prep::kNone;
  bool after_verb = false;
  bool here = false;  ///< here, its current location, where it is
  /// "its parking", "the parking" on a site with several: the place of this kind where
  /// the machine spoken of started.
  std::optional<site::PlaceKind> own_kind;
  std::string words;
  bool start = false;  ///< "where it started": the place the machine spoken of started at
};

enum class Unit { kNone, kTimes, kBuckets, kTrips };

/// "three times", "two buckets each", "one per trip", "a total of four", "twice more".
struct Count {
  int n = 1;
  Unit unit = Unit::kNone;
  bool per_trip = false;     ///< per trip, at a time
  bool each = false;         ///< "N ... each": per truck or per trip
  bool total = false;        ///< a total of, in total, in all
  bool more = false;         ///< more, again, another: beyond what was done
  bool anaphoric = false;    ///< "both buckets", "the two loads": what was dug already
  bool bound = false;        ///< "at most", "up to", "no more than": a limit, not how many
  bool per_machine = false;  ///< "two per truck": each machine's share
  bool part = false;         ///< "two of them": part of the soil spoken of
  std::string words;
};

/// How a clause is ordered against its neighbours.
enum class Link {
  kSequence,  ///< in the order written (and, then, a new sentence)
  kBefore,    ///< "before X, Y" / "Y before X": this clause (X) happens after the main one
  kAfter,     ///< "after X", "once X", "when X": this clause happens before the main one
  kUntil,     ///< "until X": X bounds the main clause's count
};

struct Clause {
  std::optional<Action> action;
  std::string lemma;  ///< the verb as the lexicon knows it ("load", "put", "take")
  Word::Form form = Word::Form::kBase;
  bool negated = false;
  bool passive = false;  ///< "the truck is loaded", "gets loaded", "the truck loaded once"
  /// Action nouns the clause names ("the loading and hauling sequence").
  std::vector<Action> named_actions;
  bool light_verb = false;  ///< perform, do, make (with no action of its own)
  bool soil = false;        ///< soil, the load, everything, it (as soil)
  bool anaphor = false;     ///< it, this, that, the same (as the object of do/repeat)
  bool soil_again = false;  ///< "that bucket", "those buckets", "this soil": soil spoken of
  /// "the rest", "the remainder", "the others": what is left of the soil dug before
  bool rest = false;
  bool goes_first = false;  ///< "..., truck 2 first": the machines named lead the work
  bool goes_last = false;   ///< "dump one there last": after the rest of the work
  bool nothing = false;     ///< anything, anywhere, nothing
  /// "anywhere else", "elsewhere", "any other place": a negation of the work at places
  /// other than those named, not of the work
  bool elsewhere = false;
  bool back = false;  ///< back (return to where it was)
  bool initial_pose = false;
  bool bed = false;  ///< the bed, its vessel
  /// "until it is full": a condition with no count, which tandem cannot plan to
  bool condition = false;
  /// "load two buckets; once it has three": a state the loading before it does not reach
  bool contradicts = false;
  bool trip_word = false;  ///< "make trips", a trip noun without a count
  /// "when you get a chance": a politeness idiom; with no machine, place or count it is
  /// no work
  bool framing = false;
  /// "the truck can take two per trip": what a machine can do, said of the work
  bool ability = false;
  /// "keep the load in the truck": the soil stays where it is (no work)
  bool keeps_soil = false;
  /// "after the second bucket": which bucket (from 1) the clause names, 0 for none
  int ordinal_bucket = 0;
  /// "after the second bucket" with no work before it: a moment no work makes
  bool unmade = false;
  /// "two trips: the first with three buckets, the second with one": trip k (from 0)
  /// of the trips counted last
  std::optional<int> trip_ordinal;
  /// "do not dig more than once": at most this many (a bound, not a count of work)
  std::optional<int> at_most;
  std::vector<MachineRef> machines;
  std::vector<PlaceRef> places;
  std::vector<Count> counts;
  Link link = Link::kSequence;
  bool subordinate = false;
  bool leading = false;         ///< a subordinate clause written before its main clause
  bool sentence_start = false;  ///< first clause of a sentence
  bool comma_start = false;     ///< follows a comma inside a sentence
  /// "dump it each time", "after each load": once for each time of the counted
  /// loading before it
  bool each_time = false;
  /// "X; before that, Y" / "X. Before that, Y.": Y and the rest of its sentence happen
  /// before X, what was said of the sentence this one names (the sentence so far, or
  /// the one before when Y starts a sentence); -1 for none.
  int earlier_than = -1;
  int sentence = 0;  ///< which sentence (0-based)
  int group = 0;     ///< clauses joined by "and" share a group
  std::string text;  ///< the clause's words, for messages
};

/// Something the reader could not place: a word not in the lexicon or the site, a
/// number naming no machine or place. `suggestion` is the nearest known word, if any.
struct Unplaced {
  std::string word;
  std::string reason;
  std::string suggestion;
};

struct Reading {
  std::vector<Clause> clauses;
  std::vector<Unplaced> unplaced;
  /// "in three equal trips", "split evenly": the word, when trips must carry alike.
  std::string even_trips;
};

[[nodiscard]] Reading read_clauses(std::string_view instruction, const site::Site& site);

}  // namespace tandem::planner::offline
