#include "site/reach.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tandem::site {

double distance_to_polygon(const std::vector<Point2>& polygon, Point2 p) {
  if (polygon.empty()) return INFINITY;
  if (point_in_polygon(polygon, p)) return 0;
  double best = INFINITY;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point2& a = polygon[j];
    const Point2& b = polygon[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double t =
        len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy)));
  }
  return best;
}

std::optional<std::string> out_of_reach(const Site& site, const Machine& excavator,
                                        const Place& stand, const Place& target,
                                        std::string_view role) {
  if (!excavator.reach_m) return std::nullopt;
  const Point2 from{stand.pose.x, stand.pose.y};
  double distance = 0;
  std::string what;
  const std::string record = target.record_for(role, stand.name);
  const Record* r = record.empty() ? nullptr : site.find_record(excavator.model_name, record);
  if (const auto* at = r ? std::get_if<PositionWithAngle>(&r->value) : nullptr) {
    distance = std::hypot(at->x - from.x, at->y - from.y);
    what = "the point of " + record;
  } else {
    distance = distance_to_polygon(target.zone, from);
    what = "the nearest point of its zone";
  }
  if (distance <= *excavator.reach_m) return std::nullopt;
  char buf[160];
  std::snprintf(buf, sizeof buf, " is %.1f m from %s, beyond its reach of %.1f m", distance,
                stand.name.c_str(), *excavator.reach_m);
  return excavator.id + " cannot " + std::string(role) + " at " + target.name + " from " +
         stand.name + ": " + what + buf;
}

}  // namespace tandem::site
