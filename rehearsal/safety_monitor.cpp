#include "rehearsal/safety_monitor.hpp"

#include <cmath>
#include <numbers>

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
  for (const site::Machine& m : site_.machines) last_base_[m.id] = world_.machine_base(m.id);
}

bool SafetyMonitor::in_initial_pose(const site::Machine& excavator) const {
  const auto role = excavator.records.find("initial_pose");
  if (role == excavator.records.end()) return true;  // nothing to compare with
  const site::Record* r = site_.find_record(excavator.model_name, role->second);
  const auto* pose = r ? std::get_if<site::JointPose>(&r->value) : nullptr;
  if (pose == nullptr) return true;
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
  std::map<std::string, twin::Base> base;
  for (const site::Machine& m : site_.machines) base[m.id] = world_.machine_base(m.id);
  for (const site::Place& p : site_.places) {
    std::vector<std::string> inside;
    for (const site::Machine& m : site_.machines) {
      if (site::point_in_polygon(p.zone, {base[m.id].x, base[m.id].y})) inside.push_back(m.id);
    }
    if (site_.is_exclusive(p)) {
      std::string who;
      for (const std::string& m : inside) who += (who.empty() ? "" : " and ") + m;
      report(inside.size() > 1, "exclusive:" + p.name, "exclusive_place",
             who + " are in " + p.name + " at once");
    }
    if (p.kind != site::PlaceKind::kLoadingSite || !site_.safety.truck_moves_need_initial_pose)
      continue;
    std::string working;
    for (const site::Machine& m : site_.machines) {
      if (m.type == site::MachineType::kExcavator && !in_initial_pose(m)) working = m.id;
    }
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
