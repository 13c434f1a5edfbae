#include "rehearsal/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tandem::rehearsal {

std::vector<float> Replay::terrain_at(double time) const {
  std::vector<float> h = initial;
  for (const TerrainPatch& p : patches) {
    if (p.time > time + 1e-9) break;
    for (int j = 0; j < p.ny; ++j) {
      for (int i = 0; i < p.nx; ++i) {
        h[static_cast<std::size_t>((p.j0 + j) * nx + p.i0 + i)] =
            p.heights[static_cast<std::size_t>(j * p.nx + i)];
      }
    }
  }
  return h;
}

PoseSample Replay::pose_at(const std::string& machine, double time) const {
  const auto it = poses.find(machine);
  if (it == poses.end() || it->second.empty())
    throw std::out_of_range("the replay has no poses of '" + machine + "'");
  const std::vector<PoseSample>& v = it->second;
  if (!(time > v.front().time)) return v.front();  // before the first sample, or NaN
  if (time >= v.back().time) return v.back();
  const auto after = std::lower_bound(v.begin(), v.end(), time,
                                      [](const PoseSample& p, double t) { return p.time < t; });
  const PoseSample& b = *after;
  const PoseSample& a = *(after - 1);
  const double u = b.time > a.time ? (time - a.time) / (b.time - a.time) : 0;
  const auto mix = [u](double p, double q) { return p + (q - p) * u; };
  // Yaw the short way round.
  const double dyaw = std::remainder(b.yaw - a.yaw, 2 * M_PI);
  PoseSample p;
  p.time = time;
  p.x = mix(a.x, b.x);
  p.y = mix(a.y, b.y);
  p.z = mix(a.z, b.z);
  p.yaw = a.yaw + dyaw * u;
  p.pitch = mix(a.pitch, b.pitch);
  p.roll = mix(a.roll, b.roll);
  p.swing = a.swing + std::remainder(b.swing - a.swing, 2 * M_PI) * u;
  p.boom = mix(a.boom, b.boom);
  p.arm = mix(a.arm, b.arm);
  p.bucket = mix(a.bucket, b.bucket);
  p.vessel = mix(a.vessel, b.vessel);
  p.bucket_soil_m3 = mix(a.bucket_soil_m3, b.bucket_soil_m3);
  p.bed_soil_m3 = mix(a.bed_soil_m3, b.bed_soil_m3);
  return p;
}

namespace {

// Heights in millimetres: a tenth of the size in JSON, and finer than any cell.
nlohmann::json millimetres(const std::vector<float>& h) {
  std::vector<long> mm(h.size());
  std::transform(h.begin(), h.end(), mm.begin(),
                 [](float v) { return std::lround(static_cast<double>(v) * 1000); });
  return mm;
}

std::vector<float> from_millimetres(const nlohmann::json& j, std::size_t n,
                                    const std::string& what) {
  if (!j.is_array() || j.size() != n)
    throw std::runtime_error(what + ": expected " + std::to_string(n) + " heights");
  std::vector<float> h;
  h.reserve(n);
  for (const nlohmann::json& v : j) {
    if (!v.is_number()) throw std::runtime_error(what + ": a height is not a number");
    const double mm = v.get<double>();
    if (!std::isfinite(mm) || std::abs(mm) > 1e6)
      throw std::runtime_error(what + ": a height is out of range (over 1 km)");
    h.push_back(static_cast<float>(mm / 1000));
  }
  return h;
}

const char* const kPoseFields[] = {"t",
                                   "x",
                                   "y",
                                   "z",
                                   "yaw",
                                   "swing",
                                   "boom",
                                   "arm",
                                   "bucket",
                                   "vessel",
                                   "bucket_soil_m3",
                                   "bed_soil_m3",
                                   "pitch",
                                   "roll"};
// Fields after these may be missing (replays written before the base tilted): 0.
constexpr std::size_t kRequiredPoseFields = 12;

double* pose_field(PoseSample& p, std::size_t k) {
  double* fields[] = {&p.time,           &p.x,           &p.y,     &p.z,      &p.yaw,
                      &p.swing,          &p.boom,        &p.arm,   &p.bucket, &p.vessel,
                      &p.bucket_soil_m3, &p.bed_soil_m3, &p.pitch, &p.roll};
  return fields[k];
}

constexpr std::size_t kPoseFieldCount = sizeof kPoseFields / sizeof kPoseFields[0];

}  // namespace

nlohmann::json Replay::to_json() const {
  nlohmann::json machines = nlohmann::json::object();
  for (const auto& [id, samples] : poses) {
    nlohmann::json m = nlohmann::json::object();
    for (std::size_t k = 0; k < kPoseFieldCount; ++k) {
      std::vector<double> column;
      column.reserve(samples.size());
      for (PoseSample p : samples) column.push_back(std::round(*pose_field(p, k) * 1e4) / 1e4);
      m[kPoseFields[k]] = column;
    }
    machines[id] = m;
  }
  nlohmann::json patch_list = nlohmann::json::array();
  for (const TerrainPatch& p : patches) {
    patch_list.push_back({{"t", p.time},
                          {"i0", p.i0},
                          {"j0", p.j0},
                          {"nx", p.nx},
                          {"ny", p.ny},
                          {"heights_mm", millimetres(p.heights)}});
  }
  return {{"format", "tandem replay 1"},
          {"end_time_s", end_time},
          {"terrain",
           {{"x0", x0},
            {"y0", y0},
            {"cell_m", cell_m},
            {"nx", nx},
            {"ny", ny},
            {"initial_mm", millimetres(initial)},
            {"patches", patch_list}}},
          {"machines", machines}};
}

Replay Replay::from_json(const nlohmann::json& j) {
  const auto need = [](const nlohmann::json& o, const char* key, const std::string& where) {
    if (!o.is_object() || !o.contains(key))
      throw std::runtime_error(where + ": missing field '" + key + "'");
    return o.at(key);
  };
  // An integer that fits an int: casting a number such as 3.7e40 would be undefined.
  const auto integer = [&](const nlohmann::json& o, const char* key, const std::string& where) {
    const nlohmann::json v = need(o, key, where);
    if (!v.is_number_integer() || v.get<long long>() < std::numeric_limits<int>::min() ||
        v.get<long long>() > std::numeric_limits<int>::max())
      throw std::runtime_error(where + "." + key + ": expected an integer, found " + v.dump());
    return static_cast<int>(v.get<long long>());
  };
  const auto format = j.is_object() ? j.find("format") : j.end();
  if (format == j.end() || !format->is_string() || *format != "tandem replay 1")
    throw std::runtime_error("not a tandem replay (field 'format' is not \"tandem replay 1\")");
  Replay r;
  try {
    r.end_time = need(j, "end_time_s", "replay").get<double>();
    if (!std::isfinite(r.end_time) || r.end_time < 0)
      throw std::runtime_error("replay: end_time_s is not a time");
    const nlohmann::json t = need(j, "terrain", "replay");
    r.x0 = need(t, "x0", "terrain").get<double>();
    r.y0 = need(t, "y0", "terrain").get<double>();
    r.cell_m = need(t, "cell_m", "terrain").get<double>();
    r.nx = integer(t, "nx", "terrain");
    r.ny = integer(t, "ny", "terrain");
    if (r.nx < 1 || r.ny < 1 || static_cast<long>(r.nx) * r.ny > 25'000'000 || !(r.cell_m > 0) ||
        !std::isfinite(r.cell_m) || !std::isfinite(r.x0) || !std::isfinite(r.y0))
      throw std::runtime_error("terrain: nx, ny, cell_m, x0 or y0 out of range");
    r.initial = from_millimetres(need(t, "initial_mm", "terrain"),
                                 static_cast<std::size_t>(r.nx) * static_cast<std::size_t>(r.ny),
                                 "terrain.initial_mm");
    const nlohmann::json list = need(t, "patches", "terrain");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string where = "terrain.patches[" + std::to_string(k) + "]";
      const nlohmann::json& pj = list[k];
      TerrainPatch p;
      p.time = need(pj, "t", where).get<double>();
      if (!std::isfinite(p.time)) throw std::runtime_error(where + ": t is not a time");
      p.i0 = integer(pj, "i0", where);
      p.j0 = integer(pj, "j0", where);
      p.nx = integer(pj, "nx", where);
      p.ny = integer(pj, "ny", where);
      if (p.i0 < 0 || p.j0 < 0 || p.nx < 0 || p.ny < 0 || p.i0 + p.nx > r.nx || p.j0 + p.ny > r.ny)
        throw std::runtime_error(where + ": the window is outside the grid");
      p.heights = from_millimetres(need(pj, "heights_mm", where),
                                   static_cast<std::size_t>(p.nx) * static_cast<std::size_t>(p.ny),
                                   where + ".heights_mm");
      r.patches.push_back(std::move(p));
    }
    const nlohmann::json machines = need(j, "machines", "replay");
    for (const auto& [id, m] : machines.items()) {
      const std::string where = "machines." + id;
      const std::size_t n = need(m, "t", where).size();
      std::vector<PoseSample> samples(n);
      for (std::size_t k = 0; k < kPoseFieldCount; ++k) {
        if (k >= kRequiredPoseFields && !m.contains(kPoseFields[k])) continue;
        const nlohmann::json column = need(m, kPoseFields[k], where);
        if (!column.is_array() || column.size() != n)
          throw std::runtime_error(where + "." + kPoseFields[k] + ": expected " +
                                   std::to_string(n) + " numbers");
        for (std::size_t s = 0; s < n; ++s) {
          const double v = column[s].get<double>();
          if (!std::isfinite(v))
            throw std::runtime_error(where + "." + kPoseFields[k] + "[" + std::to_string(s) +
                                     "]: not a finite number");
          *pose_field(samples[s], k) = v;
        }
      }
      for (std::size_t s = 1; s < n; ++s) {
        if (samples[s].time < samples[s - 1].time)
          throw std::runtime_error(where + ".t[" + std::to_string(s) + "]: times go backwards");
      }
      r.poses[id] = std::move(samples);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("replay: a field has the wrong type (") + e.what() + ")");
  }
  return r;
}

}  // namespace tandem::rehearsal
