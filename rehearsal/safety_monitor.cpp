#include "rehearsal/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "site/safety_check.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {
namespace {

constexpr double kPoseTolerance = 0.05;  // rad: joints this close count as the pose
constexpr double kMoved = 0.02;          // m between checks: the tracks are driving
constexpr double kStopRadius = 1.0;      // m from a path's end: stopped where a move ends
// A bed weighed by its loose volume is no scale: a rated payload is exceeded when the
// soil's weight passes it by more than this fraction.
constexpr double kPayloadTolerance = 0.01;

double angle_gap(double a, double b) {
  const double d = std::remainder(a - b, 2 * std::numbers::pi);
  return std::abs(d);
}

}  // namespace

SafetyMonitor::SafetyMonitor(const site::Site& site, twin::World& world)
    : site_(site), world_(world) {
  for (const site::Machine& m : site_.machines) {
    const auto role = m.records.find("initial_pose");
    if (m.type != site::MachineType::kExcavator || role == m.records.end()) continue;
    const site::Record* r = site_.find_record(m.model_name, role->second);
    if (const auto* pose = r ? std::get_if<site::JointPose>(&r->value) : nullptr)
      initial_pose_[m.id] = *pose;
  }
  for (const site::Machine& m : site_.machines) {
    stops_[m.id].push_back({m.initial_place, {m.initial_pose.x, m.initial_pose.y}});
    for (const site::Path& p : site_.paths) {
      const site::Record* r =
          p.machine == m.id ? site_.find_record(m.model_name, p.record) : nullptr;
      const auto* w = r ? std::get_if<site::Waypoints>(&r->value) : nullptr;
      if (w && w->size() > 0) stops_[m.id].push_back({p.to, {w->x.back(), w->y.back()}});
    }
  }
  last_base_ = bases();
}

std::map<std::string, site::Point2> SafetyMonitor::bases() const {
  std::map<std::string, site::Point2> out;
  for (const site::Machine& m : site_.machines) {
    const twin::Base b = world_.machine_base(m.id);
    out[m.id] = {b.x, b.y};
  }
  return out;
}

std::vector<Violation> SafetyMonitor::overloads() const {
  std::vector<Violation> out;
  const std::optional<double> density = site_.terrain.soil_density_t_m3;
  if (!density) return out;
  for (const site::Machine& m : site_.machines) {
    if (m.type != site::MachineType::kDumpTruck || !m.payload_t) continue;
    const double m3 = world_.machine(m.id).state().bed_soil_m3;
    const double t = m3 * *density;
    if (t <= *m.payload_t * (1 + kPayloadTolerance)) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%s holds %.1f t (%.2f m3 at %.2f t/m3), over its payload of %.1f t",
                  m.id.c_str(), t, m3, *density, *m.payload_t);
    out.push_back({world_.time(), "overload", buf, {m.id}});
  }
  return out;
}

bool SafetyMonitor::in_initial_pose(const site::Machine& excavator) const {
  const auto it = initial_pose_.find(excavator.id);
  if (it == initial_pose_.end()) return true;  // nothing to compare with
  const site::JointPose* pose = &it->second;
  const hal::JointTargets q = world_.machine(excavator.id).state().joints;
  return angle_gap(q.swing, pose->swing_joint) < kPoseTolerance &&
         std::abs(q.boom - pose->boom_joint) < kPoseTolerance &&
         std::abs(q.arm - pose->arm_joint) < kPoseTolerance &&
         std::abs(q.bucket - pose->bucket_joint) < kPoseTolerance;
}

bool SafetyMonitor::at_a_stop(const site::Machine& m, const site::Place& place,
                              site::Point2 at) const {
  const auto it = stops_.find(m.id);
  if (it == stops_.end()) return false;
  return std::any_of(it->second.begin(), it->second.end(), [&](const auto& stop) {
    return stop.first == place.name &&
           std::hypot(stop.second.x - at.x, stop.second.y - at.y) < kStopRadius;
  });
}

void SafetyMonitor::check() {
  std::map<std::string, site::Point2> base = bases();
  std::vector<site::MachineSituation> situations;
  for (const site::Machine& m : site_.machines) {
    site::MachineSituation& at = situations.emplace_back();
    at.machine = &m;
    at.in_initial_pose = m.type != site::MachineType::kExcavator || in_initial_pose(m);
    const site::Point2 xy = base[m.id];
    const bool moved = std::hypot(xy.x - last_base_[m.id].x, xy.y - last_base_[m.id].y) > kMoved;
    for (const site::Place& p : site_.places) {
      if (!site::point_in_polygon(p.zone, xy)) continue;
      at.occupies.push_back(&p);
      if (moved && at.drive == site::Drive::kNone) {
        at.drive = site::Drive::kWithin;
        at.drive_place = &p;
      } else if (!moved && !at.stopped_short_in && !at_a_stop(m, p, xy)) {
        at.stopped_short_in = &p;
      }
    }
  }
  std::set<std::string> now;
  for (site::SafetyFinding& f : site::check_safety(site_, situations)) {
    if (!ongoing_.count(f.key))
      violations_.push_back({world_.time(), f.rule, std::move(f.message), f.machines});
    now.insert(f.key);
  }
  for (Violation& v : overloads()) {
    const std::string key = "overload/" + v.machines.front();
    if (!ongoing_.count(key)) violations_.push_back(std::move(v));
    now.insert(key);
  }
  ongoing_ = std::move(now);
  last_base_ = std::move(base);
}

}  // namespace tandem::rehearsal
