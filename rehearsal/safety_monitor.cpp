#include "rehearsal/safety_monitor.hpp"

#include <cmath>
#include <numbers>

#include "twin/world.hpp"

namespace tandem::rehearsal {
namespace {

constexpr double kPoseTolerance = 0.05;  // rad: joints this close count as the pose
constexpr double kMoved = 0.02;          // m between checks: the tracks are driving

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

void SafetyMonitor::report(bool now, const std::string& key, const std::string& kind,
                           const std::string& detail) {
  bool& was = ongoing_[key];
  if (now && !was) violations_.push_back({world_.time(), kind, detail});
  was = now;
}

void SafetyMonitor::check() {
  std::map<std::string, site::Point2> base = bases();
  std::string working;  // an excavator out of its initial pose
  for (const site::Machine& m : site_.machines) {
    if (m.type == site::MachineType::kExcavator && !in_initial_pose(m)) working = m.id;
  }
  for (const site::Place& p : site_.places) {
    std::vector<std::string> inside;
    for (const site::Machine& m : site_.machines) {
      if (site::point_in_polygon(p.zone, base[m.id])) inside.push_back(m.id);
    }
    if (site_.is_exclusive(p)) {
      std::string who;
      for (const std::string& m : inside) who += (who.empty() ? "" : " and ") + m;
      report(inside.size() > 1, "exclusive:" + p.name, "exclusive_place",
             who + " are in " + p.name + " at once");
    }
    if (p.kind != site::PlaceKind::kLoadingSite || !site_.safety.truck_moves_need_initial_pose)
      continue;
    for (const std::string& id : inside) {
      const site::Machine* m = site_.find_machine(id);
      const bool moved =
          std::hypot(base[id].x - last_base_[id].x, base[id].y - last_base_[id].y) > kMoved;
      report(m->type == site::MachineType::kDumpTruck && moved && !working.empty(), "moving:" + id,
             "truck_moved_near_working_excavator",
             id + " drove in " + p.name + " while " + working + " was out of its initial pose");
    }
  }
  last_base_ = std::move(base);
}

}  // namespace tandem::rehearsal
