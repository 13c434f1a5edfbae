#pragma once
// The builder of events from clauses, internal to the offline planner: its state (the
// machines spoken of last, the sentence and group being read, the work repeated last)
// and its steps. events.cpp resolves clauses and counts; repetition.cpp copies work
// ("repeat this", "N more times", "do the same for").

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/offline/events.hpp"
#include "site/site.hpp"

namespace tandem::planner::offline::detail {

inline bool predicate(const Clause& c) { return c.action || c.light_verb; }

/// Counts with nothing else: "one bucket at a time", "three times".
inline bool only_counts(const Clause& c) {
  return !predicate(c) && c.machines.empty() && c.places.empty() && !c.counts.empty() && !c.back &&
         !c.initial_pose;
}

class EventBuilder {
  using Kind = Event::Kind;
  using MachineType = site::MachineType;
  using PlaceKind = site::PlaceKind;

 public:
  explicit EventBuilder(const site::Site& site);

  EventList build(std::vector<Clause> clauses);

 private:
  void fail(const std::string& message);

  // The machines a clause names (pronouns resolved to those spoken of last).
  std::vector<std::string> named(const Clause& c, bool* distributive, bool* written);

  std::vector<std::string> last_of_type(MachineType type) const;

  std::vector<std::string> only_trucks(const std::vector<std::string>& ids) const;

  // The trucks the work of a clause is for: those it names, the ones the sentence
  // uses, those spoken of last, or the site's only truck.
  std::vector<std::string> trucks_for(const std::vector<std::string>& named_trucks);

  // A place the clause names with one of `preps`, resolved ("there", "its parking").
  std::string place(const Clause& c, std::initializer_list<Prep> preps,
                    const std::vector<std::string>& machines, bool* here = nullptr);

  std::string own_place(PlaceKind kind, const std::vector<std::string>& machines,
                        const std::string& words);

  // "where it started": the place the one machine spoken of started at.
  std::string start_place(const std::vector<std::string>& machines, const std::string& words);

  void remember(const std::vector<std::string>& ids);

  void emit(Event e);

  // --- counts ---
  void apply_counts(Event& e, const std::vector<Count>& counts, Kind kind);

  // --- repetition ---
  // Whether the clause repeats work ("repeat this", "do it again", "again", "three
  // times" alone); if so, the events are copied.
  bool repeat_by_counts(const Clause& c);
  bool more_of_the_same(const Clause& c);

  // "load the truck twice and dump it each time": the events from the counted loading
  // to the clause's own (from `first` on), once for each time it was counted.
  void each_time(const Clause& c, std::size_t first);

  // How many more times: "N more", "again", "once more" add N; "N times" in all ("repeat
  // once" after the work is once more).
  int additional(const Clause& c, bool has_work_before);

  void repeat(const Clause& c, std::size_t begin, std::size_t end, int times,
              const std::vector<std::string>& substitute);

  // The work "repeat this" and "again" repeat: what was repeated last if nothing came
  // since, else everything before.
  [[nodiscard]] std::pair<std::size_t, std::size_t> repeated_unit() const;
  bool per_trip_of_last_haul(const Clause& c, const std::vector<std::string>& ids);
  bool same_elsewhere(const Clause& c, const std::vector<std::string>& ids);
  [[nodiscard]] std::string own_place_of(const std::string& machine, const std::string& instead_of,
                                         const std::string& place) const;
  [[nodiscard]] std::optional<std::pair<std::size_t, std::size_t>> named_unit(
      const Clause& c) const;

  // --- clauses ---
  void clause(const Clause& c, const Clause* before);

  static bool has_unit(const Clause& c, Unit u);

  /// "all of them going into the truck", "they go into the truck": the soil just dug
  /// (not a machine) goes into a truck.
  [[nodiscard]] bool soil_into_truck(const Clause& c) const;
  [[nodiscard]] bool counts_soil_dug(const Clause& c) const;

  void verbless(const Clause& c, const std::vector<std::string>& ids, const Clause* before);

  void attach_trailing(std::vector<Clause>& clauses, std::size_t k);
  void join_verbless_parts(std::vector<Clause>& clauses, std::size_t k);

  void negated(const Clause& c, Action action, const std::vector<std::string>& ids);

  void forbid_all(Event e);

  void dig(const Clause& c, const std::vector<std::string>& ids);

  void put(const Clause& c, const std::vector<std::string>& ids, bool machines_written);

  void carry(const Clause& c, const std::vector<std::string>& ids, bool distributive);

  // move, bring, take, send: a machine, or soil ("move them to the temporary site",
  // "take soil from the temporary site").
  void convey(const Clause& c, const std::vector<std::string>& ids, bool distributive,
              bool written);

  void move(const Clause& c, const std::vector<std::string>& ids, bool back);

  /// Whether a truck's path ends at `place`, and whether the excavator releases there.
  [[nodiscard]] bool trucks_drive_to(const std::string& place) const;
  [[nodiscard]] bool excavator_releases_at(const std::string& place) const;
  void dump(const Clause& c, const std::vector<std::string>& ids, bool distributive);

  // Work no count changes (leveling a place, gathering, staying): a count other than
  // "once" says something the plan would not do, so it is refused rather than dropped.
  bool counts_nothing(const Clause& c, const char* what);

  void level(const Clause& c, const std::vector<std::string>& ids);

  void pose();

  void stay(const Clause& c, const std::vector<std::string>& ids);

  void repeat_clause(const Clause& c, const std::vector<std::string>& ids, bool written);

  // "two trips: the first with three buckets, the second with one": the counted haul
  // split into single trips, each given its count; finish_trips checks every trip was.
  void trip_of(const Clause& c);
  void finish_trips();

  /// The buckets the events in [begin, end) dig or place (else carry): what one
  /// repetition of them delivers.
  [[nodiscard]] int buckets_of(std::size_t begin, std::size_t end) const;
  /// The trips the events in [begin, end) make; 0 when they do not tell.
  [[nodiscard]] int trips_of(std::size_t begin, std::size_t end) const;

  const site::Site& site_;
  std::vector<std::string> trucks_;
  std::string excavator_;
  std::vector<std::string> last_;         // the machines spoken of last
  std::vector<std::string> instruments_;  // "using both trucks": this sentence's trucks
  int sentence_ = -1;
  int group_ = -1;
  std::size_t sentence_begin_ = 0;
  std::size_t previous_sentence_begin_ = 0;
  std::size_t group_begin_ = 0;
  std::pair<std::size_t, std::size_t> last_unit_{0, 0};  // the work repeated last
  std::size_t after_repeat_ = 0;  // the event count right after that repetition
  const Clause* next_ = nullptr;  // the clause after the one being read
  bool purpose_dump_ = false;     // "send it to dump": the dump that follows is there
  // "first truck 1, then truck 2": the machines named in order, for the event before
  std::vector<std::string> order_named_;
  std::size_t order_event_ = 0;
  std::string last_destination_;  // where the last machine was sent
  Clause verb_clause_;            // the last clause read that had a verb of its own
  // trips told one by one: (event, told) per trip, the total the haul counted, its text
  std::vector<std::pair<std::size_t, bool>> split_;
  std::optional<int> split_total_;
  bool split_open_ = false;  // trips told with no count of them before: one more per ordinal
  std::string split_text_;
  EventList out_;
};

}  // namespace tandem::planner::offline::detail
