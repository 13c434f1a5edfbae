#include "planner/offline/instruction_reader.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace tandem::planner {
namespace {

using Words = std::vector<std::string>;

Words split_words(std::string_view text) {
  Words out;
  std::string w;
  const auto flush = [&] {
    if (!w.empty()) out.push_back(w);
    w.clear();
  };
  for (char raw : text) {
    const auto c = static_cast<unsigned char>(raw);
    if (std::isalnum(c)) {
      w += static_cast<char>(std::tolower(c));
    } else {
      flush();
      if (c == '.' || c == ',' || c == ';' || c == '!' || c == '?' || c == ':') out.push_back(".");
    }
  }
  flush();
  return out;
}

const std::map<std::string, Verb>& verbs() {
  static const std::map<std::string, Verb> kVerbs = {
      {"excavate", Verb::kExcavate},
      {"excavates", Verb::kExcavate},
      {"excavation", Verb::kExcavate},
      {"excavations", Verb::kExcavate},
      {"excavating", Verb::kExcavate},
      {"dig", Verb::kExcavate},
      {"digs", Verb::kExcavate},
      {"digging", Verb::kExcavate},
      {"load", Verb::kLoad},
      {"loads", Verb::kLoad},
      {"put", Verb::kLoad},
      {"drop", Verb::kLoad},
      {"deposit", Verb::kLoad},
      {"loading", Verb::kLoad},
      {"release", Verb::kLoad},
      {"releases", Verb::kLoad},
      {"releasing", Verb::kLoad},
      {"place", Verb::kLoad},
      {"placing", Verb::kLoad},
      {"fill", Verb::kLoad},
      {"fills", Verb::kLoad},
      {"pile", Verb::kLoad},
      {"stockpile", Verb::kLoad},
      {"transport", Verb::kTransport},
      {"transports", Verb::kTransport},
      {"haul", Verb::kTransport},
      {"hauls", Verb::kTransport},
      {"carry", Verb::kTransport},
      {"carries", Verb::kTransport},
      {"deliver", Verb::kTransport},
      {"delivers", Verb::kTransport},
      {"transporting", Verb::kTransport},
      {"hauling", Verb::kTransport},
      {"carrying", Verb::kTransport},
      {"dump", Verb::kDump},
      {"dumps", Verb::kDump},
      {"dumping", Verb::kDump},
      {"unload", Verb::kDump},
      {"unloads", Verb::kDump},
      {"unloading", Verb::kDump},
      {"tip", Verb::kDump},
      {"tips", Verb::kDump},
      {"empty", Verb::kDump},
      {"empties", Verb::kDump},
      {"discharge", Verb::kDump},
      {"level", Verb::kLevel},
      {"levels", Verb::kLevel},
      {"flatten", Verb::kLevel},
      {"flattens", Verb::kLevel},
      {"smooth", Verb::kLevel},
      {"grade", Verb::kLevel},
      {"leveling", Verb::kLevel},
      {"gather", Verb::kGather},
      {"gathers", Verb::kGather},
      {"collect", Verb::kGather},
      {"collects", Verb::kGather},
      {"move", Verb::kMove},
      {"moves", Verb::kMove},
      {"go", Verb::kMove},
      {"goes", Verb::kMove},
      {"drive", Verb::kMove},
      {"drives", Verb::kMove},
      {"send", Verb::kMove},
      {"sends", Verb::kMove},
      {"take", Verb::kMove},
      {"takes", Verb::kMove},
      {"travel", Verb::kMove},
      {"travels", Verb::kMove},
      {"head", Verb::kMove},
      {"heads", Verb::kMove},
      {"park", Verb::kMove},
      {"parks", Verb::kMove},
      {"bring", Verb::kMove},
      {"brings", Verb::kMove},
      {"return", Verb::kReturn},
      {"returns", Verb::kReturn},
      {"repeat", Verb::kRepeat},
      {"repeats", Verb::kRepeat},
  };
  return kVerbs;
}

const std::set<std::string>& fillers() {
  static const std::set<std::string> kFillers = {
      "the",        "a",       "an",        "of",         "to",          "it",
      "its",        "them",    "their",     "soil",       "dirt",        "earth",
      "with",       "using",   "use",       "by",         "at",          "on",
      "onto",       "into",    "in",        "from",       "same",        "pair",
      "sequence",   "current", "location",  "perform",    "action",      "actions",
      "is",         "be",      "for",       "this",       "that",        "up",
      "and",        "then",    "afterward", "afterwards", "after",       "next",
      "finally",    "trip",    "trips",     "machine",    "please",      "cycle",
      "cycles",     "total",   "times",     "time",       "per",         "each",
      "both",       "all",     "once",      "twice",      "thrice",      "there",
      "site",       "ground",  "area",      "bucket",     "buckets",     "bucketful",
      "bucketfuls", "here",    "only",      "again",      "everything",  "whole",
      "full",       "so",      "turn",      "turns",      "alternately", "alternating",
      "alternate",  "taking",  "out",       "away",       "over",        "back",
      "way",        "have",    "let"};
  return kFillers;
}

std::optional<int> number(const std::string& w) {
  static const std::map<std::string, int> kNumbers = {
      {"one", 1}, {"two", 2},   {"three", 3}, {"four", 4}, {"five", 5},
      {"six", 6}, {"seven", 7}, {"eight", 8}, {"nine", 9}, {"ten", 10}};
  if (auto it = kNumbers.find(w); it != kNumbers.end()) return it->second;
  if (!w.empty() && w.size() < 4 && std::all_of(w.begin(), w.end(), ::isdigit)) return std::stoi(w);
  return std::nullopt;
}

// Multi-word phrases for places (names and synonyms) and machines, longest first.
struct Phrase {
  Words words;
  enum class Kind { kPlace, kExcavator, kTruck, kInitialPose, kBed } kind;
  std::string id;
};

std::vector<Phrase> phrases(const site::Site& site) {
  std::vector<Phrase> out;
  for (const site::Place& p : site.places) {
    out.push_back({split_words(p.name), Phrase::Kind::kPlace, p.name});
    for (const std::string& s : p.synonyms)
      out.push_back({split_words(s), Phrase::Kind::kPlace, p.name});
  }
  for (const char* w : {"dump truck", "dump trucks", "dumptruck", "truck", "trucks", "carrier",
                        "carriers", "crawler carrier"}) {
    out.push_back({split_words(w), Phrase::Kind::kTruck, ""});
  }
  for (const char* w : {"excavator", "backhoe"})
    out.push_back({split_words(w), Phrase::Kind::kExcavator, ""});
  for (const char* w : {"initial pose", "initial position", "home position", "initial posture"}) {
    out.push_back({split_words(w), Phrase::Kind::kInitialPose, ""});
  }
  for (const char* w : {"bed", "vessel"}) out.push_back({split_words(w), Phrase::Kind::kBed, ""});
  std::stable_sort(out.begin(), out.end(), [](const Phrase& a, const Phrase& b) {
    return a.words.size() > b.words.size();
  });
  return out;
}

}  // namespace

ReadResult read_instruction(std::string_view instruction, const site::Site& site) {
  const Words words = split_words(instruction);
  const std::vector<Phrase> known = phrases(site);
  const std::vector<const site::Machine*> trucks =
      site.machines_of_type(site::MachineType::kDumpTruck);
  ReadResult result;
  Clause clause;
  const auto close = [&] {
    if (!clause.verbs.empty() || !clause.places.empty() || clause.count || clause.total ||
        clause.per_trip || !clause.trucks.empty() || clause.initial_pose) {
      result.clauses.push_back(clause);
    }
    clause = Clause{};
  };
  // A count right after "excavate"/"load" (and their objects) counts loads, not trips.
  const auto set_count = [&](int n) {
    clause.count = n;
    clause.count_of_loads = !clause.verbs.empty() && (clause.verbs.back() == Verb::kExcavate ||
                                                      clause.verbs.back() == Verb::kLoad);
  };
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    const auto next = [&](std::size_t k) { return i + k < words.size() ? words[i + k] : ""; };
    // Clause boundaries: punctuation and sequencing words.
    if (w == "." || w == "then" || w == "afterward" || w == "afterwards" || w == "next" ||
        w == "finally" || (w == "after" && next(1) == "that")) {
      if (w == "after") ++i;
      close();
      continue;
    }
    // "and" joins verbs inside one clause ("excavate once and transport it", "the
    // excavation and dumping sequence"); commas and sequencing words separate clauses.
    // Counts.
    if (w == "once" || w == "twice" || w == "thrice") {
      const int n = w == "once" ? 1 : w == "twice" ? 2 : 3;
      if (next(1) == "per" && next(2) == "trip") {
        clause.per_trip = n;
        i += 2;
      } else {
        set_count(n);
      }
      continue;
    }
    // "three times in total": the count is the total.
    if (w == "total" && i > 0 && words[i - 1] == "in" && clause.count && !clause.total)
      clause.total = clause.count;
    if (auto n = number(w)) {
      if (i > 1 && words[i - 1] == "of" && words[i - 2] == "total") {  // "a total of four"
        clause.total = *n;
        clause.count = *n;
        if (next(1) == "times") ++i;
        continue;
      }
      if (next(1) == "times" || next(1) == "time") {
        set_count(*n);
        ++i;
        continue;
      }
      const bool bucket_word = next(1) == "bucket" || next(1) == "buckets" ||
                               next(1) == "bucketful" || next(1) == "bucketfuls";
      if ((next(1) == "loads" || next(1) == "load" || bucket_word) && next(2) == "per" &&
          next(3) == "trip") {
        clause.per_trip = *n;
        i += 3;
        continue;
      }
      if (bucket_word) {
        clause.buckets = *n;
        ++i;
        continue;
      }
      if (next(1) == "trip" || next(1) == "trips") {
        clause.trips = *n;
        ++i;
        continue;
      }
      // "three excavation actions", "two dump trucks", "truck 2"
      const std::string& after = next(1);
      if (verbs().count(after)) {
        clause.count = *n;
        continue;
      }
      if (after == "dump" || after == "trucks" || after == "truck" || after == "carriers") {
        if (*n == static_cast<int>(trucks.size())) {
          for (const site::Machine* t : trucks) clause.trucks.push_back(t->id);
        }
        continue;
      }
      if (i > 0 && !clause.trucks.empty() &&
          (words[i - 1] == "truck" || words[i - 1] == "carrier") && *n >= 1 &&
          *n <= static_cast<int>(trucks.size())) {
        clause.trucks.back() = trucks[static_cast<std::size_t>(*n - 1)]->id;
        continue;
      }
    }
    // Phrases: places, machines, the initial pose, the bed.
    bool matched = false;
    for (const Phrase& p : known) {
      if (p.words.empty() || i + p.words.size() > words.size() ||
          !std::equal(p.words.begin(), p.words.end(),
                      words.begin() + static_cast<std::ptrdiff_t>(i))) {
        continue;
      }
      switch (p.kind) {
        case Phrase::Kind::kPlace:
          clause.places.push_back(p.id);
          break;
        case Phrase::Kind::kExcavator:
          clause.excavator = true;
          break;
        case Phrase::Kind::kInitialPose:
          clause.initial_pose = true;
          break;
        case Phrase::Kind::kBed:
          clause.truck_bed = true;
          break;
        case Phrase::Kind::kTruck: {
          const bool every = (i > 0 && (words[i - 1] == "each" || words[i - 1] == "both" ||
                                        words[i - 1] == "all" || words[i - 1] == "two")) ||
                             (i > 1 && words[i - 2] == "each");
          const bool second = i > 0 && (words[i - 1] == "second" || words[i - 1] == "other");
          const bool first = i > 0 && words[i - 1] == "first";
          if (every) {
            clause.trucks.clear();
            for (const site::Machine* t : trucks) clause.trucks.push_back(t->id);
          } else if (trucks.size() == 1 || first || second) {
            const std::size_t k = second && trucks.size() > 1 ? 1 : 0;
            if (!trucks.empty() && std::find(clause.trucks.begin(), clause.trucks.end(),
                                             trucks[k]->id) == clause.trucks.end()) {
              clause.trucks.push_back(trucks[k]->id);
            }
          } else if (number(next(p.words.size()))) {
            // "truck 2": a placeholder the number rule on the next word replaces.
            clause.trucks.push_back(trucks.front()->id);
          } else {
            clause.truck_unspecified = true;
          }
          break;
        }
      }
      i += p.words.size() - 1;
      matched = true;
      break;
    }
    if (matched) continue;
    // "tip the load", "its load": after a determiner, "load" is what the truck carries.
    if ((w == "load" || w == "loads") && i > 0 &&
        (words[i - 1] == "the" || words[i - 1] == "its" || words[i - 1] == "a" ||
         words[i - 1] == "their" || words[i - 1] == "each")) {
      continue;
    }
    if (auto v = verbs().find(w); v != verbs().end()) {
      // "the loading point" is a place (matched above); "load" here is the verb.
      if (std::find(clause.verbs.begin(), clause.verbs.end(), v->second) == clause.verbs.end()) {
        clause.verbs.push_back(v->second);
      }
      continue;
    }
    if (fillers().count(w) || w == "first" || w == "second" || w == "other") continue;
    if (number(w)) continue;
    result.unknown_words.push_back(w);
  }
  close();
  return result;
}

}  // namespace tandem::planner
