#pragma once
// What a crawler carrier does with each command: drive waypoints, swing the upper
// structure, raise or lower the vessel, stop. A vessel tilted past the angle of repose
// pours soil out behind the bed.

#include <random>
#include <string>

#include "twin/excavator_motion.hpp"

namespace tandem::twin {

[[nodiscard]] std::variant<CarrierMotion, std::string> plan_carrier(const CarrierSpec& spec,
                                                                    const CarrierState& state,
                                                                    const hal::CommandBody& body,
                                                                    const SoilContext& soil);

/// Steps the motion by `dt` and pours what the vessel's tilt no longer holds; the
/// tracks' top speed goes from empty to loaded with `load_fraction` (the bed's weight
/// over the payload, 0..1). Returns true when the motion is complete; `failure` says why
/// the motion cannot go on (tracks blocked by the ground ahead).
bool step_carrier(const CarrierSpec& spec, CarrierState& state, SoilContext& soil, double dt,
                  double slip, double repose_rad, double load_fraction, std::mt19937_64& rng,
                  std::string& failure);

/// Where the bed's centre is and which way it faces (the upper structure's heading).
struct BedPose {
  double x = 0, y = 0, heading = 0;
};
[[nodiscard]] BedPose bed_pose(const CarrierSpec& spec, const CarrierState& state);

}  // namespace tandem::twin
