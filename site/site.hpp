#pragma once
// The site database ("system database" of the paper): what the planner may use,
// what the executor and the twin read. Plain data; site_loader.hpp fills it from JSON.

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/flag_value.hpp"

namespace tandem::site {

/// A planar pose in the site frame (x east, y north, metres; theta rad from +x).
struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;
};

struct Point2 {
  double x = 0;
  double y = 0;
};

enum class PlaceKind {
  kMound,
  kLoadingSite,
  kDumpingSite,
  kTemporarySite,
  kExcavationPoint,
  kLevelingArea,
  kParking,
};

[[nodiscard]] std::string_view to_string(PlaceKind kind);
[[nodiscard]] std::optional<PlaceKind> parse_place_kind(std::string_view text);
/// Whether a place of `kind` takes soil when its file does not say.
[[nodiscard]] bool accepts_soil_by_default(PlaceKind kind);

struct Place {
  std::string name;
  PlaceKind kind = PlaceKind::kParking;
  Pose2 pose;
  std::vector<Point2> zone;           ///< Polygon, counter-clockwise or not.
  std::vector<std::string> synonyms;  ///< Other words people use for it.
  /// Skill role ("excavate", "release", "level", "gather") -> record name, looked up
  /// under the model_name of the machine that performs the skill. A role qualified as
  /// "release@excavation_point_2" applies when the performer stands at that place.
  std::map<std::string, std::string> records;
  /// Whether soil may be dumped or released here (`accepts_soil`; by default yes for a
  /// mound, dumping site, temporary site or leveling area). Soil left on a loading
  /// site, an excavation point or a parking place is work done in the wrong place.
  bool accepts_soil = true;

  /// The record for `role` performed from `stand`: "role@stand" if given, else "role";
  /// empty when the place has neither.
  [[nodiscard]] std::string record_for(std::string_view role, std::string_view stand) const;
};

enum class MachineType { kExcavator, kDumpTruck };

[[nodiscard]] std::string_view to_string(MachineType type);
[[nodiscard]] std::optional<MachineType> parse_machine_type(std::string_view text);

struct Machine {
  std::string id;  ///< Site id used in Action Sequences: `excavator`, `dump_truck_1`.
  MachineType type = MachineType::kExcavator;
  std::string model_name;  ///< ROS2-TMS model_name: `zx200`, `mst110cr_2`.
  std::string urdf;        ///< Path relative to the repository root.
  Pose2 initial_pose;
  std::string initial_place;  ///< Where it stands at the start; a place name.
  /// Skill role -> record name under model_name. Excavator roles: initial_pose,
  /// hold_soil_while_elevating, hold_soil_while_turning, release_bucket; dump truck roles:
  /// dump_raise, dump_lower.
  std::map<std::string, std::string> records;
  /// An excavator's working radius at grade (`reach_m`): the farthest from its swing
  /// axis it digs, levels, gathers or releases. What the verifier checks the places it
  /// works on against; unset when the site does not state it.
  std::optional<double> reach_m;
  /// An excavator's heaped bucket volume (`bucket_m3`): what one dig takes from a pile.
  /// The verifier counts a pile's buckets with it; unset when the site does not state it.
  std::optional<double> bucket_m3;
  /// A dump truck's rated payload (`payload_t`): the verifier and the planner count the
  /// buckets a bed may take with it and the soil's density; unset: not counted.
  std::optional<double> payload_t;
};

/// ROS2-TMS joint pose record, radians.
struct JointPose {
  double swing_joint = 0;
  double boom_joint = 0;
  double arm_joint = 0;
  double bucket_joint = 0;
  std::optional<double> bucket_end_joint;
};

/// ROS2-TMS `position_with_angle`: bucket tip target in the site frame, and the
/// bucket angle to the horizontal (theta_w, rad).
struct PositionWithAngle {
  double x = 0;
  double y = 0;
  double z = 0;
  double theta_w = 0;
  /// How far the tip drags toward the machine, m (a tandem extension; 0: the machine's
  /// dig stroke). A level stroke over a truck bed must end before the near wall.
  double stroke_m = 0;
  /// Bucket angle at the end of the drag (a tandem extension; unset: curled as far as
  /// the joint allows, to hold what it cut). A level stroke keeps theta_w.
  std::optional<double> theta_end_w;
  /// Dig where the soil stands within this distance of (x, y), m (a tandem extension;
  /// 0: exactly there). A fixed point is dug out after a few loads; an operator moves over.
  double search_m = 0;
};

/// ROS2-TMS waypoint record: parallel arrays of positions and orientations.
struct Waypoints {
  std::vector<double> x, y, z, qx, qy, qz, qw;
  [[nodiscard]] std::size_t size() const { return x.size(); }
};

/// ROS2-TMS angle record (`target_angle`, rad).
struct TargetAngle {
  double target_angle = 0;
};

using RecordValue = std::variant<JointPose, PositionWithAngle, Waypoints, TargetAngle>;

[[nodiscard]] std::string_view record_schema_name(const RecordValue& value);

struct Record {
  std::string model_name;
  std::string record_name;
  RecordValue value;
};

/// A drivable route for one machine between two places, stored as a waypoint record.
struct Path {
  std::string machine;  ///< Site id.
  std::string from;
  std::string to;
  std::string record;  ///< Waypoint record under the machine's model_name.
  /// Upper-structure swing (a TargetAngle record) to apply on arrival, if any.
  std::string swing_record;
};

enum class SensingRuleKind {
  kObjectInZone,     ///< A machine of `machine_type` stands in `place`'s zone.
  kContainerVolume,  ///< The container of the machine in `place` holds >= threshold m³.
  kPileVolume,       ///< The pile at `place` holds >= threshold m³ above its reference.
};

[[nodiscard]] std::string_view to_string(SensingRuleKind kind);
[[nodiscard]] std::optional<SensingRuleKind> parse_sensing_rule_kind(std::string_view text);

/// The inside of a container sensing measures (a truck's bed): size, and floor height
/// above the ground with the container level.
struct ContainerGeometry {
  double length_m = 0, width_m = 0;
  double floor_m = 0;  ///< floor above the ground
  double wall_m = 0;   ///< wall height above the floor
};

/// How sensing computes a default flag from point clouds.
struct SensingRule {
  SensingRuleKind kind = SensingRuleKind::kObjectInZone;
  std::string place;
  std::optional<MachineType> machine_type;  ///< For kObjectInZone and kContainerVolume.
  double threshold_m3 = 0;                  ///< Volume threshold for the volume rules.
  double hysteresis_m3 = 0;                 ///< Flag turns false only below threshold - hysteresis.
  /// For the volume rules: the least share of the bed or pile a reading must have seen
  /// to update the flag (`min_seen_share`, 0.5 to 1; under it the flag keeps its value).
  double min_seen_share = 0.5;
  int min_points = 0;       ///< For kObjectInZone: cluster size to count as present.
  double min_height_m = 0;  ///< For kObjectInZone: cluster top height band.
  double max_height_m = 0;
  double rate_hz = 1;    ///< How often sensing recomputes the flag.
  double latency_s = 0;  ///< Processing delay between the scan and the write.
  /// The least and most the delay can be on the site (a sweep draws from it); both
  /// latency_s when the site file states none.
  std::array<double, 2> latency_bounds_s{0, 0};
  /// How old a confirmation may be before a controller reads the flag as unknown
  /// (execution only); by default three periods (at least 1 s) after the slowest
  /// processing.
  double stale_after_s = 0;
  std::optional<ContainerGeometry> container;  ///< For kContainerVolume: the bed measured.
  /// LiDARs whose scans it reads (`sensor`: a name or a list); empty: every LiDAR.
  std::vector<std::string> sensors;
  [[nodiscard]] bool reads(std::string_view lidar) const {
    return sensors.empty() || std::find(sensors.begin(), sensors.end(), lidar) != sensors.end();
  }
};

/// A LiDAR on the site or on a machine. Angles in degrees as data sheets give them.
struct LidarSpec {
  std::string name;
  std::string mount;                  ///< machine id it rides on, or empty for a fixed mount
  double x = 0, y = 0, z = 0;         ///< in the site frame, or the machine's frame when mounted
  double yaw_deg = 0, pitch_deg = 0;  ///< pitch > 0 tilts the sensor's axis up
  int channels = 32, columns = 1024;
  double vfov_min_deg = -30, vfov_max_deg = 10, hfov_deg = 360;
  double range_m = 60;
  double noise_m = 0.01;  ///< standard deviation of the range noise
  double dropout = 0;     ///< share of returns lost
  double rate_hz = 10;
};

/// A flag that exists before any plan: owned by one writer (sensing for SENSING_*).
struct DefaultFlag {
  std::string name;
  common::FlagValue initial = false;
  std::string owner = "sensing";
  std::string description;
  std::optional<SensingRule> rule;
};

/// `writer` may write flags whose names match one of `patterns` ('*' matches any
/// run of characters); when `values` is set, only those values.
struct WriteRule {
  std::string writer;
  std::vector<std::string> patterns;
  std::optional<std::vector<common::FlagValue>> values;
};

/// A pile of soil at the start: a cone of `height_m` over a base of `radius_m`
/// centred on the place's pose.
struct Pile {
  std::string place;
  double height_m = 0;
  double radius_m = 0;

  /// The cone's volume, pi r^2 h / 3.
  [[nodiscard]] double volume_m3() const;
};

/// The ground the twin simulates: a heightfield over `min`..`max` (site frame) at
/// z = 0, with piles on it.
struct TerrainSpec {
  Point2 min{-30, -30};
  Point2 max{40, 25};
  double cell_size_m = 0.1;
  double repose_rad = 0.61;  ///< Angle of repose of the loose soil (35 degrees).
  /// Bulk density of the loose soil (`soil_density_t_m3`), for a truck's payload: as
  /// stated, or the bank density over one plus the swell.
  std::optional<double> soil_density_t_m3;
  /// Density of the soil in the bank, undisturbed (`bank_density_t_m3`), and how much
  /// it swells when dug (`swell`, 0.25: a bank m3 fills 1.25 m3 loose).
  std::optional<double> bank_density_t_m3;
  std::optional<double> swell;
  std::vector<Pile> piles;
};

/// What the verifier treats as unsafe (the site file's `safety` member); all on by
/// default.
struct SafetyRules {
  /// A truck enters or leaves a loading zone only while every excavator is in its
  /// initial pose.
  bool truck_moves_need_initial_pose = true;
  /// An excavator releases toward a truck only while it stands in the loading zone.
  bool release_needs_truck = true;
  /// A truck known to be empty does not dump.
  bool dump_needs_load = true;
  /// An excavator levels the soil on a truck's bed only once a load is in it: on an
  /// empty bed the leveling stroke drags the bucket into the bed's floor and walls.
  bool level_needs_load = true;
  /// Places that hold one machine at a time; unset means every loading and dumping site.
  std::optional<std::vector<std::string>> exclusive_places;
};

class Site {
 public:
  std::string name;
  std::string description;
  std::string source;  ///< File it was loaded from, for messages.
  std::vector<Place> places;
  std::vector<Machine> machines;
  std::vector<Record> records;
  std::vector<Path> paths;
  std::vector<DefaultFlag> default_flags;
  std::vector<WriteRule> write_rules;
  /// Whether a machine's tree may reset a default flag to false (`default_flag_resets`:
  /// "allow_false"), as the authors' trees do at their start on a MongoDB blackboard
  /// that lets anyone write; "refuse" (the default) keeps default flags their owner's.
  bool machines_reset_default_flags = false;
  TerrainSpec terrain;
  SafetyRules safety;
  std::vector<LidarSpec> sensors;

  [[nodiscard]] const Place* find_place(std::string_view name) const;
  /// By name or synonym (case-insensitive, spaces and underscores alike).
  [[nodiscard]] const Place* find_place_by_word(std::string_view words) const;
  [[nodiscard]] const Machine* find_machine(std::string_view id) const;
  [[nodiscard]] const Machine* find_machine_by_model(std::string_view model_name) const;
  [[nodiscard]] const Record* find_record(std::string_view model_name,
                                          std::string_view record_name) const;
  [[nodiscard]] const Path* find_path(std::string_view machine, std::string_view from,
                                      std::string_view to) const;
  /// Whether the place holds one machine at a time (safety.exclusive_places, else every
  /// loading and dumping site).
  [[nodiscard]] bool is_exclusive(const Place& place) const;
  [[nodiscard]] const DefaultFlag* find_default_flag(std::string_view name) const;
  /// The largest bucket an excavator of the site states (`bucket_m3`); 0 when none does.
  [[nodiscard]] double bucket_m3() const;
  /// Soil of the terrain's piles at `place` at the start, m3.
  [[nodiscard]] double pile_m3(std::string_view place) const;
  /// Whole buckets (of bucket_m3()) the terrain holds at `place` at the start, for the
  /// planner and the verifier to count digs against: 0 where there is no pile; nullopt
  /// where the ground does not run out (an excavation point) or no bucket is stated.
  [[nodiscard]] std::optional<int> pile_buckets(std::string_view place) const;
  /// Why nothing is left to dig at `place` after `put` loads were put there and `dug`
  /// dug: "its pile of 18.8 m3 holds 23 buckets of 0.8 m3, and 23 have been dug".
  [[nodiscard]] std::string why_dug_out(std::string_view place, int put, int dug) const;
  /// The most buckets (of bucket_m3()) `truck`'s payload carries at the soil's density;
  /// nullopt when the site does not state the payload, the density or a bucket.
  [[nodiscard]] std::optional<int> bed_buckets(const Machine& truck) const;
  /// Why `buckets` overload `truck`: "8 buckets of 0.8 m3 at 1.8 t/m3 are 11.5 t, over
  /// its payload of 11.0 t (7 buckets)".
  [[nodiscard]] std::string why_overloaded(const Machine& truck, int buckets) const;
  [[nodiscard]] std::vector<const Machine*> machines_of_type(MachineType type) const;

  /// Why `writer` may not write `value` to `flag`, or nullopt when it may. Default
  /// flags may be written only by their owner, whatever the rules say.
  [[nodiscard]] std::optional<std::string> write_refusal(std::string_view writer,
                                                         std::string_view flag,
                                                         const common::FlagValue& value) const;
  /// Why `writer` may not write `flag` because it is a default flag of another owner;
  /// nullopt for the owner and for every other flag. What a plan is held to: its own
  /// flags belong to the machines whose steps write them, whatever their names.
  [[nodiscard]] std::optional<std::string> default_flag_refusal(
      std::string_view writer, std::string_view flag, const common::FlagValue& value) const;
  /// Whether `writer` writing `value` to `flag` is a machine resetting a default flag
  /// that the site's `default_flag_resets` allows (a race with sensing, audited).
  [[nodiscard]] bool is_allowed_reset(std::string_view writer, std::string_view flag,
                                      const common::FlagValue& value) const;
};

/// Whether `p` lies inside `polygon` (even-odd rule; points on an edge may go either way).
[[nodiscard]] bool point_in_polygon(const std::vector<Point2>& polygon, Point2 p);

/// The record schema each role of a place or machine must have, or nullopt for an
/// unknown role.
[[nodiscard]] std::optional<std::string_view> role_schema(MachineType type, std::string_view role);

/// Glob match where '*' matches any run of characters (possibly empty).
[[nodiscard]] bool glob_match(std::string_view pattern, std::string_view text);

}  // namespace tandem::site
