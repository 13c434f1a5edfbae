#pragma once
// The interpreter of events into a task, internal to the offline planner: its state
// (where each machine stands, the hauls described and not yet written, the trucks sent
// off) and its steps. interpreter.cpp reads each event; hauls.cpp writes the hauls as
// loads and trips.

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planner/offline/events.hpp"
#include "planner/offline/interpreter.hpp"
#include "site/site.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;
using Step = TaskStep::Kind;
using site::PlaceKind;

// A truck's work being described: loads, and whether and where it carries them. The
// events of several clauses ("dig twice", "load the truck", "haul it in two trips")
// describe one haul until other work begins.
struct Haul {
  std::vector<std::string> trucks;
  bool distributive = false;
  std::optional<int> loads;
  bool loads_each = false;
  std::optional<int> trips;
  bool trips_each = false;
  std::optional<int> per_trip;
  std::string source;
  bool carry = false;
  std::string dest;
  bool dump = true;
  bool dump_said = false;  ///< a dump clause of its own asked for this haul's dump
  bool level_bed = false;
  std::string text;
};

class Interpreter {
 public:
  explicit Interpreter(const site::Site& site) : site_(site) {
    for (const site::Machine& m : site.machines) place_[m.id] = m.initial_place;
  }

  Interpretation run(const Reading& reading);

 private:
  [[nodiscard]] bool ok() const { return out_.error.empty(); }
  void fail(const std::string& message);
  void note(const std::string& n) {  // once: a repeated clause says the same of each time
    if (std::find(out_.notes.begin(), out_.notes.end(), n) == out_.notes.end())
      out_.notes.push_back(n);
  }

  void add(Step kind, std::string machine = "", std::string place = "", int count = 1,
           std::string source = "");

  std::string of_kind(PlaceKind kind);

  std::string excavator();

  bool forbidden(Kind kind, const std::string& machine, const std::string& place = "",
                 bool back = false) const;

  // A dig source that is an excavation point is where the excavator stands to dig.
  std::string dig_source(const std::string& source);

  void move_excavator(const std::string& to);

  // --- events ---
  void event(const Event& e);

  struct PendingDig {
    int loads = 1;
    std::string source;
    std::string text;
    int dug = 0;           ///< when puts took shares of it: how many were dug
    std::string put_text;  ///< the last put that took a share
  };

  void dig(const Event& e);

  void release_at(const std::string& place, int loads, const std::string& source,
                  const std::string& text);

  void put(const Event& e);

  int pending_loads() const { return pending_ ? pending_->loads : 0; }

  /// A new haul from the event (nullptr, and a failure, when it cannot be one).
  Haul* open_haul(const Event& e, const std::string& source);
  /// Refuses a put of fewer buckets than were dug before it (true when it did).
  // "dig two buckets, one onto the temporary area and one into the truck": a put of
  // fewer than were dug takes that many; the rest stays dug for the puts after it (and
  // is refused if nothing puts it anywhere: see flush).
  [[nodiscard]] static std::optional<PendingDig> rest_after(const Event& e, const PendingDig& dug);

  // The last haul of exactly these trucks, or of any of them if `any`.
  Haul* last_haul_for(const std::vector<std::string>& trucks, bool any = false);
  // The same, while its trucks are still being loaded (no carry described yet).
  Haul* open_haul_for(const std::vector<std::string>& trucks, bool any = false);
  /// The open haul of `truck` alone: a haul of several trucks, each loaded alike, is
  /// split into one per truck when only some of them go on ("load both trucks, then
  /// send truck 1 to the dumping site"); nullptr (and a failure) when the load is shared.
  Haul* own_haul(Haul* h, const std::string& truck, const std::string& text);
  /// The place soil spoken of again ("that bucket", "the two buckets") lies, when it was
  /// put on the ground and nothing was dug since; empty otherwise.
  std::string anaphoric_source(const Event& e);

  void carry(const Event& e);

  // A loaded truck sent to a place that takes soil from trucks (a dumping site) dumps
  // there, unless the instruction forbids it.
  bool dumps_at(const std::string& place, const std::vector<std::string>& trucks);

  void move(const Event& e);

  // Whether an event carries a count of loads or trips (more than one trip).
  static bool counted(const Event& e);

  void dump(const Event& e);

  void level(const Event& e);

  // --- hauls ---
  void flush();

  void flush_haul();

  // The truck of `trucks` whose payload takes the fewest buckets, or null when none
  // states one.
  const site::Machine* smallest_bed(const std::vector<std::string>& trucks) const;

  // Loads per trip for `loads` buckets in `trips` trips of at most `per_trip`, each
  // within the payload of `truck` (the haul's smallest bed, when known).
  std::vector<int> trip_sizes(std::optional<int> loads, std::optional<int> trips,
                              std::optional<int> per_trip, bool carry, const std::string& text,
                              const site::Machine* truck);

  void expand(const Haul& h);

  void check_forbidden();

  static bool contains(const std::vector<std::string>& v, const std::string& s);

  const site::Site& site_;
  Interpretation out_;
  std::vector<Event> forbids_;
  std::vector<Haul> hauls_;  // described, not yet written as steps
  std::optional<PendingDig> pending_;
  /// Where soil was last released on the ground, and how much: "put it at the temporary
  /// site, then load that bucket into the truck" digs it back from there.
  std::string last_release_;
  std::string even_trips_;  ///< "equal", "evenly": trips must carry alike
  int last_release_loads_ = 0;
  // Trucks sent to the loading site, not yet loaded, with the number of hauls described
  // before them.
  std::vector<std::pair<std::string, std::size_t>> approach_;
  std::map<std::string, std::string> dests_;
  std::map<std::string, std::string> place_;
  std::map<std::string, std::string> previous_;
  std::set<std::string> emptied_;  // trucks that dumped and were not loaded since
};

}  // namespace tandem::planner::offline::detail
