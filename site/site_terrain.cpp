// The `terrain` member of a site file: the ground the twin simulates.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "site/site_sections.hpp"

namespace tandem::site {

using nlohmann::json;

namespace {

// A site of 100 m x 100 m at 5 cm is 4 M cells; beyond 25 M a typo is likelier than a site.
constexpr double kMaxCells = 25e6;

void read_piles(common::JsonReader& in, const json& terrain, const std::string& here, Site& site,
                SitePointers& where) {
  const json* piles = in.array(terrain, here, "piles", false);
  if (piles == nullptr) return;
  const std::string base = common::pointer_append(here, "piles");
  for (std::size_t i = 0; i < piles->size(); ++i) {
    const std::string at = common::pointer_append(base, i);
    const json& o = (*piles)[i];
    if (!in.expect_object(o, at)) continue;
    in.check_keys(o, at, {"place", "height_m", "radius_m", "description"});
    auto place = in.string(o, at, "place", true);
    auto height = in.number(o, at, "height_m", true);
    auto radius = in.number(o, at, "radius_m", true);
    if (!place || !height || !radius) continue;
    if (!(*height > 0) || !(*radius > 0)) {
      in.error(at, "height_m and radius_m must be positive");
      continue;
    }
    if (site.find_place(*place) == nullptr) {
      in.error(common::pointer_append(at, "place"), "unknown place '" + *place + "'");
      continue;
    }
    if (std::atan2(*height, *radius) > site.terrain.repose_rad) {
      in.warning(at,
                 "the pile is steeper than the angle of repose; it will slump when first "
                 "disturbed");
    }
    site.terrain.piles.push_back({*place, *height, *radius});
    where.piles.push_back(at);
  }
}

// Without a `terrain` member the ground covers every zone and machine with a margin.
void derive_bounds(Site& site) {
  constexpr double kMargin = 10;
  bool any = false;
  Point2 lo, hi;
  auto include = [&](double x, double y) {
    if (!any) {
      lo = hi = {x, y};
      any = true;
    }
    lo = {std::min(lo.x, x), std::min(lo.y, y)};
    hi = {std::max(hi.x, x), std::max(hi.y, y)};
  };
  for (const Place& p : site.places) {
    for (const Point2& q : p.zone) include(q.x, q.y);
  }
  for (const Machine& m : site.machines) include(m.initial_pose.x, m.initial_pose.y);
  if (!any) return;
  site.terrain.min = {std::floor(lo.x - kMargin), std::floor(lo.y - kMargin)};
  site.terrain.max = {std::ceil(hi.x + kMargin), std::ceil(hi.y + kMargin)};
}

}  // namespace

void parse_terrain(common::JsonReader& in, const json& root, Site& site, SitePointers& where) {
  derive_bounds(site);
  const json* terrain = in.member(root, "", "terrain", false);
  if (terrain == nullptr) return;
  const std::string here = "/terrain";
  if (!in.expect_object(*terrain, here)) return;
  in.check_keys(*terrain, here,
                {"min", "max", "cell_size_m", "repose_rad", "soil_density_t_m3",
                 "bank_density_t_m3", "swell", "piles", "description"});
  TerrainSpec& spec = site.terrain;
  if (auto v = in.numbers(*terrain, here, "min", 2, false)) spec.min = {(*v)[0], (*v)[1]};
  if (auto v = in.numbers(*terrain, here, "max", 2, false)) spec.max = {(*v)[0], (*v)[1]};
  spec.cell_size_m = in.number(*terrain, here, "cell_size_m", false).value_or(spec.cell_size_m);
  spec.repose_rad = in.number(*terrain, here, "repose_rad", false).value_or(spec.repose_rad);
  spec.soil_density_t_m3 = in.number(*terrain, here, "soil_density_t_m3", false);
  bool ok = true;
  if (spec.soil_density_t_m3 &&
      !(*spec.soil_density_t_m3 >= 0.5 && *spec.soil_density_t_m3 <= 3.0)) {
    in.error(common::pointer_append(here, "soil_density_t_m3"),
             "expected a bulk density of 0.5 to 3 t/m3");
    ok = false;
  }
  spec.bank_density_t_m3 = in.number(*terrain, here, "bank_density_t_m3", false);
  spec.swell = in.number(*terrain, here, "swell", false);
  if (spec.bank_density_t_m3 &&
      !(*spec.bank_density_t_m3 >= 0.5 && *spec.bank_density_t_m3 <= 3.5)) {
    in.error(common::pointer_append(here, "bank_density_t_m3"),
             "expected a bank density of 0.5 to 3.5 t/m3");
    ok = false;
  } else if (spec.swell && !(*spec.swell >= 0 && *spec.swell <= 1)) {
    in.error(common::pointer_append(here, "swell"),
             "expected a swell of 0 to 1 (0.25: a bank m3 fills 1.25 m3 loose)");
    ok = false;
  } else if (spec.bank_density_t_m3.has_value() != spec.swell.has_value()) {
    in.error(common::pointer_append(here, spec.swell ? "swell" : "bank_density_t_m3"),
             "bank_density_t_m3 and swell are stated together: the loose density is the one "
             "over one plus the other");
    ok = false;
  } else if (spec.bank_density_t_m3) {
    const double loose = *spec.bank_density_t_m3 / (1 + *spec.swell);
    if (spec.soil_density_t_m3 && std::abs(*spec.soil_density_t_m3 - loose) > 0.02 * loose) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "%.3f t/m3 does not agree with bank_density_t_m3 / (1 + swell) = %.3f t/m3",
                    *spec.soil_density_t_m3, loose);
      in.error(common::pointer_append(here, "soil_density_t_m3"), buf);
      ok = false;
    } else if (!spec.soil_density_t_m3) {
      spec.soil_density_t_m3 = loose;
    }
  }
  if (!(spec.max.x > spec.min.x) || !(spec.max.y > spec.min.y)) {
    in.error(common::pointer_append(here, "max"), "must lie above and right of min");
    ok = false;
  }
  if (!(spec.cell_size_m >= 0.01 && spec.cell_size_m <= 2.0)) {
    in.error(common::pointer_append(here, "cell_size_m"), "expected 0.01 to 2 metres");
    ok = false;
  }
  if (!(spec.repose_rad > 0.1 && spec.repose_rad < 1.2)) {
    in.error(common::pointer_append(here, "repose_rad"),
             "expected an angle of repose of 0.1 to 1.2 rad");
    ok = false;
  }
  if (ok) {
    const double cells = (spec.max.x - spec.min.x) / spec.cell_size_m *
                         ((spec.max.y - spec.min.y) / spec.cell_size_m);
    if (cells > kMaxCells) {
      in.error(here, "the terrain would have " + std::to_string(static_cast<long long>(cells)) +
                         " cells (at most 25 million): use larger cells or smaller bounds");
    }
    for (std::size_t i = 0; i < site.places.size(); ++i) {
      for (const Point2& p : site.places[i].zone) {
        if (p.x < spec.min.x || p.x > spec.max.x || p.y < spec.min.y || p.y > spec.max.y) {
          in.error(common::pointer_append(where.places[i], "zone"),
                   "the zone of '" + site.places[i].name + "' leaves the terrain bounds");
          break;
        }
      }
    }
  }
  read_piles(in, *terrain, here, site, where);
}

}  // namespace tandem::site
