#pragma once
// Everything that changes while the twin runs, as plain copyable data kept apart from
// the code that steps it (world.cpp): a snapshot is a copy of this, a restore an
// assignment, and the state hash reads it field by field.

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hal/machine.hpp"
#include "terrain/containers.hpp"
#include "terrain/heightfield.hpp"
#include "twin/axis.hpp"
#include "twin/excavator_kinematics.hpp"
#include "twin/track_drive.hpp"

namespace tandem::twin {

/// Something that happened that a user must hear about: a collision, a machine
/// leaving the site, soil spilled beside a bed.
struct Event {
  double time = 0;
  std::string kind;            ///< "collision", "self_collision", "left_site", "spill"
  std::string part_a, part_b;  ///< "excavator/bucket", "dump_truck/wall_left"; b may be empty
  std::string detail;
  /// A spill's volume, m³, and when its last part fell: what one cause spills over a
  /// few tenths of a second is one event, not one per physics step.
  double m3 = 0;
  double until = 0;
};

/// Joints (and swing) to targets, in stages: a pose change that swings raises the
/// bucket before the swing or lowers it after, as MoveIt plans it on the real machine.
struct JointMotion {
  std::vector<hal::JointTargets> stages;
  std::size_t index = 0;
  bool releases = false;  ///< release_bucket: the soil is meant to fall (no spill)
};

/// A bucket-tip point about the swing axis: site-frame heading, radius, height.
struct Cylindrical {
  double phi = 0, r = 0, z = 0;
};

/// One stretch of a tip path, interpolated in (phi, r, z) so that swings are arcs.
struct TipSegment {
  Cylindrical from, to;
  double theta_from = 0, theta_to = 0;  ///< bucket line angle along the way
  double speed = 0;                     ///< m/s of the tip
  bool ends_when_full = false;          ///< the drag: over once the bucket is full
};

/// excavate: raise clear of the ground, reach over the start, penetrate, drag toward
/// the machine (the bucket curling) until the stroke ends or the bucket is full, lift.
struct DigMotion {
  std::vector<TipSegment> segments;
  std::size_t index = 0;
  double s = 0;  ///< progress along the current segment, 0..1
};

struct BrakeMotion {};

using ExcavatorMotion =
    std::variant<std::monostate, JointMotion, DigMotion, TrackGoal, BrakeMotion>;

struct ExcavatorState {
  TrackState tracks;
  AxisState swing, boom, arm, bucket;
  terrain::Bucket soil;
  std::optional<hal::CommandId> command;
  ExcavatorMotion motion;
  bool off_site = false;
};

struct SwingMotion {
  double target = 0;
};
struct VesselMotion {
  double target = 0;
};

using CarrierMotion =
    std::variant<std::monostate, TrackGoal, SwingMotion, VesselMotion, BrakeMotion>;

struct CarrierState {
  TrackState tracks;
  AxisState swing, vessel;
  terrain::Bed bed;
  std::optional<hal::CommandId> command;
  CarrierMotion motion;
  bool off_site = false;
};

struct WorldState {
  double time = 0;
  std::uint64_t steps = 0;
  terrain::Heightfield ground;
  std::vector<ExcavatorState> excavators;
  std::vector<CarrierState> carriers;
  std::map<hal::CommandId, hal::CommandStatus> commands;
  hal::CommandId next_command = 1;
  std::mt19937_64 rng;
  std::vector<Event> events;
  /// Part pairs in contact at the last collision check, to report each contact once.
  std::set<std::pair<std::string, std::string>> contacts;
};

}  // namespace tandem::twin
