#pragma once
// World::Soil, the twin's SoilContext: the ground and the carriers' beds as the
// machines' buckets and vessels see them, where soil is cut, dropped and spilled.
// Internal to world.cpp, the one file that includes it (a nested class of World, with
// its access to the state).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "twin/carrier_motion.hpp"
#include "twin/collision_scene.hpp"
#include "twin/excavator_motion.hpp"
#include "twin/world.hpp"

namespace tandem::twin {
namespace soil_detail {

constexpr double kDropRadius = 0.4;       // soil falling from a bucket lands over this radius
constexpr double kFootprintMargin = 2.5;  // half a machine: waypoints keep this off the edge
constexpr double kOverWall = 0.4;         // soil over a bed wall lands this far beyond it

}  // namespace soil_detail

// The ground and the beds as the machines see them.
class World::Soil final : public SoilContext {
 public:
  Soil(World& w) : w_(w) {}

  double ground_height(double x, double y) const override {
    return w_.state_.ground.height_at(x, y, 0.0);
  }

  double soil_height(double x, double y) const override {
    const double ground = ground_height(x, y);
    const std::optional<OverBed> over = over_bed(x, y);
    if (!over) return ground;
    const double floor = w_.carrier_specs_[over->k].bed_floor_height_m;
    const double soil = w_.state_.carriers[over->k].bed.height_at(over->lx, over->ly);
    return soil > 0 ? std::max(ground, floor + soil) : ground;
  }

  double cut(const Vec3& a, const Vec3& b, double half_width, double max_volume) override {
    // Over a bed (the edge's middle above it), the bed's soil: leveling a load.
    const std::optional<OverBed> over = over_bed(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
    if (over) {
      const double floor = w_.carrier_specs_[over->k].bed_floor_height_m;
      const OverBed from = to_bed(over->k, a.x, a.y), to = to_bed(over->k, b.x, b.y);
      return w_.state_.carriers[over->k].bed.cut(from.lx, from.ly, a.z - floor, to.lx, to.ly,
                                                 b.z - floor, half_width, max_volume);
    }
    const double v = w_.state_.ground.cut(a.x, a.y, a.z, b.x, b.y, b.z, half_width, max_volume);
    if (v > 0) w_.scene_->ground_changed();
    return v;
  }

  void drop(const Vec3& at, double volume) override {
    if (!(volume > 0)) return;
    const std::optional<OverBed> over = over_bed(at.x, at.y);
    if (over && at.z >= w_.carrier_specs_[over->k].bed_floor_height_m) {
      const std::size_t k = over->k;
      const double lx = over->lx, ly = over->ly;
      const CarrierSpec& spec = w_.carrier_specs_[k];
      CarrierState& c = w_.state_.carriers[k];
      const BedPose b = bed_pose(spec, c);
      overflow_.clear();
      const double spilled = c.bed.receive(lx, ly, soil_detail::kDropRadius, volume, &overflow_);
      if (spilled > 0) {
        // Each rim cell's share lands beyond the wall it went over, along the bed.
        const double cell = c.bed.surface().cell_size();
        for (const terrain::Bed::Overflow& o : overflow_) {
          const double out_x = std::abs(o.x) > spec.bed_length_m / 2 - cell
                                   ? std::copysign(soil_detail::kOverWall, o.x)
                                   : 0.0;
          const double out_y = std::abs(o.y) > spec.bed_width_m / 2 - cell
                                   ? std::copysign(soil_detail::kOverWall, o.y)
                                   : 0.0;
          const double fx = o.x + out_x, fy = o.y + out_y;
          ground({b.x + fx * std::cos(b.heading) - fy * std::sin(b.heading),
                  b.y + fx * std::sin(b.heading) + fy * std::cos(b.heading)},
                 o.m3);
        }
        report_spill(w_.carrier_ids_[k] + "/vessel", spilled, "over the bed walls");
      }
      return;
    }
    ground({at.x, at.y}, volume);
  }

  void spill(const std::string& part, const Vec3& at, double volume,
             const std::string& why) override {
    if (!(volume > 0)) return;
    const std::optional<OverBed> over = over_bed(at.x, at.y);
    char where[96];
    if (over && at.z >= w_.carrier_specs_[over->k].bed_floor_height_m) {
      std::snprintf(where, sizeof where, "into the bed of %s", w_.carrier_ids_[over->k].c_str());
    } else {
      std::snprintf(where, sizeof where, "onto the ground at (%.1f, %.1f)", at.x, at.y);
    }
    report_spill(part, volume, std::string("fell from the bucket ") + where + ": " + why);
    drop(at, volume);
  }

  /// A point in a carrier's bed frame.
  struct OverBed {
    std::size_t k = 0;  ///< the carrier
    double lx = 0, ly = 0;
  };
  OverBed to_bed(std::size_t k, double x, double y) const {
    const BedPose b = bed_pose(w_.carrier_specs_[k], w_.state_.carriers[k]);
    const double dx = x - b.x, dy = y - b.y;
    return {k, dx * std::cos(b.heading) + dy * std::sin(b.heading),
            -dx * std::sin(b.heading) + dy * std::cos(b.heading)};
  }
  /// The carrier whose bed (x, y) lies over, if any.
  std::optional<OverBed> over_bed(double x, double y) const {
    for (std::size_t k = 0; k < w_.state_.carriers.size(); ++k) {
      const CarrierSpec& spec = w_.carrier_specs_[k];
      const OverBed p = to_bed(k, x, y);
      if (std::abs(p.lx) <= spec.bed_length_m / 2 && std::abs(p.ly) <= spec.bed_width_m / 2)
        return p;
    }
    return std::nullopt;
  }

  std::string off_site(double x, double y) const override {
    const site::TerrainSpec& t = w_.site_.terrain;
    if (x >= t.min.x + soil_detail::kFootprintMargin &&
        x <= t.max.x - soil_detail::kFootprintMargin &&
        y >= t.min.y + soil_detail::kFootprintMargin &&
        y <= t.max.y - soil_detail::kFootprintMargin) {
      return "";
    }
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "(%.2f, %.2f) lies off the site (terrain %.1f..%.1f x %.1f..%.1f, less %.1f m)",
                  x, y, t.min.x, t.max.x, t.min.y, t.max.y, soil_detail::kFootprintMargin);
    return buf;
  }

 private:
  /// One "spill" event per part and cause while it keeps spilling: a part that spilled
  /// within the last kSpillGap seconds adds to its event (and the detail says the last
  /// place and angle), so a slow overflow reads as one spill of its whole volume.
  void report_spill(const std::string& part, double m3, const std::string& what) {
    constexpr double kSpillGap = 0.5;
    std::vector<Event>& events = w_.state_.events;
    const double now = w_.state_.time;
    // Back over the recent events only (a collision between spills does not end one).
    for (auto e = events.rbegin();
         e != events.rend() && now - std::max(e->time, e->until) <= kSpillGap; ++e) {
      if (e->kind != "spill" || e->part_a != part) continue;
      e->m3 += m3;
      e->until = now;
      e->detail = format_spill(e->m3, what);
      return;
    }
    events.push_back({now, "spill", part, "", format_spill(m3, what), m3, now});
  }
  static std::string format_spill(double m3, const std::string& what) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f m3 ", m3);
    return buf + what;
  }

  // Clamped onto the grid: soil is never lost off its edge.
  void ground(site::Point2 p, double volume) {
    const terrain::Heightfield& g = w_.state_.ground;
    const double half = g.cell_size() / 2;
    p.x = std::clamp(p.x, g.cell_x(0) - half + 1e-9, g.cell_x(g.nx() - 1) + half - 1e-9);
    p.y = std::clamp(p.y, g.cell_y(0) - half + 1e-9, g.cell_y(g.ny() - 1) + half - 1e-9);
    w_.state_.ground.deposit(p.x, p.y, soil_detail::kDropRadius, volume);
    w_.scene_->ground_changed();
  }

  World& w_;
  std::vector<terrain::Bed::Overflow> overflow_;  // receive()'s, kept to reuse its buffer
};

}  // namespace tandem::twin
