#pragma once
// The offline reader's vocabulary: every English word it knows, by word class, with
// the action a verb or an action noun stands for. Words that carry no work (politeness,
// the speaker, modal verbs, determiners) are known by their class, so the reader skips
// a class, never a word picked for one sentence. Place and machine names are not here:
// they come from the site file.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "site/site.hpp"

namespace tandem::planner::offline {

/// What a verb (or the noun made from it: "the loading") asks for.
enum class Action {
  kDig,      ///< excavate, dig, scoop: soil out of the ground
  kPut,      ///< load, put, release, drop, fill: soil into a truck or onto a place
  kCarry,    ///< transport, haul, carry, deliver: soil taken somewhere by truck
  kConvey,   ///< move, bring, take, send: a machine, or soil, to a place
  kDrive,    ///< drive, go, travel, head, park, come: a machine to a place
  kDump,     ///< dump, unload, tip, empty: a truck's load out of its bed
  kLevel,    ///< level, flatten, smooth, grade
  kGather,   ///< gather, collect
  kReturn,   ///< return: back to where it was, or its initial pose
  kRepeat,   ///< repeat, redo
  kStay,     ///< stay, remain, wait: no move
  kLeave,    ///< leave: soil somewhere (put), a machine where it is (stay), or depart
  kUse,      ///< use, employ: the machines that do the work
  kReceive,  ///< get, receive: a truck given buckets ("gets two buckets", "gets loaded")
  kArrive,   ///< arrive, reach: a machine at a place
  kFinish,   ///< finish, complete (done): a state that orders, asks for nothing
};

enum class WordClass {
  kVerb,         ///< an action verb (`action` says which)
  kLightVerb,    ///< perform, do, make, execute: the work is in its object
  kCausative,    ///< have, let: "have the excavator dig" (the agent follows)
  kAttitude,     ///< need, want, like, know, think: the speaker's wish or view; the work is in what
                 ///< follows
  kKeep,         ///< keep, continue: "keep loading" (the work is the gerund)
  kModal,        ///< should, could, would, can, must, will, shall, may, might
  kAuxiliary,    ///< be, have (aux), get (passive)
  kPoliteness,   ///< please, kindly, thanks, okay, right, great, sure
  kManner,       ///< carefully, slowly, safely, perhaps: how, not what
  kSpeaker,      ///< I, we, you, us, me, my, your, our
  kDiscourse,    ///< job, task, plan, goal, today: framing nouns of a heading
  kSize,         ///< small, big, short: read only of a framing noun ("a small job")
  kActionNoun,   ///< excavation, loading, hauling (`action` says which)
  kDistribute,   ///< split, divide, spread: soil shared out over trips ("split over two trips")
  kGenericWork,  ///< action, sequence, thing, cycle, operation, work: "the whole thing"
  kMachine,      ///< truck, carrier, excavator (`machine` says which type)
  kSoil,         ///< soil, dirt, earth, material, spoil
  kBed,          ///< bed, vessel: the body of a dump truck
  kPose,         ///< pose, posture: "the initial pose"
  kBucket,       ///< bucket, bucketful, scoop, load: a count of bucket loads
  kTrip,         ///< trip, truckload, run, round, journey: a count of trips
  kTime,         ///< time: "three times"
  kPlaceWord,    ///< site, area, zone, place, spot, location, position
  kDeterminer,   ///< the, a, an, this, that, these, those, some, any
  kPossessive,   ///< its, their
  kPronoun,      ///< it, them, they, one ("the first one")
  kRelative,     ///< which, who: "the truck, which then dumps" (the machine just named)
  kPreposition,  ///< at, to, into, onto, from, with, by, of, for, in, on, near, between
  kConjunction,  ///< and, but, or, as well
  kSequencer,    ///< then, afterwards, next, finally, later
  kSubordinator,  ///< before, after, once, when, until, while, as soon as, if
  kNegation,      ///< not, never, no, without
  kQuantifier,    ///< each, every, both, all, total, another, more, again, only, single
  kOrdinal,       ///< first, second, third, other
  kAdverb,        ///< there, here, back, away, out, off, up, anywhere, just, also
  kAdjective,     ///< full, empty (state), loaded, current, same, whole, else
  kNumber,        ///< one, two, 3
};

struct Word {
  WordClass word_class = WordClass::kAdverb;
  std::optional<Action> action;              ///< for verbs and action nouns
  std::optional<site::MachineType> machine;  ///< for machine nouns
  std::string lemma;
  /// How the word was inflected: a past participle ("loaded") or gerund ("loading")
  /// reads differently from a finite verb.
  enum class Form { kBase, kThird, kPast, kGerund, kPlural } form = Form::kBase;
};

/// The word as the lexicon knows it (its lemma found through inflections: "digging",
/// "dug", "trucks", "carries"), or nullopt when the lexicon has no such word.
[[nodiscard]] std::optional<Word> look_up(std::string_view word);

/// Whether a verb's object is the container the soil goes into, not the soil: "load the
/// truck", "fill it", "give it a bucket", "it gets / receives a bucket". Its pronoun is
/// a truck's.
[[nodiscard]] bool fills_its_object(std::string_view lemma);

/// What a verb means where it is used as a noun or an adjective ("the load", "its
/// place", "the empty truck", "the loading and hauling sequence").
enum class NounSense {
  kWork,     ///< the work it names: "the loading", "two excavations"
  kSoil,     ///< the soil: "the load", "its load"
  kNothing,  ///< no work: "its parking place", "the empty truck"
};
[[nodiscard]] NounSense noun_sense(std::string_view lemma);

/// "three" -> 3, "12" -> 12; nullopt for anything else (and for numbers above 999).
[[nodiscard]] std::optional<int> number_word(std::string_view word);

/// "first" -> 1, "second" -> 2, ... "fifth" -> 5; nullopt for anything else.
[[nodiscard]] std::optional<int> ordinal_word(std::string_view word);

/// Every lemma of the lexicon, for "did you mean" suggestions.
[[nodiscard]] const std::vector<std::string>& lexicon_lemmas();

}  // namespace tandem::planner::offline
