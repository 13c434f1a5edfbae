#include "hal/can/messages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hal/can/frame.hpp"
#include "hal/can/multi_frame.hpp"

namespace tandem::hal::can {
namespace {

constexpr std::size_t kHeaderWaypoints = 3;  // FOLLOW_WAYPOINTS: command_id, plan_only, count
constexpr std::size_t kReasonHeader = 1;     // COMMAND_REASON: command_id
constexpr std::size_t kMaxReasonText = 200;

double yaw_of(const Pose3& p) {
  return std::atan2(2 * (p.qw * p.qz + p.qx * p.qy), 1 - 2 * (p.qy * p.qy + p.qz * p.qz));
}

// A message of the catalog with `values` packed, or the codec's error.
std::variant<WireMessage, std::string> packed(std::string_view name, const SignalValues& values) {
  WireMessage m{&message_named(name), {}};
  if (auto error = pack(*m.spec, values, m.bytes)) return *error;
  return m;
}

WireMessage packed_or_throw(std::string_view name, const SignalValues& values) {
  auto m = packed(name, values);
  if (auto* error = std::get_if<std::string>(&m)) throw std::logic_error(*error);
  return std::get<WireMessage>(std::move(m));
}

double clamped(const DbcMessage& m, const char* signal, double value) {
  const DbcSignal* s = m.signal(signal);
  if (!std::isfinite(value)) return 0;
  return std::clamp(value, s->minimum, s->maximum);
}

double get(const SignalValues& v, const char* name) {
  const auto it = v.find(name);
  return it == v.end() ? 0.0 : it->second;
}

std::uint8_t byte_of(const SignalValues& v, const char* name) {
  return static_cast<std::uint8_t>(std::lround(get(v, name)));
}

}  // namespace

const DbcMessage& message_named(std::string_view name) {
  const DbcMessage* m = protocol().message(name);
  if (m == nullptr) throw std::logic_error("the CAN catalog has no message " + std::string(name));
  return *m;
}

std::uint8_t pdu_format_of(const DbcMessage& m) { return decode_id(m.id).pdu_format; }
std::uint8_t priority_of(const DbcMessage& m) { return decode_id(m.id).priority; }

const DbcMessage* message_with_pdu_format(std::uint8_t pdu_format) {
  for (const DbcMessage& m : protocol().messages) {
    // WAYPOINT is a record inside FOLLOW_WAYPOINTS, not a message of its own.
    if (pdu_format_of(m) == pdu_format && m.name != "WAYPOINT") return &m;
  }
  return nullptr;
}

std::variant<WireMessage, std::string> encode_command(const Command& command,
                                                      std::uint8_t command_id) {
  const double plan = command.plan_only ? 1 : 0;
  const double id = command_id;
  struct Visitor {
    double id, plan;
    std::variant<WireMessage, std::string> operator()(const ChangePose& c) const {
      return packed("CHANGE_POSE", {{"command_id", id},
                                    {"plan_only", plan},
                                    {"swing", c.targets.swing},
                                    {"boom", c.targets.boom},
                                    {"arm", c.targets.arm},
                                    {"bucket", c.targets.bucket}});
    }
    std::variant<WireMessage, std::string> operator()(const Excavate& c) const {
      return packed("EXCAVATE", {{"command_id", id},
                                 {"plan_only", plan},
                                 {"has_end", c.theta_end_w ? 1.0 : 0.0},
                                 {"x", c.x},
                                 {"y", c.y},
                                 {"z", c.z},
                                 {"theta_w", c.theta_w},
                                 {"stroke", c.stroke_m},
                                 {"theta_end_w", c.theta_end_w.value_or(0)},
                                 {"search", c.search_m}});
    }
    std::variant<WireMessage, std::string> operator()(const ReleaseBucket& c) const {
      return packed("RELEASE_BUCKET",
                    {{"command_id", id}, {"plan_only", plan}, {"angle", c.bucket_angle}});
    }
    std::variant<WireMessage, std::string> operator()(const FollowWaypoints& c) const {
      const DbcMessage& record = message_named("WAYPOINT");
      const std::size_t most =
          (kMaxMessageBytes - kHeaderWaypoints - 2) / static_cast<std::size_t>(record.size);
      if (c.waypoints.empty() || c.waypoints.size() > most)
        return "FOLLOW_WAYPOINTS: " + std::to_string(c.waypoints.size()) +
               " waypoints (the wire carries 1 to " + std::to_string(most) + ")";
      auto header =
          packed("FOLLOW_WAYPOINTS", {{"command_id", id},
                                      {"plan_only", plan},
                                      {"count", static_cast<double>(c.waypoints.size())}});
      if (auto* error = std::get_if<std::string>(&header)) return *error;
      WireMessage m = std::get<WireMessage>(std::move(header));
      m.bytes.resize(kHeaderWaypoints);
      for (std::size_t k = 0; k < c.waypoints.size(); ++k) {
        const Pose3& p = c.waypoints[k];
        const std::size_t at = kHeaderWaypoints + k * static_cast<std::size_t>(record.size);
        m.bytes.resize(at + static_cast<std::size_t>(record.size), 0);
        for (const auto& [name, value] :
             SignalValues{{"x", p.x}, {"y", p.y}, {"z", p.z}, {"yaw", yaw_of(p)}}) {
          if (auto e = pack_signal(*record.signal(name), value, m.bytes, at))
            return "waypoint " + std::to_string(k + 1) + ": " + *e;
        }
      }
      m.bytes.resize(m.bytes.size() + 2, 0);  // counter and CRC
      return m;
    }
    std::variant<WireMessage, std::string> operator()(const Swing& c) const {
      return packed("SWING", {{"command_id", id}, {"plan_only", plan}, {"angle", c.angle}});
    }
    std::variant<WireMessage, std::string> operator()(const SetVesselAngle& c) const {
      return packed("SET_VESSEL_ANGLE",
                    {{"command_id", id}, {"plan_only", plan}, {"angle", c.angle}});
    }
    std::variant<WireMessage, std::string> operator()(const Stop&) const {
      return packed("STOP", {{"command_id", id}});
    }
  };
  return std::visit(Visitor{id, plan}, command.body);
}

std::variant<std::monostate, WireCommand, std::string> decode_command(
    const DbcMessage& spec, const std::vector<std::uint8_t>& bytes) {
  const std::string& name = spec.name;
  const bool motion = name == "CHANGE_POSE" || name == "EXCAVATE" || name == "RELEASE_BUCKET" ||
                      name == "FOLLOW_WAYPOINTS" || name == "SWING" || name == "SET_VESSEL_ANGLE";
  if (!motion) return std::monostate{};
  if (name != "FOLLOW_WAYPOINTS" && bytes.size() != static_cast<std::size_t>(spec.size))
    return name + ": " + std::to_string(bytes.size()) + " bytes, not " + std::to_string(spec.size);
  const SignalValues v = unpack(spec, bytes);
  WireCommand out;
  out.command_id = byte_of(v, "command_id");
  out.command.plan_only = get(v, "plan_only") != 0;
  if (name == "CHANGE_POSE") {
    out.command.body =
        ChangePose{{get(v, "swing"), get(v, "boom"), get(v, "arm"), get(v, "bucket")}};
  } else if (name == "EXCAVATE") {
    Excavate e;
    e.x = get(v, "x");
    e.y = get(v, "y");
    e.z = get(v, "z");
    e.theta_w = get(v, "theta_w");
    e.stroke_m = get(v, "stroke");
    if (get(v, "has_end") != 0) e.theta_end_w = get(v, "theta_end_w");
    e.search_m = get(v, "search");
    out.command.body = e;
  } else if (name == "RELEASE_BUCKET") {
    out.command.body = ReleaseBucket{get(v, "angle")};
  } else if (name == "SWING") {
    out.command.body = Swing{get(v, "angle")};
  } else if (name == "SET_VESSEL_ANGLE") {
    out.command.body = SetVesselAngle{get(v, "angle")};
  } else {
    const DbcMessage& record = message_named("WAYPOINT");
    const std::size_t count = byte_of(v, "count");
    const std::size_t expected =
        kHeaderWaypoints + count * static_cast<std::size_t>(record.size) + 2;
    if (count == 0 || bytes.size() != expected)
      return "FOLLOW_WAYPOINTS: " + std::to_string(count) + " waypoints in " +
             std::to_string(bytes.size()) + " bytes (expected " + std::to_string(expected) + ")";
    FollowWaypoints f;
    for (std::size_t k = 0; k < count; ++k) {
      const SignalValues w =
          unpack(record, bytes, kHeaderWaypoints + k * static_cast<std::size_t>(record.size));
      Pose3 p;
      p.x = get(w, "x");
      p.y = get(w, "y");
      p.z = get(w, "z");
      p.qz = std::sin(get(w, "yaw") / 2);
      p.qw = std::cos(get(w, "yaw") / 2);
      f.waypoints.push_back(p);
    }
    out.command.body = std::move(f);
  }
  return out;
}

WireMessage encode_stop(std::uint8_t command_id) {
  return packed_or_throw("STOP", {{"command_id", command_id}});
}

WireMessage encode_emergency_stop(std::uint8_t reason) {
  return packed_or_throw("EMERGENCY_STOP", {{"reason", reason}});
}

std::string_view to_string(EcuMode mode) {
  switch (mode) {
    case EcuMode::kActive:
      return "active";
    case EcuMode::kControllerLost:
      return "stopped: the controller fell silent";
    case EcuMode::kEmergencyStopped:
      return "emergency stopped";
  }
  return "?";
}

WireMessage encode_heartbeat(bool from_controller, std::uint8_t sequence, EcuMode mode) {
  if (from_controller) return packed_or_throw("CONTROLLER_HEARTBEAT", {{"sequence", sequence}});
  return packed_or_throw("MACHINE_HEARTBEAT",
                         {{"sequence", sequence}, {"mode", static_cast<double>(mode)}});
}

namespace {

constexpr std::pair<CommandState, std::uint8_t> kStates[] = {
    {CommandState::kRunning, 0},   {CommandState::kSucceeded, 1}, {CommandState::kFailed, 2},
    {CommandState::kCancelled, 3}, {CommandState::kRejected, 4},
};

}  // namespace

WireMessage encode_status(const StatusReport& s) {
  std::uint8_t state = 2;
  for (const auto& [hal_state, wire] : kStates) {
    if (hal_state == s.state) state = wire;
  }
  return packed_or_throw(
      "COMMAND_STATUS",
      {{"command_id", s.command_id}, {"state", state}, {"reason", static_cast<double>(s.reason)}});
}

StatusReport decode_status(const std::vector<std::uint8_t>& bytes) {
  const SignalValues v = unpack(message_named("COMMAND_STATUS"), bytes);
  StatusReport s;
  s.command_id = byte_of(v, "command_id");
  s.state = CommandState::kFailed;
  for (const auto& [hal_state, wire] : kStates) {
    if (wire == byte_of(v, "state")) s.state = hal_state;
  }
  const std::uint8_t reason = byte_of(v, "reason");
  s.reason = reason <= 4 ? static_cast<StatusReason>(reason) : StatusReason::kNone;
  return s;
}

WireMessage encode_reason(std::uint8_t command_id, const std::string& text) {
  WireMessage m = packed_or_throw("COMMAND_REASON", {{"command_id", command_id}});
  m.bytes.resize(kReasonHeader);
  const std::string shown = text.substr(0, kMaxReasonText);
  m.bytes.insert(m.bytes.end(), shown.begin(), shown.end());
  // Short texts are padded so that the message always goes as a multi-frame one.
  while (m.bytes.size() < 7) m.bytes.push_back(0);
  m.bytes.resize(m.bytes.size() + 2, 0);
  return m;
}

std::pair<std::uint8_t, std::string> decode_reason(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < kReasonHeader + 2) return {0, ""};
  std::string text(bytes.begin() + kReasonHeader, bytes.end() - 2);
  text.erase(std::find(text.begin(), text.end(), '\0'), text.end());
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return {bytes[0], text};
}

std::string reason_text(StatusReason reason) {
  switch (reason) {
    case StatusReason::kNone:
    case StatusReason::kText:
      return "";
    case StatusReason::kUnreadable:
      return "the machine could not read the command";
    case StatusReason::kEmergencyStop:
      return "emergency stop";
    case StatusReason::kControllerLost:
      return "the machine stopped: it heard nothing from its controller";
  }
  return "";
}

std::vector<WireMessage> encode_state(const MachineState& s) {
  const DbcMessage& joints = message_named("JOINT_STATES");
  const DbcMessage& tools = message_named("TOOL_STATES");
  const DbcMessage& position = message_named("BASE_POSITION");
  const DbcMessage& heading = message_named("BASE_HEADING");
  const DbcMessage& faults = message_named("FAULTS");
  const double yaw = std::remainder(s.yaw, 2 * M_PI);
  std::vector<WireMessage> out;
  out.push_back(
      packed_or_throw("JOINT_STATES", {{"swing", clamped(joints, "swing", s.joints.swing)},
                                       {"boom", clamped(joints, "boom", s.joints.boom)},
                                       {"arm", clamped(joints, "arm", s.joints.arm)}}));
  out.push_back(packed_or_throw("TOOL_STATES",
                                {{"bucket", clamped(tools, "bucket", s.joints.bucket)},
                                 {"vessel_angle", clamped(tools, "vessel_angle", s.vessel_angle)},
                                 {"swing_angle", clamped(tools, "swing_angle", s.swing_angle)}}));
  out.push_back(packed_or_throw(
      "BASE_POSITION", {{"x", clamped(position, "x", s.x)}, {"y", clamped(position, "y", s.y)}}));
  out.push_back(packed_or_throw("BASE_HEADING",
                                {{"yaw", clamped(heading, "yaw", yaw)},
                                 {"bucket_soil", clamped(heading, "bucket_soil", s.bucket_soil_m3)},
                                 {"bed_soil", clamped(heading, "bed_soil", s.bed_soil_m3)}}));
  out.push_back(packed_or_throw(
      "FAULTS", {{"count", clamped(faults, "count", static_cast<double>(s.faults.size()))},
                 {"first", s.faults.size() > 0 ? s.faults[0] : 0.0},
                 {"second", s.faults.size() > 1 ? s.faults[1] : 0.0}}));
  return out;
}

bool apply_state(const DbcMessage& spec, const std::vector<std::uint8_t>& bytes, MachineState& s) {
  if (bytes.size() != static_cast<std::size_t>(spec.size)) return false;
  const SignalValues v = unpack(spec, bytes);
  if (spec.name == "JOINT_STATES") {
    s.joints.swing = get(v, "swing");
    s.joints.boom = get(v, "boom");
    s.joints.arm = get(v, "arm");
  } else if (spec.name == "TOOL_STATES") {
    s.joints.bucket = get(v, "bucket");
    s.vessel_angle = get(v, "vessel_angle");
    s.swing_angle = get(v, "swing_angle");
  } else if (spec.name == "BASE_POSITION") {
    s.x = get(v, "x");
    s.y = get(v, "y");
  } else if (spec.name == "BASE_HEADING") {
    s.yaw = get(v, "yaw");
    s.bucket_soil_m3 = get(v, "bucket_soil");
    s.bed_soil_m3 = get(v, "bed_soil");
  } else if (spec.name == "FAULTS") {
    s.faults.clear();
    const int count = static_cast<int>(get(v, "count"));
    if (count > 0) s.faults.push_back(static_cast<std::uint16_t>(get(v, "first")));
    if (count > 1) s.faults.push_back(static_cast<std::uint16_t>(get(v, "second")));
  } else {
    return false;
  }
  return true;
}

WireMessage encode_sensing_flag(const SensingFlag& f) {
  return packed_or_throw("SENSING_FLAG", {{"flag", f.flag},
                                          {"value", f.value ? 1.0 : 0.0},
                                          {"age", std::clamp(f.age_s, 0.0, 65.535)}});
}

SensingFlag decode_sensing_flag(const std::vector<std::uint8_t>& bytes) {
  const SignalValues v = unpack(message_named("SENSING_FLAG"), bytes);
  return {byte_of(v, "flag"), byte_of(v, "value") != 0, v.at("age")};
}

}  // namespace tandem::hal::can
