// The catalog and its codec: tandem.dbc parses, every signal lies inside its message,
// values are packed little-endian with the DBC's factor and offset (checked against
// bytes worked out by hand), a value outside a signal's range is an error before
// anything is sent, and a DBC with a bad line names the line.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hal/can/dbc.hpp"
#include "hal/can/frame.hpp"
#include "hal/can/messages.hpp"

namespace tandem::hal::can {
namespace {

using ::testing::HasSubstr;

TEST(CanFrame, J1939IdentifiersRoundTrip) {
  const J1939Id id{3, 0x10, 0x20, 0x01};
  EXPECT_EQ(encode_id(id), 0x0C102001u);
  EXPECT_EQ(decode_id(0x0C102001u), id);
  EXPECT_EQ(decode_id(encode_id({0, 0x01, 0xFF, 0xFE})), (J1939Id{0, 0x01, 0xFF, 0xFE}));
  CanFrame f;
  f.id = 0x0C102001u;
  f.size = 2;
  f.data[0] = 0xAB;
  f.data[1] = 0x01;
  EXPECT_EQ(to_string(f), "0C102001 [2] AB 01");
}

TEST(CanCatalog, TheBuiltInDbcParsesAndEverySignalFitsItsMessage) {
  const DbcParse parsed = parse_dbc(protocol_text());
  ASSERT_TRUE(parsed.catalog) << parsed.errors.front();
  const DbcCatalog& c = protocol();
  EXPECT_GE(c.messages.size(), 18u);
  for (const DbcMessage& m : c.messages) {
    for (const DbcSignal& s : m.signals)
      EXPECT_LE(s.start + s.length, 8 * m.size) << m.name << "." << s.name;
    if (m.name == "WAYPOINT") continue;  // a record inside FOLLOW_WAYPOINTS
    // Every message ends with its E2E bytes: the counter, then the CRC.
    ASSERT_NE(m.signal("crc"), nullptr) << m.name;
    EXPECT_EQ(m.signal("crc")->start, 8 * (m.size - 1)) << m.name;
    EXPECT_EQ(m.signal("counter")->start, 8 * (m.size - 2)) << m.name;
    // Each message has its own PDU format, so a receiver tells them apart by it.
    EXPECT_EQ(message_with_pdu_format(pdu_format_of(m)), &m) << m.name;
  }
  // The emergency stop goes ahead of everything else on the bus.
  for (const DbcMessage& m : c.messages) {
    if (m.name != "EMERGENCY_STOP") {
      EXPECT_GT(priority_of(m), priority_of(message_named("EMERGENCY_STOP"))) << m.name;
    }
  }
}

TEST(CanCatalog, ValuesArePackedWithTheDbcsScalingAndByteOrder) {
  // swing 0.5 rad at 0.0001 rad: 5000 = 0x1388, little-endian at bytes 2-3; boom -0.25
  // rad: -2500 = 0xF63C at bytes 4-5.
  auto m = encode_command({ChangePose{{0.5, -0.25, 0, 1.0}}, false}, 7);
  ASSERT_TRUE(std::holds_alternative<WireMessage>(m));
  const std::vector<std::uint8_t>& b = std::get<WireMessage>(m).bytes;
  ASSERT_EQ(b.size(), 12u);
  EXPECT_EQ(b[0], 7);
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2], 0x88);
  EXPECT_EQ(b[3], 0x13);
  EXPECT_EQ(b[4], 0x3C);
  EXPECT_EQ(b[5], 0xF6);
  EXPECT_EQ(b[8], 0x10);  // bucket 1.0 rad = 10000 = 0x2710
  EXPECT_EQ(b[9], 0x27);
  // And read back to the resolution of the signal.
  auto back = decode_command(message_named("CHANGE_POSE"), b);
  ASSERT_TRUE(std::holds_alternative<WireCommand>(back));
  const auto& pose = std::get<ChangePose>(std::get<WireCommand>(back).command.body);
  EXPECT_NEAR(pose.targets.swing, 0.5, 1e-9);
  EXPECT_NEAR(pose.targets.boom, -0.25, 1e-9);
  EXPECT_NEAR(pose.targets.bucket, 1.0, 1e-9);
}

TEST(CanCatalog, EveryCommandRoundTripsToTheSignalsResolution) {
  Excavate dig;
  dig.x = 12.3456;
  dig.y = -4.5;
  dig.z = 0.25;
  dig.theta_w = -0.7;
  dig.stroke_m = 2.5;
  dig.theta_end_w = 1.2;
  dig.search_m = 1.5;
  FollowWaypoints path;
  for (int k = 0; k < 30; ++k) {
    Pose3 p;
    p.x = k * 1.5;
    p.y = -k * 0.25;
    p.z = 0.1;
    p.qz = std::sin(0.3);
    p.qw = std::cos(0.3);
    path.waypoints.push_back(p);
  }
  const std::vector<Command> commands = {{dig, false},
                                         {ReleaseBucket{1.1}, false},
                                         {path, true},
                                         {Swing{-3.1}, false},
                                         {SetVesselAngle{0.9}, false}};
  for (const Command& c : commands) {
    auto m = encode_command(c, 200);
    ASSERT_TRUE(std::holds_alternative<WireMessage>(m)) << std::get<std::string>(m);
    const WireMessage& w = std::get<WireMessage>(m);
    auto back = decode_command(*w.spec, w.bytes);
    ASSERT_TRUE(std::holds_alternative<WireCommand>(back)) << w.spec->name;
    const WireCommand& wc = std::get<WireCommand>(back);
    EXPECT_EQ(wc.command_id, 200);
    EXPECT_EQ(wc.command.plan_only, c.plan_only);
    EXPECT_EQ(command_name(wc.command.body), command_name(c.body));
  }
  auto w = std::get<WireMessage>(encode_command(commands[0], 1));
  const auto back =
      std::get<Excavate>(std::get<WireCommand>(decode_command(*w.spec, w.bytes)).command.body);
  EXPECT_NEAR(back.x, 12.346, 1e-9);  // millimetres
  EXPECT_NEAR(back.theta_end_w.value_or(0), 1.2, 1e-9);
  auto wp = std::get<WireMessage>(encode_command(commands[2], 1));
  EXPECT_EQ(wp.bytes.size(), 3u + 30 * 14 + 2);
  const auto route = std::get<FollowWaypoints>(
      std::get<WireCommand>(decode_command(*wp.spec, wp.bytes)).command.body);
  ASSERT_EQ(route.waypoints.size(), 30u);
  EXPECT_NEAR(route.waypoints[29].x, 43.5, 1e-9);
  EXPECT_NEAR(2 * std::atan2(route.waypoints[29].qz, route.waypoints[29].qw), 0.6, 1e-4);
}

TEST(CanCatalog, AValueTheWireCannotCarryIsAnErrorBeforeSending) {
  auto m = encode_command({Swing{4.0}, false}, 1);
  ASSERT_TRUE(std::holds_alternative<std::string>(m));
  EXPECT_THAT(std::get<std::string>(m), HasSubstr("angle = 4 is outside [-3.2768, 3.2767]"));
  EXPECT_TRUE(std::holds_alternative<std::string>(encode_command({FollowWaypoints{}, false}, 1)));
}

TEST(CanCatalog, StateFeedbackRoundTrips) {
  MachineState s;
  s.x = 31.234;
  s.y = -7.5;
  s.yaw = 1.25;
  s.joints = {0.5, -0.3, 1.0, -1.5};
  s.vessel_angle = 0.8;
  s.bucket_soil_m3 = 0.75;
  s.bed_soil_m3 = 4.25;
  s.faults = {17, 4242};
  MachineState back;
  for (const WireMessage& m : encode_state(s)) EXPECT_TRUE(apply_state(*m.spec, m.bytes, back));
  EXPECT_NEAR(back.x, 31.234, 1e-9);
  EXPECT_NEAR(back.y, -7.5, 1e-9);
  EXPECT_NEAR(back.yaw, 1.25, 1e-9);
  EXPECT_NEAR(back.joints.bucket, -1.5, 1e-9);
  EXPECT_NEAR(back.bed_soil_m3, 4.25, 1e-9);
  EXPECT_EQ(back.faults, (std::vector<std::uint16_t>{17, 4242}));
}

TEST(CanCatalog, ABadDbcLineIsNamed) {
  const DbcParse p = parse_dbc(
      "VERSION \"x\"\n\nBO_ 2147549184 A: 8 CONTROLLER\n SG_ a : 0|8@0+ (1,0) [0|255] \"\" M\n"
      " SG_ b : 60|8@1+ (1,0) [0|255] \"\" M\nsomething else\n");
  EXPECT_FALSE(p.catalog);
  ASSERT_EQ(p.errors.size(), 3u);
  EXPECT_THAT(p.errors[0], HasSubstr("line 4: signal a: big-endian"));
  EXPECT_THAT(p.errors[1], HasSubstr("line 5: signal b ends past the 8 bytes of A"));
  EXPECT_THAT(p.errors[2], HasSubstr("line 6: not a line"));
}

}  // namespace
}  // namespace tandem::hal::can
