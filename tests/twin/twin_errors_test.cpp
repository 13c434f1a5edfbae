// Commands the machines cannot carry out, and machine models that are wrong, fail with
// a reason that says what and where.

#include <fstream>

#include <gtest/gtest.h>

#include "twin/excavator_motion.hpp"
#include "twin/machine_spec.hpp"
#include "twin_harness.hpp"

namespace tandem::twin {
namespace {

using harness::TwinRun;

std::string status_of(TwinRun& run, const char* machine, const hal::CommandBody& body) {
  const hal::CommandStatus s = run.run(machine, body, 5);
  EXPECT_EQ(s.state, hal::CommandState::kFailed);
  return s.reason;
}

TEST(TwinCommands, UnreachableDigFailsAtOnceWithTheReason) {
  TwinRun run;
  const std::string why = status_of(run, "zx200", hal::Excavate{14.0, 0.0, 0.0, -1.2, 0, {}});
  EXPECT_NE(why.find("dig start: bucket tip (14.00, 0.00, 0.00)"), std::string::npos) << why;
  EXPECT_NE(why.find("beyond the arm's reach"), std::string::npos) << why;
  EXPECT_EQ(run.world().time(), 0.0) << "nothing moved";
}

TEST(TwinCommands, PoseBeyondAJointLimitFails) {
  TwinRun run;
  const std::string why = status_of(run, "zx200", hal::ChangePose{{0, 1.5, 1.0, 0}});
  EXPECT_NE(why.find("boom_joint 1.500 above its upper limit 1.200"), std::string::npos) << why;
}

TEST(TwinCommands, PathOffTheSiteFailsNamingTheWaypoint) {
  TwinRun run;
  hal::FollowWaypoints f;
  f.waypoints = {{-10, -6.5, 0, 0, 0, 0, 1}, {80, -6.5, 0, 0, 0, 0, 1}};
  const std::string why = status_of(run, "mst110cr_2", f);
  EXPECT_NE(why.find("waypoint 1 (80.00, -6.50) lies off the site"), std::string::npos) << why;
}

TEST(TwinCommands, VesselBeyondSixtyDegreesFails) {
  TwinRun run;
  const std::string why = status_of(run, "mst110cr_2", hal::SetVesselAngle{1.3});
  EXPECT_NE(why.find("vessel angle 1.300"), std::string::npos) << why;
  EXPECT_NE(status_of(run, "mst110cr_2", hal::Excavate{}).find("a carrier cannot excavate"),
            std::string::npos);
}

TEST(TwinCommands, PlanOnlyChecksWithoutMoving) {
  TwinRun run;
  hal::Machine& ex = run.world().machine("zx200");
  const double boom = ex.state().joints.boom;
  const hal::CommandId ok = ex.send({run.excavate("target_excavate_pose"), true});
  EXPECT_EQ(ex.status(ok).state, hal::CommandState::kSucceeded);
  const hal::CommandId bad = ex.send({hal::Excavate{30, 0, 0, 0, 0, {}}, true});
  EXPECT_EQ(ex.status(bad).state, hal::CommandState::kFailed);
  run.world().run_until(1.0);
  EXPECT_EQ(ex.state().joints.boom, boom);
  EXPECT_EQ(ex.state().bucket_soil_m3, 0.0);
}

TEST(TwinCommands, ANewCommandCancelsTheRunningOneAndCancelBrakes) {
  TwinRun run;
  hal::Machine& truck = run.world().machine("dump_truck");
  const hal::CommandId drive = truck.send({run.path("mst110cr_2", "LOAD_PATH"), false});
  run.world().run_until(3.0);
  const hal::CommandId turn = truck.send({hal::Swing{1.0}, false});
  EXPECT_EQ(truck.status(drive).state, hal::CommandState::kCancelled);
  truck.cancel(turn);
  EXPECT_EQ(truck.status(turn).state, hal::CommandState::kCancelled);
  run.world().run_until(10.0);
  const double x = truck.state().x;
  run.world().run_until(12.0);
  EXPECT_EQ(truck.state().x, x) << "braked to rest";
}

std::string write(const char* name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string model_error(const std::string& path) {
  try {
    (void)load_excavator(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(MachineModels, MistakesInTheUrdfNameFileAndPlace) {
  EXPECT_NE(model_error("assets/machines/nope.urdf").find("nope.urdf: cannot read"),
            std::string::npos);
  const std::string broken = write("broken.urdf", "<robot name='x'>\n<link name='a'>\n</robot>\n");
  EXPECT_NE(model_error(broken).find("broken.urdf: line 2"), std::string::npos)
      << model_error(broken);

  std::ifstream in("assets/machines/zx200.urdf");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string axis = good;
  axis.replace(axis.find("<axis xyz=\"0 -1 0\"/>"), 20, "<axis xyz=\"0 1 0\"/>");
  const std::string a = model_error(write("axis.urdf", axis));
  EXPECT_NE(a.find("joint 'boom_joint' must turn about axis 0 -1 0"), std::string::npos) << a;

  std::string accel = good;
  accel.erase(accel.find("<actuator joint=\"arm_joint\""),
              std::string("<actuator joint=\"arm_joint\" max_acceleration=\"1.0\"/>").size());
  const std::string b = model_error(write("accel.urdf", accel));
  EXPECT_NE(b.find("arm_joint"), std::string::npos) << b;
  EXPECT_NE(b.find("max_acceleration"), std::string::npos) << b;

  // The dig motion's parameters are the machine's: stated, and sensible.
  std::string no_dig = good;
  const std::size_t dig = no_dig.find("<dig ");
  no_dig.erase(dig, no_dig.find("/>", dig) + 2 - dig);
  const std::string c = model_error(write("no_dig.urdf", no_dig));
  EXPECT_NE(c.find("no_dig.urdf: no <tandem><dig> element"), std::string::npos) << c;
  std::string open = good;
  open.replace(open.find("hold_angle=\"-0.2\""), 17, "hold_angle=\"-1.6\"");
  const std::string d = model_error(write("open.urdf", open));
  EXPECT_NE(d.find("hold_angle must be above open_angle"), std::string::npos) << d;
}

// The dig motion's parameters are read from the machine's file (the ZX200 class's are
// today's values), and the bucket's retention follows its file's angles.
TEST(MachineModels, TheDigMotionIsTheMachineFilesOwn) {
  std::ifstream in("assets/machines/zx200.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  urdf.replace(urdf.find("full_share=\"0.98\""), 17, "full_share=\"0.50\"");
  const ExcavatorSpec half = load_excavator(write("half_full.urdf", urdf));
  const ExcavatorSpec zx200 = load_excavator("assets/machines/zx200.urdf");
  EXPECT_EQ(zx200.dig.full_share, 0.98);
  EXPECT_EQ(half.dig.full_share, 0.50);
  EXPECT_EQ(zx200.dig.min_radius_m, 3.5);
  EXPECT_DOUBLE_EQ(bucket_retention(zx200, -0.2), 1.0);
  EXPECT_DOUBLE_EQ(bucket_retention(zx200, -1.5), 0.0);
  EXPECT_DOUBLE_EQ(bucket_retention(zx200, -0.85), 0.5);
}

}  // namespace
}  // namespace tandem::twin
