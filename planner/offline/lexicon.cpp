#include "planner/offline/lexicon.hpp"

#include <algorithm>
#include <map>

namespace tandem::planner::offline {
namespace {

using C = WordClass;
using A = Action;

struct Entry {
  WordClass word_class;
  std::optional<Action> action;
  std::optional<site::MachineType> machine;
};

const std::map<std::string, Entry, std::less<>>& table() {
  static const std::map<std::string, Entry, std::less<>> kTable = [] {
    std::map<std::string, Entry, std::less<>> t;
    const auto verbs = [&](Action a, std::initializer_list<const char*> words) {
      for (const char* w : words) t[w] = {C::kVerb, a, std::nullopt};
    };
    const auto nouns = [&](Action a, std::initializer_list<const char*> words) {
      for (const char* w : words) t[w] = {C::kActionNoun, a, std::nullopt};
    };
    const auto words = [&](WordClass c, std::initializer_list<const char*> list) {
      for (const char* w : list) t[w] = {c, std::nullopt, std::nullopt};
    };
    verbs(A::kDig, {"excavate", "dig", "scoop", "grab"});
    verbs(A::kPut, {"load", "put", "drop", "deposit", "release", "place", "pile", "stockpile",
                    "give", "fill", "heap", "stack", "set"});
    verbs(A::kCarry, {"transport", "haul", "carry", "deliver", "ferry", "shift"});
    verbs(A::kConvey, {"move", "bring", "take", "send", "relocate", "transfer", "dispatch"});
    verbs(A::kDrive, {"drive", "go", "travel", "head", "park", "come", "proceed", "reposition",
                      "steer", "stop"});
    verbs(A::kDump, {"dump", "unload", "tip", "empty", "discharge", "pour"});
    verbs(A::kLevel, {"level", "flatten", "smooth", "grade", "even"});
    verbs(A::kGather, {"gather", "collect"});
    verbs(A::kReturn, {"return"});
    verbs(A::kRepeat, {"repeat", "redo"});
    verbs(A::kStay, {"stay", "remain", "wait", "stand"});
    verbs(A::kLeave, {"leave"});
    verbs(A::kUse, {"use", "employ", "utilize", "utilise", "alternate", "rotate", "touch"});
    verbs(A::kReceive, {"get", "receive"});
    verbs(A::kArrive, {"arrive", "reach"});
    verbs(A::kFinish, {"finish", "complete"});
    // Nouns of their own; gerunds ("digging", "the loading") are read from their verb.
    nouns(A::kDig, {"excavation"});
    nouns(A::kCarry, {"transportation", "haulage", "delivery"});
    words(C::kLightVerb, {"perform", "do", "make", "execute", "conduct"});
    words(C::kCausative, {"have", "let"});
    words(C::kAttitude, {"need", "want", "like", "wish", "require", "know", "think", "hope",
                         "believe", "suppose", "guess", "appreciate", "prefer", "help", "ask"});
    words(C::kKeep, {"keep", "continue", "start", "begin"});
    words(C::kModal,
          {"should", "could", "would", "can", "must", "will", "shall", "may", "might", "ought"});
    // "hold" and "contain" as states: "until it holds two buckets".
    words(C::kAuxiliary, {"be", "am", "is", "are", "was", "were", "been", "being", "has", "had",
                          "hold", "contain"});
    // "would you mind", "if it's not too much trouble", "quick one:".
    words(C::kPoliteness,
          {"please",      "kindly",      "thanks",   "thank", "okay",    "ok",     "right",
           "great",       "hi",          "hello",    "hey",   "simple",  "easy",   "possible",
           "what",        "sure",        "fine",     "well",  "alright", "good",   "nice",
           "mind",        "trouble",     "bother",   "quick", "chance",  "moment", "minute",
           "opportunity", "appreciated", "grateful", "lot",   "cheers",  "folks",  "everyone",
           "guys",        "pls",         "plz",      "thx"});
    // How the work is done, not what it is: "carefully load the truck".
    words(C::kManner, {"carefully", "slowly",   "safely",      "gently", "quickly", "promptly",
                       "smoothly",  "properly", "efficiently", "maybe",  "perhaps", "probably",
                       "basically", "actually", "simply",      "really", "asap",    "exactly",
                       "precisely", "safety",   "care",        "careful"});
    // Who asks for the work: "the site manager asks for two buckets ...".
    words(C::kSpeaker, {"i", "we", "you", "us", "me", "my", "your", "our", "manager", "foreman",
                        "supervisor", "client", "boss", "engineer"});
    // Framing and the time it is said for: "the goal for this morning", "today's job".
    words(
        C::kDiscourse,
        {"job", "task", "plan", "goal", "aim", "today", "instruction", "order", "mission",
         "assignment", "morning", "afternoon", "evening", "tonight", "tomorrow", "yesterday",
         "shift", "meeting", "briefing", "discussed", "agreed", "mentioned", "request", "note",
         "available", "reminder", "update", "objective", "priority", "agenda", "schedule", "item",
         "list", "operator", "driver", "staff",
         // times of day: the plan keeps no clock ("before lunch, haul three buckets")
         "lunch", "lunchtime", "noon", "midday", "breakfast", "dinner", "night", "week", "weekend",
         "monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"});
    words(C::kSize, {"small", "little", "short", "tiny", "big", "large", "minor", "major"});
    words(C::kDistribute, {"split", "divide", "spread", "distribute"});
    words(C::kGenericWork,
          {"action", "sequence", "thing", "cycle", "operation", "work", "step", "routine",
           "process", "procedure", "pass", "pair", "team", "fleet", "combination", "crew"});
    for (const char* w : {"truck", "dumptruck", "carrier", "hauler", "lorry"})
      t[w] = {C::kMachine, std::nullopt, site::MachineType::kDumpTruck};
    for (const char* w : {"excavator", "digger"})
      t[w] = {C::kMachine, std::nullopt, site::MachineType::kExcavator};
    words(C::kSoil, {"soil", "dirt", "earth", "material", "spoil", "muck"});
    words(C::kBed, {"bed", "vessel"});
    words(C::kPose, {"pose", "posture"});
    words(C::kBucket, {"bucket", "bucketful", "scoopful"});
    words(C::kTrip, {"trip", "truckload", "journey", "round", "run"});
    words(C::kTime, {"time"});
    // "place" is a verb here; its noun ("its parking place") is read as a noun use.
    words(C::kPlaceWord,
          {"site", "area", "zone", "spot", "location", "position", "point", "ground", "yard", "lot",
           "patch", "plot", "field", "pad", "bay", "corner", "storage"});
    words(C::kDeterminer, {"the", "a", "an", "this", "that", "these", "those", "some", "any"});
    words(C::kPossessive, {"its", "their"});
    words(C::kPronoun,
          {"it", "them", "they", "one", "everything", "anything", "nothing", "none", "that"});
    words(C::kRelative, {"which", "who"});
    words(C::kPreposition, {"at",     "to",      "into", "onto", "from",    "with",   "by",
                            "of",     "for",     "in",   "on",   "near",    "beside", "between",
                            "toward", "towards", "next", "via",  "through", "inside"});
    words(C::kConjunction, {"and", "but", "or", "so", "except"});
    words(C::kSequencer, {"then", "afterwards", "afterward", "finally", "later", "lastly",
                          "subsequently", "meanwhile"});
    words(C::kSubordinator,
          {"before", "after", "once", "when", "until", "till", "while", "as", "if", "soon"});
    words(C::kNegation, {"not", "never", "no", "without", "skip", "omit"});
    words(C::kQuantifier, {"each", "every", "both", "all", "total", "another", "more", "again",
                           "only", "single", "altogether", "per", "either", "else"});
    words(C::kOrdinal, {"first", "second", "third", "fourth", "fifth", "other", "last", "final"});
    words(C::kAdverb,
          {"there",        "here",          "back",     "away",     "out",       "off",
           "up",           "down",          "over",     "anywhere", "elsewhere", "just",
           "also",         "too",           "ahead",    "now",      "around",    "where",
           "instead",      "together",      "directly", "straight", "currently", "alternately",
           "successively", "consecutively", "alone",    "evenly",   "equally",   "yet",
           "equal",        "aside"});
    words(C::kAdjective, {"full", "current", "same", "whole", "entire", "initial", "home", "parked",
                          "done", "ready"});
    t["load"] = {C::kVerb, A::kPut, std::nullopt};  // also a noun: see the reader
    return t;
  }();
  return kTable;
}

const std::map<std::string, std::string, std::less<>>& irregular() {
  static const std::map<std::string, std::string, std::less<>> kIrregular = {
      {"dug", "dig"},      {"took", "take"},    {"taken", "take"},   {"brought", "bring"},
      {"sent", "send"},    {"went", "go"},      {"gone", "go"},      {"drove", "drive"},
      {"driven", "drive"}, {"made", "make"},    {"left", "leave"},   {"got", "get"},
      {"gotten", "get"},   {"kept", "keep"},    {"came", "come"},    {"did", "do"},
      {"done", "do"},      {"does", "do"},      {"has", "has"},      {"had", "had"},
      {"goes", "go"},      {"leaves", "leave"}, {"began", "begin"},  {"begun", "begin"},
      {"held", "hold"},    {"ran", "run"},      {"emptied", "empty"}};
  return kIrregular;
}

bool known(std::string_view w) { return table().find(w) != table().end(); }

}  // namespace

NounSense noun_sense(std::string_view lemma) {
  if (lemma == "load") return NounSense::kSoil;
  if (lemma == "place" || lemma == "park" || lemma == "empty") return NounSense::kNothing;
  return NounSense::kWork;
}

bool fills_its_object(std::string_view lemma) {
  static constexpr std::string_view kFilling[] = {"load", "fill", "give", "get", "receive"};
  return std::find(std::begin(kFilling), std::end(kFilling), lemma) != std::end(kFilling);
}

std::optional<int> ordinal_word(std::string_view word) {
  static constexpr std::string_view kOrdinals[] = {"first", "second", "third", "fourth", "fifth"};
  for (int k = 0; k < 5; ++k) {
    if (word == kOrdinals[k]) return k + 1;
  }
  return std::nullopt;
}

std::optional<int> number_word(std::string_view word) {
  static const std::map<std::string, int, std::less<>> kNumbers = {
      {"zero", 0},     {"one", 1},      {"two", 2},        {"three", 3},     {"four", 4},
      {"five", 5},     {"six", 6},      {"seven", 7},      {"eight", 8},     {"nine", 9},
      {"ten", 10},     {"eleven", 11},  {"twelve", 12},    {"thirteen", 13}, {"fourteen", 14},
      {"fifteen", 15}, {"sixteen", 16}, {"seventeen", 17}, {"eighteen", 18}, {"nineteen", 19},
      {"twenty", 20}};
  if (auto it = kNumbers.find(word); it != kNumbers.end()) return it->second;
  if (!word.empty() && word.size() <= 3 &&
      std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::stoi(std::string(word));
  }
  return std::nullopt;
}

std::optional<Word> look_up(std::string_view word) {
  using Form = Word::Form;
  const auto make = [](std::string lemma, Form form) -> std::optional<Word> {
    const Entry& e = table().find(lemma)->second;
    return Word{e.word_class, e.action, e.machine, std::move(lemma), form};
  };
  if (known(word)) return make(std::string(word), Form::kBase);
  if (auto it = irregular().find(word); it != irregular().end() && known(it->second)) {
    const bool past = word != "goes" && word != "leaves" && word != "does";
    return make(it->second, past ? Form::kPast : Form::kThird);
  }
  const std::string w(word);
  const auto ends = [&](std::string_view s) {
    return w.size() > s.size() + 1 && w.compare(w.size() - s.size(), s.size(), s) == 0;
  };
  const auto stem = [&](std::size_t cut) { return w.substr(0, w.size() - cut); };
  // Candidate lemmas for each suffix, most likely first; "digging" -> "dig",
  // "placing" -> "place", "carried" -> "carry", "trucks" -> "truck".
  struct Candidate {
    std::string lemma;
    Form form;
  };
  std::vector<Candidate> candidates;
  if (ends("ing")) {
    const std::string s = stem(3);
    candidates.push_back({s, Form::kGerund});
    candidates.push_back({s + "e", Form::kGerund});
    if (s.size() > 2 && s[s.size() - 1] == s[s.size() - 2])
      candidates.push_back({s.substr(0, s.size() - 1), Form::kGerund});
  }
  if (ends("ied")) candidates.push_back({stem(3) + "y", Form::kPast});
  if (ends("ed")) {
    const std::string s = stem(2);
    candidates.push_back({s, Form::kPast});
    candidates.push_back({s + "e", Form::kPast});
    if (s.size() > 2 && s[s.size() - 1] == s[s.size() - 2])
      candidates.push_back({s.substr(0, s.size() - 1), Form::kPast});
  }
  if (ends("ies")) candidates.push_back({stem(3) + "y", Form::kThird});
  if (ends("es")) candidates.push_back({stem(2), Form::kThird});
  if (ends("s") && !ends("ss")) candidates.push_back({stem(1), Form::kThird});
  for (Candidate& c : candidates) {
    if (!known(c.lemma)) continue;
    std::optional<Word> out = make(std::move(c.lemma), c.form);
    // "-s" on a noun is a plural, on a verb the third person.
    const bool noun =
        out->word_class != WordClass::kVerb && out->word_class != WordClass::kLightVerb &&
        out->word_class != WordClass::kCausative && out->word_class != WordClass::kKeep &&
        out->word_class != WordClass::kAttitude && out->word_class != WordClass::kDistribute;
    if (out->form == Form::kThird && noun) out->form = Form::kPlural;
    // Only verbs and action nouns inflect as -ing/-ed ("loading", "loaded").
    // "carrier 3 is working today": work words inflect as well, and carry no work.
    if ((out->form == Form::kGerund || out->form == Form::kPast) && noun &&
        out->word_class != WordClass::kActionNoun && out->word_class != WordClass::kGenericWork) {
      continue;
    }
    return out;
  }
  return std::nullopt;
}

const std::vector<std::string>& lexicon_lemmas() {
  static const std::vector<std::string> kLemmas = [] {
    std::vector<std::string> out;
    for (const auto& [w, e] : table()) out.push_back(w);
    return out;
  }();
  return kLemmas;
}

}  // namespace tandem::planner::offline
