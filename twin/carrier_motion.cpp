#include "twin/carrier_motion.hpp"

#include "twin/ground_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tandem::twin {
namespace {

// Tilt past the angle of repose over which all the soil leaves.
constexpr double kPourRange = 0.25;
// Soil leaves the tailgate this far behind the bed's rear edge.
constexpr double kPourBehind = 0.7;

// Share of the struck bed volume a vessel tilted by `angle` still holds.
double vessel_retention(double angle, double repose) {
  return std::clamp(1 - (angle - repose) / kPourRange, 0.0, 1.0);
}

}  // namespace

BedPose bed_pose(const CarrierSpec& spec, const CarrierState& s) {
  const double heading = s.tracks.yaw + s.swing.position;
  return {s.tracks.x + spec.bed_centre_forward_m * std::cos(heading),
          s.tracks.y + spec.bed_centre_forward_m * std::sin(heading), heading};
}

std::variant<CarrierMotion, std::string> plan_carrier(const CarrierSpec& spec,
                                                      const CarrierState& st,
                                                      const hal::CommandBody& body,
                                                      const SoilContext& soil) {
  if (const auto* w = std::get_if<hal::FollowWaypoints>(&body)) {
    if (w->waypoints.empty()) return std::string("no waypoints");
    for (std::size_t i = 0; i < w->waypoints.size(); ++i) {
      const std::string why = soil.off_site(w->waypoints[i].x, w->waypoints[i].y);
      if (!why.empty()) return "waypoint " + std::to_string(i) + " " + why;
    }
    return CarrierMotion{TrackGoal{w->waypoints, 0, false}};
  }
  if (const auto* sw = std::get_if<hal::Swing>(&body)) {
    return CarrierMotion{SwingMotion{nearest_equivalent(sw->angle, st.swing.position)}};
  }
  if (const auto* v = std::get_if<hal::SetVesselAngle>(&body)) {
    if (!within(spec.vessel, v->angle)) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "vessel angle %.3f rad is outside %.3f to %.3f", v->angle,
                    spec.vessel.lower, spec.vessel.upper);
      return std::string(buf);
    }
    return CarrierMotion{VesselMotion{v->angle}};
  }
  if (std::holds_alternative<hal::Stop>(body)) return CarrierMotion{BrakeMotion{}};
  return std::string("a carrier cannot ") + std::string(hal::command_name(body));
}

bool step_carrier(const CarrierSpec& spec, CarrierState& st, SoilContext& soil, double dt,
                  double slip, double repose, double load_fraction, std::mt19937_64& rng,
                  std::string& failure) {
  TrackLimits tracks = spec.tracks;
  if (spec.loaded_max_speed > 0) {
    tracks.max_speed +=
        (spec.loaded_max_speed - spec.tracks.max_speed) * std::clamp(load_fraction, 0.0, 1.0);
  }
  bool done = false;
  if (auto* g = std::get_if<TrackGoal>(&st.motion)) {
    done = drive_on_ground(st.tracks, *g, tracks, soil, dt, slip, rng, failure);
  } else if (auto* sw = std::get_if<SwingMotion>(&st.motion)) {
    done = step_axis(st.swing, spec.swing, sw->target, dt);
    brake_on_ground(st.tracks, tracks, soil, dt);
  } else if (auto* v = std::get_if<VesselMotion>(&st.motion)) {
    done = step_axis(st.vessel, spec.vessel, v->target, dt);
    brake_on_ground(st.tracks, tracks, soil, dt);
  } else {
    done = brake_on_ground(st.tracks, tracks, soil, dt);
    for (AxisState* axis : {&st.swing, &st.vessel}) axis->velocity = 0;
    done = done && std::holds_alternative<BrakeMotion>(st.motion);
  }
  const double struck = spec.bed_length_m * spec.bed_width_m * spec.bed_wall_m;
  const double keep = struck * vessel_retention(st.vessel.position, repose);
  if (st.bed.volume() > keep) {
    const double poured = st.bed.pour(st.bed.volume() - keep);
    const BedPose b = bed_pose(spec, st);
    const double behind = spec.bed_length_m / 2 + kPourBehind;
    soil.drop({b.x - behind * std::cos(b.heading), b.y - behind * std::sin(b.heading), 0.5},
              poured);
  }
  return done;
}

}  // namespace tandem::twin
