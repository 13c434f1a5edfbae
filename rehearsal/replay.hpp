#pragma once
// What a rehearsal keeps so that it can be watched afterwards without simulating it
// again: every machine's base and joints a few times a second, and the ground on a
// coarse grid as it started and in patches where it changed since. The renderer poses
// its meshes and builds its terrain from this alone (replay.json beside result.json).
// The data and its file only: replay_recorder.hpp samples a running twin into it.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tandem::rehearsal {

/// One machine at one time, as the twin had it.
struct PoseSample {
  double time = 0;
  double x = 0, y = 0, z = 0, yaw = 0;
  double pitch = 0, roll = 0;  ///< rad; the base's tilt on the ground (front up, left side up)
  double swing = 0, boom = 0, arm = 0, bucket = 0;  ///< rad; an excavator's joints
  double vessel = 0;                                ///< rad; a carrier's bed tilt
  double bucket_soil_m3 = 0, bed_soil_m3 = 0;
};

/// Heights of a window of the coarse grid, cells [i0, i0 + nx) x [j0, j0 + ny), row-major.
struct TerrainPatch {
  double time = 0;
  int i0 = 0, j0 = 0, nx = 0, ny = 0;
  std::vector<float> heights;
};

struct Replay {
  /// The coarse grid: cell (i, j) has its corner at (x0 + i * cell_m, y0 + j * cell_m).
  double x0 = 0, y0 = 0, cell_m = 0;
  int nx = 0, ny = 0;
  std::vector<float> initial;  ///< heights at the start, row-major, x fastest
  std::vector<TerrainPatch> patches;
  std::map<std::string, std::vector<PoseSample>> poses;  ///< per machine, by time
  double end_time = 0;

  /// The ground at `time`: the initial heights with every patch up to then applied.
  [[nodiscard]] std::vector<float> terrain_at(double time) const;
  /// A machine at `time`, between the two samples around it; the first or last
  /// sample outside them. Throws std::out_of_range for a machine it has no samples of.
  [[nodiscard]] PoseSample pose_at(const std::string& machine, double time) const;

  [[nodiscard]] nlohmann::json to_json() const;
  /// Throws std::runtime_error naming the field that is missing or malformed.
  [[nodiscard]] static Replay from_json(const nlohmann::json& j);
};

}  // namespace tandem::rehearsal
