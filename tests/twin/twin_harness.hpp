#pragma once
// Drives the twin through hal::Machine with the records of a site file, as the
// executor would: send a command, step the world until it ends.

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "site/site_loader.hpp"
#include "twin/record_commands.hpp"
#include "twin/world.hpp"

namespace tandem::twin::harness {

inline site::Site load_site(const char* path) {
  site::SiteLoadResult r = site::load_site_file(path);
  if (!r.site) {
    std::string all;
    for (const auto& d : r.diagnostics) all += d.format() + "\n";
    throw std::runtime_error(all);
  }
  return *r.site;
}

class TwinRun {
 public:
  explicit TwinRun(const char* site_path = "assets/sites/paper_site.json", TwinOptions options = {})
      : site_(load_site(site_path)), world_(std::make_unique<World>(site_, options)) {}

  World& world() { return *world_; }
  const site::Site& site() const { return site_; }

  const site::RecordValue& record(const std::string& model, const std::string& name) const {
    const site::Record* r = site_.find_record(model, name);
    if (r == nullptr) throw std::runtime_error("no record " + name);
    return r->value;
  }

  hal::CommandBody pose(const std::string& name) const {
    return pose_command(std::get<site::JointPose>(record("zx200", name)));
  }
  hal::CommandBody excavate(const std::string& name) const {
    return dig_command(std::get<site::PositionWithAngle>(record("zx200", name)));
  }
  hal::CommandBody release() const {
    return hal::ReleaseBucket{
        std::get<site::TargetAngle>(record("zx200", "release_angle")).target_angle};
  }
  hal::CommandBody path(const std::string& model, const std::string& name) const {
    return path_command(std::get<site::Waypoints>(record(model, name)));
  }
  hal::CommandBody swing(const std::string& model, const std::string& name) const {
    return hal::Swing{std::get<site::TargetAngle>(record(model, name)).target_angle};
  }
  hal::CommandBody vessel(const std::string& model, const std::string& name) const {
    return hal::SetVesselAngle{std::get<site::TargetAngle>(record(model, name)).target_angle};
  }

  /// Sends `body` to `machine` and steps until it ends (or `limit_s` passes).
  hal::CommandStatus run(const std::string& machine, const hal::CommandBody& body,
                         double limit_s = 120) {
    hal::Machine& m = world_->machine(machine);
    const hal::CommandId id = m.send({body, false});
    const double end = world_->time() + limit_s;
    while (m.status(id).state == hal::CommandState::kRunning && world_->time() < end)
      world_->step();
    return m.status(id);
  }

  /// The paper's cycle: initial pose, truck to the loading site, dig at the mound,
  /// release into the bed, truck to the dumping site, dump.
  void full_cycle(const std::string& truck = "mst110cr_2") {
    expect_ok(run("zx200", pose("initial_pose")));
    expect_ok(run(truck, path(truck, "LOAD_PATH")));
    expect_ok(run(truck, swing(truck, "SWING_ANGLE_LOADING")));
    expect_ok(run("zx200", excavate("target_excavate_pose")));
    expect_ok(run("zx200", pose("hold_soil_while_elevating_pose")));
    expect_ok(run("zx200", pose("target_release_pose")));
    expect_ok(run("zx200", release()));
    expect_ok(run("zx200", pose("initial_pose")));
    expect_ok(run(truck, swing(truck, "SWING_ANGLE_FRONT")));
    expect_ok(run(truck, path(truck, "RELEASE_PATH")));
    expect_ok(run(truck, vessel(truck, "release_angle_1")));
    expect_ok(run(truck, vessel(truck, "release_angle_2")));
  }

  static void expect_ok(const hal::CommandStatus& s) {
    EXPECT_EQ(s.state, hal::CommandState::kSucceeded) << s.reason;
  }

 private:
  site::Site site_;
  std::unique_ptr<World> world_;
};

}  // namespace tandem::twin::harness
