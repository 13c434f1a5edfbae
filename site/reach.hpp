#pragma once
// Where an excavator can work from: the places it digs, levels, gathers or releases on
// must lie within its working radius (`reach_m`) of where it stands. One definition
// for whoever asks (the verifier, a planner), from the site's data only: the point a
// place's record names for the role when it is a site-frame position, else the
// nearest point of the place's zone.

#include <optional>
#include <string>
#include <string_view>

#include "site/site.hpp"

namespace tandem::site {

/// The distance from `p` to the nearest point of `polygon`; 0 inside it.
[[nodiscard]] double distance_to_polygon(const std::vector<Point2>& polygon, Point2 p);

/// Why `excavator`, standing at `stand`, cannot perform `role` ("excavate", "level",
/// "gather", "release") on `target`: a sentence naming the distance and the reach.
/// nullopt when it can, or when the site states no reach for the machine.
[[nodiscard]] std::optional<std::string> out_of_reach(const Site& site, const Machine& excavator,
                                                      const Place& stand, const Place& target,
                                                      std::string_view role);

}  // namespace tandem::site
