#pragma once
// Reads an English instruction into clauses of recognised words (verbs, machines,
// places, counts). Internal to the offline planner.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "site/site.hpp"

namespace tandem::planner {

enum class Verb {
  kNone,
  kExcavate,
  kLoad,
  kTransport,
  kDump,
  kLevel,
  kGather,
  kMove,
  kReturn,
  kRepeat
};

/// One clause: what to do, who, where, how often.
struct Clause {
  std::vector<Verb> verbs;
  std::vector<std::string> trucks;  ///< site ids named ("each of the two" names all)
  bool excavator = false;
  std::vector<std::string> places;  ///< site place names, in order
  bool initial_pose = false;        ///< "the initial pose"
  bool truck_bed = false;           ///< "its bed", "the bed"
  bool truck_unspecified = false;   ///< "the truck" where the site has several
  std::optional<int> count;         ///< once, twice, three times, N excavations
  bool count_of_loads = false;      ///< the count follows a dig or load verb: "excavate twice"
  std::optional<int> total;         ///< "a total of N times"
  std::optional<int> per_trip;      ///< "twice per trip", "N loads per trip"
  std::optional<int> trips;         ///< "in one trip", "for six trips"
  std::optional<int> buckets;       ///< "with two buckets of soil"
  std::string text;
};

struct ReadResult {
  std::vector<Clause> clauses;
  std::vector<std::string> unknown_words;  ///< words no rule could place
};

[[nodiscard]] ReadResult read_instruction(std::string_view instruction, const site::Site& site);

}  // namespace tandem::planner
