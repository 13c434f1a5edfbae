// Trips told one by one: "two trips to the dumping site: the first with three buckets,
// the second with one". The counted haul is split into single trips, each given the
// buckets its ordinal says; every trip must be given its count.

#include <algorithm>
#include <string>

#include "planner/offline/event_builder.hpp"

namespace tandem::planner::offline::detail {

using Kind = Event::Kind;

void EventBuilder::trip_of(const Clause& c) {
  const int k = *c.trip_ordinal;
  const std::string nth = "trip " + std::to_string(k + 1);
  const bool one_count = c.counts.size() == 1 && !c.counts[0].more && !c.counts[0].total &&
                         (c.counts[0].unit == Unit::kBuckets || c.counts[0].unit == Unit::kNone);
  const bool other_work = c.action && *c.action != Action::kCarry && *c.action != Action::kConvey;
  if (!one_count || other_work || !c.places.empty() || c.negated) {
    fail("'" + c.text + "': " + nth + " with how many buckets? say only its count");
    return;
  }
  if (split_.empty()) {
    auto it = std::find_if(out_.events.rbegin(), out_.events.rend(), [](const Event& e) {
      return e.kind == Kind::kCarry && e.trips && *e.trips > 1;
    });
    if (it == out_.events.rend()) {
      // "haul four buckets; the first trip takes three, the second one": the trips are
      // as many as are told, one after the other
      it = std::find_if(out_.events.rbegin(), out_.events.rend(),
                        [](const Event& e) { return e.kind == Kind::kCarry; });
      if (it == out_.events.rend() || k != 0 || it->trips || !it->loads) {
        fail("'" + c.text + "': " + nth + " of which trips? count the trips before it");
        return;
      }
      split_open_ = true;
      it->trips = 1;
    }
    if (it->per_trip || it->distributive || it->machines.size() > 1 || it->anaphoric) {
      fail("'" + c.text + "': '" + it->text + "' already says what each trip takes");
      return;
    }
    const auto at =
        static_cast<std::ptrdiff_t>(out_.events.size()) - 1 - (it - out_.events.rbegin());
    Event trip = *it;
    const int trips = *trip.trips;
    split_total_ = trip.loads;
    split_text_ = trip.text;
    trip.trips = 1;
    trip.loads.reset();
    trip.times.reset();
    out_.events.erase(out_.events.begin() + at);
    out_.events.insert(out_.events.begin() + at, static_cast<std::size_t>(trips), trip);
    for (int n = 0; n < trips; ++n) split_.push_back({static_cast<std::size_t>(at + n), false});
  }
  if (split_open_ && k == static_cast<int>(split_.size())) {
    // the next trip told: one more, after the last
    Event trip = out_.events[split_.back().first];
    trip.loads.reset();
    const std::size_t at = split_.back().first + 1;
    out_.events.insert(out_.events.begin() + static_cast<std::ptrdiff_t>(at), trip);
    split_.push_back({at, false});
  }
  if (k >= static_cast<int>(split_.size())) {
    fail("'" + c.text + "': '" + split_text_ + "' counts " + std::to_string(split_.size()) +
         " trips");
    return;
  }
  auto& [index, told] = split_[static_cast<std::size_t>(k)];
  if (told) {
    fail("'" + c.text + "': " + nth + " is told twice");
    return;
  }
  out_.events[index].loads = c.counts[0].n;
  told = true;
}

void EventBuilder::finish_trips() {
  if (split_.empty()) return;
  int sum = 0;
  for (std::size_t k = 0; k < split_.size(); ++k) {
    if (!split_[k].second) {
      fail("'" + split_text_ + "': trip " + std::to_string(k + 1) +
           " with how many buckets? say it for every trip");
      break;
    }
    sum += out_.events[split_[k].first].loads.value_or(1);
  }
  if (out_.error.empty() && split_total_ && sum != *split_total_) {
    fail("'" + split_text_ + "': its trips carry " + std::to_string(sum) + " buckets, not " +
         std::to_string(*split_total_));
  }
  split_.clear();
  split_total_.reset();
  split_open_ = false;
}

}  // namespace tandem::planner::offline::detail
