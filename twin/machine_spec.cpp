#include "twin/machine_spec.hpp"

#include <cmath>

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

namespace tandem::twin {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw ModelError(file.string() + ": " + what);
}

std::array<double, 3> to_array(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::array<double, 3> rpy_of(const urdf::Rotation& r) {
  std::array<double, 3> out{};
  r.getRPY(out[0], out[1], out[2]);
  return out;
}

// Parents before children, so that link poses can be computed in one pass.
void add_joints_below(const urdf::ModelInterface& model, const std::string& link, Chain& chain) {
  for (const auto& [name, joint] : model.joints_) {
    if (joint->parent_link_name != link) continue;
    JointFrame f;
    f.name = name;
    f.parent = joint->parent_link_name;
    f.child = joint->child_link_name;
    f.fixed = joint->type == urdf::Joint::FIXED;
    f.xyz = to_array(joint->parent_to_joint_origin_transform.position);
    f.rpy = rpy_of(joint->parent_to_joint_origin_transform.rotation);
    f.axis = to_array(joint->axis);
    chain.joints.push_back(f);
    add_joints_below(model, f.child, chain);
  }
}

Chain read_chain(const urdf::ModelInterface& model) {
  Chain chain;
  chain.root = model.getRoot()->name;
  add_joints_below(model, chain.root, chain);
  for (const auto& [name, link] : model.links_) {
    LinkGeometry g{name, {}};
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::BOX) continue;
      const auto& box = static_cast<const urdf::Box&>(*c->geometry);
      g.boxes.push_back(
          {to_array(box.dim), to_array(c->origin.position), rpy_of(c->origin.rotation)});
    }
    chain.links.push_back(std::move(g));
  }
  return chain;
}

struct Loaded {
  urdf::ModelInterfaceSharedPtr model;
  tinyxml2::XMLDocument xml;
  const tinyxml2::XMLElement* tandem = nullptr;
};

// tinyxml2 first, for a located syntax error; then urdfdom for the model.
void load(const std::filesystem::path& file, const char* type, Loaded& out) {
  if (out.xml.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) {
    fail(file, out.xml.ErrorLineNum() > 0
                   ? "line " + std::to_string(out.xml.ErrorLineNum()) + ": " + out.xml.ErrorStr()
                   : std::string("cannot read the URDF file"));
  }
  const tinyxml2::XMLElement* robot = out.xml.FirstChildElement("robot");
  if (robot == nullptr) fail(file, "no <robot> element");
  out.tandem = robot->FirstChildElement("tandem");
  if (out.tandem == nullptr) fail(file, "no <tandem> element with the machine's parameters");
  const char* t = out.tandem->Attribute("type");
  if (t == nullptr || std::string(t) != type) {
    fail(file, std::string("<tandem type> must be \"") + type + "\" for this machine");
  }
  out.model = urdf::parseURDFFile(file.string());
  if (!out.model) fail(file, "urdfdom rejected the model (its messages are above)");
}

const urdf::Joint& joint(const std::filesystem::path& file, const urdf::ModelInterface& m,
                         const std::string& name) {
  auto j = m.getJoint(name);
  if (!j) fail(file, "missing joint '" + name + "'");
  return *j;
}

// An attribute that must be a finite number (`positive`: and above zero).
double attribute(const std::filesystem::path& file, const tinyxml2::XMLElement& e, const char* name,
                 bool positive) {
  double v = 0;
  if (e.QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v) ||
      (positive && !(v > 0))) {
    fail(file, "line " + std::to_string(e.GetLineNum()) + ": <" + e.Name() + "> needs a " +
                   (positive ? "positive " : "number ") + name);
  }
  return v;
}

double positive_attribute(const std::filesystem::path& file, const tinyxml2::XMLElement& e,
                          const char* name) {
  return attribute(file, e, name, true);
}

AxisLimits axis_limits(const std::filesystem::path& file, const urdf::ModelInterface& m,
                       const tinyxml2::XMLElement& tandem, const std::string& name) {
  const urdf::Joint& j = joint(file, m, name);
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS) {
    fail(file, "joint '" + name + "' must be revolute or continuous");
  }
  if (!j.limits || !(j.limits->velocity > 0))
    fail(file, "joint '" + name + "' needs a velocity limit");
  AxisLimits out;
  if (j.type == urdf::Joint::REVOLUTE) {
    if (!(j.limits->upper > j.limits->lower)) fail(file, "joint '" + name + "': upper <= lower");
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
  }
  out.max_velocity = j.limits->velocity;
  for (auto* a = tandem.FirstChildElement("actuator"); a; a = a->NextSiblingElement("actuator")) {
    const char* jn = a->Attribute("joint");
    if (jn != nullptr && name == jn)
      out.max_acceleration = positive_attribute(file, *a, "max_acceleration");
  }
  if (out.max_acceleration <= 0) {
    fail(file, "no <tandem><actuator joint=\"" + name + "\" max_acceleration=...>");
  }
  return out;
}

TrackLimits track_limits(const std::filesystem::path& file, const tinyxml2::XMLElement& tandem) {
  const tinyxml2::XMLElement* t = tandem.FirstChildElement("tracks");
  if (t == nullptr) fail(file, "no <tandem><tracks> element");
  return {positive_attribute(file, *t, "max_speed"),
          positive_attribute(file, *t, "max_acceleration"),
          positive_attribute(file, *t, "max_yaw_rate"),
          positive_attribute(file, *t, "max_yaw_acceleration"),
          positive_attribute(file, *t, "length_m"),
          positive_attribute(file, *t, "width_m"),
          positive_attribute(file, *t, "max_grade"),
          positive_attribute(file, *t, "max_step_m")};
}

DigParams dig_params(const std::filesystem::path& file, const tinyxml2::XMLElement& tandem) {
  const tinyxml2::XMLElement* d = tandem.FirstChildElement("dig");
  if (d == nullptr) fail(file, "no <tandem><dig> element with the dig motion's parameters");
  DigParams p;
  p.open_angle = attribute(file, *d, "open_angle", false);
  p.hold_angle = attribute(file, *d, "hold_angle", false);
  p.drag_end_angle = attribute(file, *d, "drag_end_angle", false);
  p.lifted_angle = attribute(file, *d, "lifted_angle", false);
  p.clearance_m = positive_attribute(file, *d, "clearance_m");
  p.lift_height_m = positive_attribute(file, *d, "lift_height_m");
  p.min_radius_m = positive_attribute(file, *d, "min_radius_m");
  p.dig_speed = positive_attribute(file, *d, "dig_speed");
  p.move_speed = positive_attribute(file, *d, "move_speed");
  p.full_share = positive_attribute(file, *d, "full_share");
  const std::string at = "line " + std::to_string(d->GetLineNum()) + ": <dig> ";
  if (!(p.hold_angle > p.open_angle))
    fail(file, at + "hold_angle must be above open_angle (the bucket curls to hold)");
  if (p.full_share > 1) fail(file, at + "full_share is a share of the capacity, at most 1");
  return p;
}

// The planar kinematics assume each link's next joint lies on its x axis, unturned.
double along_x(const std::filesystem::path& file, const urdf::Joint& j) {
  const auto& o = j.parent_to_joint_origin_transform;
  double r = 0, p = 0, y = 0;
  o.rotation.getRPY(r, p, y);
  if (std::abs(o.position.y) > 1e-9 || std::abs(o.position.z) > 1e-9 ||
      std::abs(r) + std::abs(p) + std::abs(y) > 1e-9 || !(o.position.x > 0)) {
    fail(file, "joint '" + j.name + "' must sit on its parent link's +x axis, unrotated");
  }
  return o.position.x;
}

void expect_axis(const std::filesystem::path& file, const urdf::Joint& j, double x, double y,
                 double z) {
  if (std::abs(j.axis.x - x) > 1e-9 || std::abs(j.axis.y - y) > 1e-9 ||
      std::abs(j.axis.z - z) > 1e-9) {
    fail(file, "joint '" + j.name + "' must turn about axis " +
                   std::to_string(static_cast<int>(x)) + " " + std::to_string(static_cast<int>(y)) +
                   " " + std::to_string(static_cast<int>(z)) +
                   " (the site files' joint conventions)");
  }
}

}  // namespace

ExcavatorSpec load_excavator(const std::filesystem::path& urdf) {
  Loaded in;
  load(urdf, "excavator", in);
  const urdf::ModelInterface& m = *in.model;
  ExcavatorSpec s;
  s.file = urdf;
  s.chain = read_chain(m);
  const urdf::Joint& swing = joint(urdf, m, "swing_joint");
  const urdf::Joint& boom = joint(urdf, m, "boom_joint");
  expect_axis(urdf, swing, 0, 0, 1);
  expect_axis(urdf, boom, 0, -1, 0);
  expect_axis(urdf, joint(urdf, m, "arm_joint"), 0, 1, 0);
  expect_axis(urdf, joint(urdf, m, "bucket_joint"), 0, 1, 0);
  if (boom.parent_link_name != swing.child_link_name) {
    fail(urdf, "boom_joint must hang from the link swing_joint turns");
  }
  s.foot_forward = boom.parent_to_joint_origin_transform.position.x;
  s.foot_height = swing.parent_to_joint_origin_transform.position.z +
                  boom.parent_to_joint_origin_transform.position.z;
  s.boom = along_x(urdf, joint(urdf, m, "arm_joint"));
  s.arm = along_x(urdf, joint(urdf, m, "bucket_joint"));
  s.bucket = along_x(urdf, joint(urdf, m, "bucket_tip_joint"));
  s.swing = axis_limits(urdf, m, *in.tandem, "swing_joint");
  s.boom_joint = axis_limits(urdf, m, *in.tandem, "boom_joint");
  s.arm_joint = axis_limits(urdf, m, *in.tandem, "arm_joint");
  s.bucket_joint = axis_limits(urdf, m, *in.tandem, "bucket_joint");
  s.tracks = track_limits(urdf, *in.tandem);
  s.bucket_capacity_m3 = positive_attribute(urdf, *in.tandem, "bucket_capacity_m3");
  s.dig = dig_params(urdf, *in.tandem);
  s.bucket_width_m = positive_attribute(urdf, *in.tandem, "bucket_width_m");
  s.dig_stroke_m = positive_attribute(urdf, *in.tandem, "dig_stroke_m");
  return s;
}

CarrierSpec load_carrier(const std::filesystem::path& urdf) {
  Loaded in;
  load(urdf, "carrier", in);
  const urdf::ModelInterface& m = *in.model;
  CarrierSpec s;
  s.file = urdf;
  s.chain = read_chain(m);
  const urdf::Joint& swing = joint(urdf, m, "swing_joint");
  const urdf::Joint& vessel = joint(urdf, m, "vessel_joint");
  expect_axis(urdf, swing, 0, 0, 1);
  expect_axis(urdf, vessel, 0, -1, 0);
  s.swing = axis_limits(urdf, m, *in.tandem, "swing_joint");
  s.vessel = axis_limits(urdf, m, *in.tandem, "vessel_joint");
  s.tracks = track_limits(urdf, *in.tandem);
  s.payload_kg = positive_attribute(urdf, *in.tandem, "payload_kg");
  if (const tinyxml2::XMLElement* t = in.tandem->FirstChildElement("tracks");
      t != nullptr && t->Attribute("loaded_max_speed") != nullptr) {
    s.loaded_max_speed = positive_attribute(urdf, *t, "loaded_max_speed");
    if (s.loaded_max_speed > s.tracks.max_speed) {
      fail(urdf, "line " + std::to_string(t->GetLineNum()) +
                     ": <tracks> loaded_max_speed is above max_speed: a load does not speed "
                     "a carrier up");
    }
  }
  s.bed_length_m = positive_attribute(urdf, *in.tandem, "bed_length_m");
  s.bed_width_m = positive_attribute(urdf, *in.tandem, "bed_width_m");
  s.bed_wall_m = positive_attribute(urdf, *in.tandem, "bed_wall_m");
  // The vessel hinge is at the rear of the bed floor.
  s.bed_floor_height_m = swing.parent_to_joint_origin_transform.position.z +
                         vessel.parent_to_joint_origin_transform.position.z;
  s.bed_centre_forward_m = vessel.parent_to_joint_origin_transform.position.x + s.bed_length_m / 2;
  return s;
}

}  // namespace tandem::twin
