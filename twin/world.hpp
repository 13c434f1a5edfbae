#pragma once
// The digital twin of a site: the ground as a deforming heightfield, machines from
// their URDF files, soil that moves only where buckets and vessels take it, contacts
// between machines, all stepped at a fixed time step on a simulated clock. Each
// machine is a hal::Machine, so the executor drives the twin as it drives real machines.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/clock.hpp"
#include "hal/machine.hpp"
#include "site/site.hpp"
#include "twin/ray_caster.hpp"
#include "twin/world_state.hpp"

namespace tandem::twin {

struct TwinOptions {
  double step_s = 0.01;      ///< physics step (100 Hz)
  std::uint64_t seed = 1;    ///< all randomness (track slip) comes from here
  double track_slip = 0.02;  ///< yaw-rate noise of the tracks, relative
  int collision_every = 5;   ///< steps between contact checks (20 Hz at 100 Hz)
  /// Machines rest on the ground under their tracks (tilting with it) and stop at slopes
  /// and steps past their machine files' limits (twin/ground_contact.hpp). Sensing finds
  /// a bed raised or tilted by what it rests on (sensing::BedPose::lift).
  bool ground_contact = true;
  /// Steps between slope relaxations (10 Hz at 100 Hz): soil slumps over tenths of a
  /// second, and relaxing after every step mostly re-levels what the edge cuts next.
  int relax_every = 10;
  double relax_tolerance_m = 1e-3;   ///< slopes within this of the repose angle are left
  std::filesystem::path root = ".";  ///< URDF paths in the site file are relative to this
  /// Per machine id, a factor on its joints' and tracks' top speeds (a machine a little
  /// faster or slower than its model's file says); 1 for machines not named.
  std::map<std::string, double> speed_scale;
};

/// Where the soil is, m³ (ground measured above its z = 0 datum).
struct SoilAccount {
  double ground = 0, buckets = 0, beds = 0;
  [[nodiscard]] double total() const { return ground + buckets + beds; }
};

class World {
 public:
  /// The twin of `site` at the start: terrain from its `terrain` member, each machine at
  /// its initial pose in its initial joint pose. Throws ModelError for a bad URDF or a
  /// machine the twin has no model for.
  World(const site::Site& site, TwinOptions options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// One fixed step.
  void step();
  /// Steps until the clock reads at least `time`.
  void run_until(double time);

  [[nodiscard]] double time() const { return state_.time; }
  [[nodiscard]] const hal::Clock& clock() const { return clock_; }
  [[nodiscard]] const TwinOptions& options() const { return options_; }

  /// The machine with this site id or model_name; throws std::out_of_range.
  [[nodiscard]] hal::Machine& machine(std::string_view id_or_model);
  [[nodiscard]] std::vector<std::string> machine_ids() const;

  [[nodiscard]] SoilAccount soil() const;
  /// Soil on the ground above the datum inside a place's zone, m³.
  [[nodiscard]] double ground_soil_in(std::string_view place) const;
  [[nodiscard]] const terrain::Heightfield& ground() const { return state_.ground; }
  [[nodiscard]] const std::vector<Event>& events() const { return state_.events; }
  [[nodiscard]] const WorldState& state() const { return state_; }

  [[nodiscard]] WorldState snapshot() const { return state_; }
  void restore(const WorldState& state);
  /// FNV-1a over every field of the state: equal inputs give equal hashes, bit for bit.
  [[nodiscard]] std::uint64_t state_hash() const;

  /// What a ray can hit now (machines as boxes, bed soil, the ground), for ray_caster.hpp.
  /// Valid until the world steps.
  [[nodiscard]] SceneView scene_view();
  /// Puts `m3` of soil into a carrier's bed, heaped over its middle (a truck that starts
  /// loaded). Returns what did not fit. Throws std::out_of_range for an unknown carrier.
  double load_bed(std::string_view carrier, double m3);
  /// Where a machine stands: tracks centre and heading.
  [[nodiscard]] Base machine_base(std::string_view id_or_model) const;

  /// Bullet ray cast against the ground and the machines (its accelerator rebuilt after
  /// terrain edits): the distance to the first hit.
  [[nodiscard]] std::optional<double> ray_test(const Vec3& from, const Vec3& to);
  /// Many Bullet rays from one origin along unit directions, the scene placed once.
  [[nodiscard]] std::vector<std::optional<double>> ray_test(const Vec3& from,
                                                            const std::vector<Vec3>& dirs,
                                                            double range);

 private:
  class Soil;
  class Clock final : public hal::Clock {
   public:
    explicit Clock(const WorldState& s) : s_(s) {}
    [[nodiscard]] double now() const override { return s_.time; }

   private:
    const WorldState& s_;
  };
  struct Entry;
  class Adapter;

  hal::CommandId send(std::size_t machine, const hal::Command& command);
  [[nodiscard]] hal::CommandStatus status(hal::CommandId id) const;
  void cancel(std::size_t machine, hal::CommandId id);
  void finish(std::optional<hal::CommandId>& active, hal::CommandState state, std::string reason);
  /// An event for tracks the ground stopped ("blocked by a 0.6 m step at ...").
  void blocked(const std::string& machine, const std::string& why);
  [[nodiscard]] std::string excavator_id(std::size_t index) const;
  [[nodiscard]] hal::MachineState machine_state(std::size_t machine) const;
  void check_contacts();
  void sync_scene();
  [[nodiscard]] double speed_scale(const std::string& id) const {
    const auto it = options_.speed_scale.find(id);
    return it == options_.speed_scale.end() ? 1.0 : it->second;
  }

  const site::Site& site_;
  TwinOptions options_;
  WorldState state_;
  Clock clock_{state_};
  std::vector<Entry> machines_;
  std::vector<ExcavatorSpec> excavator_specs_;  // parallel to state_.excavators
  std::vector<CarrierSpec> carrier_specs_;      // parallel to state_.carriers
  std::vector<std::string> carrier_ids_;
  std::unique_ptr<Soil> soil_;
  std::unique_ptr<CollisionScene> scene_;
};

}  // namespace tandem::twin
