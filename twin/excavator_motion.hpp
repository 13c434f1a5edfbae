#pragma once
// What an excavator does with each command: checks that it can be carried out (limits,
// reach, a path on the site), turns it into a motion, and steps that motion, cutting
// and dropping soil wherever the bucket actually goes.

#include <random>
#include <string>
#include <variant>

#include "site/site.hpp"
#include "twin/machine_spec.hpp"
#include "twin/world_state.hpp"

namespace tandem::twin {

/// The ground and the containers, as the machines see them. world.cpp implements it.
class SoilContext {
 public:
  virtual ~SoilContext() = default;
  /// Height of the ground under (x, y) (beds are not ground).
  [[nodiscard]] virtual double ground_height(double x, double y) const = 0;
  /// Height of the soil under (x, y): the ground, or the soil in a bed over it.
  [[nodiscard]] virtual double soil_height(double x, double y) const { return ground_height(x, y); }
  /// Cuts the soil along a bucket edge moving from a to b (the ground, or a bed's soil
  /// where the edge passes over a bed: leveling it), at most `max_volume` (what the
  /// bucket can still take: the edge takes the top of what it passes under); returns
  /// the volume cut.
  virtual double cut(const Vec3& a, const Vec3& b, double half_width, double max_volume) = 0;
  /// Soil falling from `at`: into a bed below it, else onto the ground.
  virtual void drop(const Vec3& at, double volume) = 0;
  /// Soil a machine's `part` lost where it should not have (a bucket opening before it is
  /// over a bed): dropped as drop() does, and reported, `why` saying what let it fall.
  virtual void spill(const std::string& part, const Vec3& at, double volume,
                     const std::string& why) {
    (void)part;
    (void)why;
    drop(at, volume);
  }
  /// Why `(x, y)` is no place for a machine (off the site), or empty.
  [[nodiscard]] virtual std::string off_site(double x, double y) const = 0;
};

/// A motion for `body`, or why it cannot be carried out.
using Planned = std::variant<ExcavatorMotion, std::string>;

[[nodiscard]] Planned plan_excavator(const ExcavatorSpec& spec, const ExcavatorState& state,
                                     const hal::CommandBody& body, const SoilContext& soil);

/// Steps the motion by `dt`. Returns true when it is complete; `failure` is set when it
/// cannot go on (the motion is then dropped).
/// `id` names the machine in what it reports (spills).
bool step_excavator(const std::string& id, const ExcavatorSpec& spec, ExcavatorState& state,
                    SoilContext& soil, double dt, double slip, std::mt19937_64& rng,
                    std::string& failure);

/// The joints as hal reports them.
[[nodiscard]] hal::JointTargets joints_of(const ExcavatorState& state);
[[nodiscard]] Base base_of(const ExcavatorState& state);
/// Share of the heaped capacity a bucket holds at line angle `theta` (1 curled, 0 open).
[[nodiscard]] double bucket_retention(const ExcavatorSpec& spec, double theta);

}  // namespace tandem::twin
