#pragma once
// The report's charts, as inline SVG: a Gantt timeline of each machine's actions with
// the intervals it waited labelled by the flags that released it, a flag timeline, and
// the soil in each place over time. Collisions and broken safety rules are marked on
// the time axis of each.

#include <map>
#include <string>
#include <vector>

#include "rehearsal/rehearsal.hpp"
#include "site/site.hpp"

namespace tandem::render {

/// An interval in which a machine ran no command, between two of its actions (or
/// before its first), and what ended it.
struct Wait {
  std::string machine;
  double start = 0, end = 0;
  /// The flags its tree reads, written by another, that changed last before its next
  /// action started, as "SENSING_LOADED_FLG = true"; empty when none changed then.
  std::vector<std::string> released_by;
};

/// Every wait of at least `shortest_s`. `trees` maps a machine to its tree's XML: a
/// flag counts as read by the machine when its name appears in its tree.
[[nodiscard]] std::vector<Wait> waits_of(const rehearsal::RehearsalResult& r,
                                         const std::map<std::string, std::string>& trees,
                                         double shortest_s = 0.5);

[[nodiscard]] std::string gantt_svg(const rehearsal::RehearsalResult& r,
                                    const std::vector<Wait>& waits);
[[nodiscard]] std::string flags_svg(const rehearsal::RehearsalResult& r);
/// A verifier's counter-example, its steps in order down a small timeline.
[[nodiscard]] std::string counter_example_svg(const std::vector<std::string>& steps);

/// Soil above the datum in each place's zone of `site`, at each time the ground changed.
struct SoilSeries {
  std::vector<double> times;
  std::map<std::string, std::vector<double>> m3;  ///< per place
};
[[nodiscard]] SoilSeries soil_series(const rehearsal::Replay& replay, const site::Site& site);
[[nodiscard]] std::string soil_svg(const SoilSeries& series, double end_time);

}  // namespace tandem::render
