#include "rehearsal/replay_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::rehearsal {

ReplayRecorder::ReplayRecorder(twin::World& world, const site::Site& site, double pose_period_s,
                               double terrain_period_s, double cell_m)
    : world_(world), pose_period_(pose_period_s), terrain_period_(terrain_period_s) {
  for (const site::Machine& m : site.machines) machines_.push_back(m.id);
  const terrain::Heightfield& g = world_.ground();
  factor_ = std::max(1, static_cast<int>(std::lround(cell_m / g.cell_size())));
  replay_.cell_m = g.cell_size() * factor_;
  replay_.x0 = g.cell_x(0) - g.cell_size() / 2;
  replay_.y0 = g.cell_y(0) - g.cell_size() / 2;
  replay_.nx = (g.nx() + factor_ - 1) / factor_;
  replay_.ny = (g.ny() + factor_ - 1) / factor_;
  replay_.initial.resize(static_cast<std::size_t>(replay_.nx) *
                         static_cast<std::size_t>(replay_.ny));
  for (int j = 0; j < replay_.ny; ++j) {
    for (int i = 0; i < replay_.nx; ++i)
      replay_.initial[static_cast<std::size_t>(j * replay_.nx + i)] = coarse_height(i, j);
  }
  serial_ = g.serial();
  sample_poses();
  next_pose_ = world_.time() + pose_period_;
  next_terrain_ = world_.time() + terrain_period_;
}

float ReplayRecorder::coarse_height(int i, int j) const {
  const terrain::Heightfield& g = world_.ground();
  double sum = 0;
  int n = 0;
  for (int b = j * factor_; b < std::min(g.ny(), (j + 1) * factor_); ++b) {
    for (int a = i * factor_; a < std::min(g.nx(), (i + 1) * factor_); ++a) {
      sum += g.height(a, b);
      ++n;
    }
  }
  return static_cast<float>(n > 0 ? sum / n : 0.0);
}

void ReplayRecorder::sample() {
  const double t = world_.time();
  if (t + 1e-9 >= next_pose_) {
    sample_poses();
    next_pose_ += pose_period_;
  }
  if (t + 1e-9 >= next_terrain_) {
    sample_terrain(false);
    next_terrain_ += terrain_period_;
  }
}

void ReplayRecorder::sample_poses() {
  for (const std::string& id : machines_) {
    const hal::MachineState s = world_.machine(id).state();
    const twin::Base b = world_.machine_base(id);
    PoseSample p;
    p.time = world_.time();
    p.x = b.x;
    p.y = b.y;
    p.z = b.z;
    p.yaw = b.yaw;
    p.pitch = b.pitch;
    p.roll = b.roll;
    p.swing = s.swing_angle;
    p.boom = s.joints.boom;
    p.arm = s.joints.arm;
    p.bucket = s.joints.bucket;
    p.vessel = s.vessel_angle;
    p.bucket_soil_m3 = s.bucket_soil_m3;
    p.bed_soil_m3 = s.bed_soil_m3;
    replay_.poses[id].push_back(p);
  }
}

void ReplayRecorder::sample_terrain(bool force) {
  const terrain::Heightfield& g = world_.ground();
  if (g.serial() == serial_ && !force) return;
  const std::optional<terrain::CellWindow> changed = g.changed_since(serial_);
  serial_ = g.serial();
  terrain::CellWindow fine = changed ? *changed : terrain::CellWindow{0, 0, g.nx(), g.ny()};
  if (fine.empty()) return;
  TerrainPatch p;
  p.time = world_.time();
  p.i0 = fine.i0 / factor_;
  p.j0 = fine.j0 / factor_;
  p.nx = (fine.i1 + factor_ - 1) / factor_ - p.i0;
  p.ny = (fine.j1 + factor_ - 1) / factor_ - p.j0;
  p.heights.reserve(static_cast<std::size_t>(p.nx) * static_cast<std::size_t>(p.ny));
  for (int j = p.j0; j < p.j0 + p.ny; ++j) {
    for (int i = p.i0; i < p.i0 + p.nx; ++i) p.heights.push_back(coarse_height(i, j));
  }
  replay_.patches.push_back(std::move(p));
}

Replay ReplayRecorder::finish() {
  sample_poses();
  sample_terrain(false);
  replay_.end_time = world_.time();
  return std::move(replay_);
}

}  // namespace tandem::rehearsal
