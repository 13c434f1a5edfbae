#pragma once
// Events: what each clause asks for, with its references resolved (pronouns, "there",
// "its parking"), in the order the work is to happen, repetitions expanded. Internal to
// the offline planner: the interpreter turns events into a task.

#include <optional>
#include <string>
#include <vector>

#include "planner/offline/reading.hpp"

namespace tandem::planner::offline {

struct Event {
  enum class Kind {
    kDig,     ///< soil dug (dest: place or trucks; none: not said yet)
    kPut,     ///< soil released onto a place or into trucks
    kCarry,   ///< soil taken by truck to a place
    kMove,    ///< machines driven to a place
    kDump,    ///< trucks dump
    kLevel,   ///< level a place, or a truck's bed
    kGather,  ///< gather at a place
    kPose,    ///< the excavator to its initial pose
    kStay,    ///< machines stay where they are (or at a place)
    kForbid,  ///< a negated event: `forbidden` says which
  };
  Kind kind = Kind::kPose;
  std::vector<std::string> machines;  ///< trucks (or the machine that moves)
  bool distributive = false;          ///< counts apply to each of `machines`
  bool trucks_named = false;          ///< `machines` were written, not taken from context
  bool into_trucks = false;           ///< kDig/kPut: the soil goes into `machines`
  std::string source;                 ///< where soil is dug; empty: where the excavator works
  std::string dest;                   ///< a place; empty: not said
  bool bed = false;                   ///< kLevel: the bed of machines.front()
  bool back = false;                  ///< kMove: back to where it came from
  std::optional<int> loads;           ///< bucket loads
  std::optional<int> trips;
  std::optional<int> per_trip;
  /// kPut, kDig counted in times: "two buckets three times" is loads 6, times 3
  std::optional<int> times;
  bool loads_each = false;     ///< "one bucket each": per truck (or per trip, see trips_each)
  bool per_trip_each = false;  ///< "trips of one bucket each": the count is per trip
  bool trips_each = false;     ///< "three trips each": per truck
  bool anaphoric = false;      ///< "both buckets": the loads dug before
  bool part = false;           ///< "two of them": a part of the soil spoken of
  bool rest = false;           ///< "the rest": all that is left of the soil dug before
  /// kCarry: soil counted on its own ("one in the truck and one on the dumping site"),
  /// never the load of a truck already being loaded
  bool own_soil = false;
  /// "load them into the truck", "that bucket": the soil spoken of, wherever it was put
  bool soil_again = false;
  std::optional<Kind> forbidden;
  /// kForbid of a dig with a bound: at most this many buckets ("not more than once")
  std::optional<int> at_most;
  /// A forbid "anywhere else": the places it does not forbid (the ones the instruction
  /// names for the work); empty: `dest` (or everywhere) is forbidden.
  std::vector<std::string> except;
  std::string text;  ///< the clause, for messages
};

struct EventList {
  std::vector<Event> events;
  std::vector<std::string> notes;
  std::string error;
};

/// The clauses as events: references resolved, clauses put in the order of the work
/// ("before X, Y" does Y first), repetitions ("repeat this twice more", "do the same
/// for dump truck 2") expanded.
[[nodiscard]] EventList to_events(const Reading& reading, const site::Site& site);

}  // namespace tandem::planner::offline
