#include "twin/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "site/polygon_cells.hpp"
#include "twin/carrier_motion.hpp"
#include "twin/collision_scene.hpp"
#include "twin/excavator_motion.hpp"
#include "twin/ground_contact.hpp"
#include "twin/world_soil.hpp"

namespace tandem::twin {
namespace {

constexpr double kGroundMin = -10, kGroundHeadroom = 15;

terrain::Heightfield make_ground(const site::Site& site) {
  const site::TerrainSpec& t = site.terrain;
  const int nx = static_cast<int>(std::lround((t.max.x - t.min.x) / t.cell_size_m));
  const int ny = static_cast<int>(std::lround((t.max.y - t.min.y) / t.cell_size_m));
  terrain::Heightfield g(t.min.x, t.min.y, nx, ny, t.cell_size_m, 0.0);
  for (const site::Pile& pile : t.piles) {
    const site::Place* place = site.find_place(pile.place);
    if (place == nullptr) continue;  // the site loader reports it
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const double r = std::hypot(g.cell_x(i) - place->pose.x, g.cell_y(j) - place->pose.y);
        if (r < pile.radius_m)
          g.set_height(i, j, g.height(i, j) + pile.height_m * (1 - r / pile.radius_m));
      }
    }
  }
  g.relax(t.repose_rad);
  return g;
}

// A machine's initial joints: its "initial_pose" record if it has one.
hal::JointTargets initial_joints(const site::Site& site, const site::Machine& m) {
  auto role = m.records.find("initial_pose");
  if (role == m.records.end()) return {};
  const site::Record* r = site.find_record(m.model_name, role->second);
  if (r == nullptr) return {};
  const auto* p = std::get_if<site::JointPose>(&r->value);
  if (p == nullptr) return {};
  return {p->swing_joint, p->boom_joint, p->arm_joint, p->bucket_joint};
}

}  // namespace

class World::Adapter final : public hal::Machine {
 public:
  Adapter(World& w, std::size_t index, std::string model)
      : w_(w), index_(index), model_(std::move(model)) {}
  const std::string& model_name() const override { return model_; }
  hal::CommandId send(const hal::Command& c) override { return w_.send(index_, c); }
  hal::CommandStatus status(hal::CommandId id) const override { return w_.status(id); }
  void cancel(hal::CommandId id) override { w_.cancel(index_, id); }
  hal::MachineState state() const override { return w_.machine_state(index_); }

 private:
  World& w_;
  std::size_t index_;
  std::string model_;
};

struct World::Entry {
  std::string id;
  std::string model;
  site::MachineType type;
  std::size_t index;  // into the excavator or carrier vectors
  int scene;
  std::unique_ptr<Adapter> adapter;
};

World::World(const site::Site& site, TwinOptions options)
    : site_(site), options_(std::move(options)), state_{0,  0, make_ground(site), {}, {}, {}, 1, {},
                                                        {}, {}} {
  if (!(options_.step_s > 0 && options_.step_s <= 0.05)) {
    throw std::invalid_argument("twin step must be in (0, 0.05] s");
  }
  if (options_.relax_every < 1 || options_.collision_every < 0) {
    throw std::invalid_argument("relax_every must be at least 1, collision_every at least 0");
  }
  for (const auto& [id, k] : options_.speed_scale) {
    if (site.find_machine(id) == nullptr)
      throw std::invalid_argument("speed scale for '" + id + "', which is no machine of the site");
    if (!(k >= 0.5 && k <= 2))
      throw std::invalid_argument("speed scale of " + id + " must be in [0.5, 2]");
  }
  state_.rng.seed(options_.seed);
  soil_ = std::make_unique<Soil>(*this);
  double top = 0;
  for (const site::Pile& p : site.terrain.piles) top = std::max(top, p.height_m);
  scene_ = std::make_unique<CollisionScene>(state_.ground, kGroundMin, top + kGroundHeadroom);
  std::map<std::string, ExcavatorSpec> excavators;
  std::map<std::string, CarrierSpec> carriers;
  for (const site::Machine& m : site.machines) {
    const std::filesystem::path urdf = options_.root / m.urdf;
    Entry e{m.id, m.model_name, m.type, 0, 0, nullptr};
    if (m.type == site::MachineType::kExcavator) {
      if (!excavators.count(m.urdf)) excavators.emplace(m.urdf, load_excavator(urdf));
      ExcavatorSpec spec = excavators.at(m.urdf);
      const double k = speed_scale(m.id);
      for (AxisLimits* a : {&spec.swing, &spec.boom_joint, &spec.arm_joint, &spec.bucket_joint})
        a->max_velocity *= k;
      spec.tracks.max_speed *= k;
      spec.tracks.max_yaw_rate *= k;
      spec.tracks.on_ground = options_.ground_contact;
      ExcavatorState s{{}, {}, {}, {}, {}, terrain::Bucket(spec.bucket_capacity_m3), {}, {}, false};
      s.tracks = {m.initial_pose.x, m.initial_pose.y, m.initial_pose.theta, 0, 0};
      const hal::JointTargets q = initial_joints(site, m);
      s.swing.position = q.swing;
      s.boom.position = q.boom;
      s.arm.position = q.arm;
      s.bucket.position = q.bucket;
      e.index = state_.excavators.size();
      e.scene = scene_->add_machine(
          m.id, spec.chain,
          {{"bucket", "cab"}, {"bucket", "base_link"}, {"bucket", "upper_body"}, {"arm", "cab"}});
      state_.excavators.push_back(std::move(s));
      excavator_specs_.push_back(spec);
    } else {
      if (!carriers.count(m.urdf)) carriers.emplace(m.urdf, load_carrier(urdf));
      CarrierSpec spec = carriers.at(m.urdf);
      const double k = speed_scale(m.id);
      for (AxisLimits* a : {&spec.swing, &spec.vessel}) a->max_velocity *= k;
      spec.tracks.max_speed *= k;
      spec.loaded_max_speed *= k;
      spec.tracks.max_yaw_rate *= k;
      spec.tracks.on_ground = options_.ground_contact;
      CarrierState s{{},
                     {},
                     {},
                     terrain::Bed(spec.bed_length_m, spec.bed_width_m, spec.bed_wall_m, 0.1,
                                  site.terrain.repose_rad),
                     {},
                     {},
                     false};
      s.tracks = {m.initial_pose.x, m.initial_pose.y, m.initial_pose.theta, 0, 0};
      e.index = state_.carriers.size();
      e.scene = scene_->add_machine(m.id, spec.chain, {});
      state_.carriers.push_back(std::move(s));
      carrier_specs_.push_back(spec);
      carrier_ids_.push_back(m.id);
    }
    e.adapter = std::make_unique<Adapter>(*this, machines_.size(), m.model_name);
    machines_.push_back(std::move(e));
  }
  // The bases rest on the ground they start on.
  for (std::size_t k = 0; k < state_.excavators.size(); ++k)
    settle(state_.excavators[k].tracks, *soil_, excavator_specs_[k].tracks);
  for (std::size_t k = 0; k < state_.carriers.size(); ++k)
    settle(state_.carriers[k].tracks, *soil_, carrier_specs_[k].tracks);
  sync_scene();
  state_.contacts.clear();
  for (auto& pair : scene_->contacts()) state_.contacts.insert(pair);
}

World::~World() = default;

hal::Machine& World::machine(std::string_view id_or_model) {
  for (Entry& e : machines_) {
    if (e.id == id_or_model || e.model == id_or_model) return *e.adapter;
  }
  throw std::out_of_range("the twin has no machine '" + std::string(id_or_model) + "'");
}

std::vector<std::string> World::machine_ids() const {
  std::vector<std::string> out;
  for (const Entry& e : machines_) out.push_back(e.id);
  return out;
}

hal::MachineState World::machine_state(std::size_t machine) const {
  const Entry& e = machines_[machine];
  hal::MachineState out;
  if (e.type == site::MachineType::kExcavator) {
    const ExcavatorState& s = state_.excavators[e.index];
    out.x = s.tracks.x;
    out.y = s.tracks.y;
    out.yaw = s.tracks.yaw;
    out.joints = joints_of(s);
    out.swing_angle = s.swing.position;
    out.bucket_soil_m3 = s.soil.volume();
  } else {
    const CarrierState& s = state_.carriers[e.index];
    out.x = s.tracks.x;
    out.y = s.tracks.y;
    out.yaw = s.tracks.yaw;
    out.swing_angle = s.swing.position;
    out.vessel_angle = s.vessel.position;
    out.bed_soil_m3 = s.bed.volume();
  }
  return out;
}

hal::CommandId World::send(std::size_t machine, const hal::Command& command) {
  const Entry& e = machines_[machine];
  const bool excavator = e.type == site::MachineType::kExcavator;
  std::optional<hal::CommandId>& active =
      excavator ? state_.excavators[e.index].command : state_.carriers[e.index].command;
  finish(active, hal::CommandState::kCancelled,
         "replaced by " + std::string(hal::command_name(command.body)));
  const hal::CommandId id = state_.next_command++;
  std::string why;
  if (excavator) {
    ExcavatorState& s = state_.excavators[e.index];
    Planned p = plan_excavator(excavator_specs_[e.index], s, command.body, *soil_);
    if (auto* m = std::get_if<ExcavatorMotion>(&p); m && !command.plan_only)
      s.motion = std::move(*m);
    if (auto* w = std::get_if<std::string>(&p)) why = *w;
  } else {
    CarrierState& s = state_.carriers[e.index];
    auto p = plan_carrier(carrier_specs_[e.index], s, command.body, *soil_);
    if (auto* m = std::get_if<CarrierMotion>(&p); m && !command.plan_only) s.motion = std::move(*m);
    if (auto* w = std::get_if<std::string>(&p)) why = *w;
  }
  if (!why.empty()) {
    state_.commands[id] = {hal::CommandState::kFailed,
                           std::string(hal::command_name(command.body)) + ": " + why};
  } else if (command.plan_only) {
    state_.commands[id] = {hal::CommandState::kSucceeded, ""};
  } else {
    state_.commands[id] = {hal::CommandState::kRunning, ""};
    active = id;
  }
  return id;
}

hal::CommandStatus World::status(hal::CommandId id) const {
  auto it = state_.commands.find(id);
  if (it == state_.commands.end()) return {hal::CommandState::kFailed, "unknown command id"};
  return it->second;
}

void World::cancel(std::size_t machine, hal::CommandId id) {
  const Entry& e = machines_[machine];
  const bool excavator = e.type == site::MachineType::kExcavator;
  std::optional<hal::CommandId>& active =
      excavator ? state_.excavators[e.index].command : state_.carriers[e.index].command;
  if (active != id) return;
  finish(active, hal::CommandState::kCancelled, "cancelled");
  // The machine brakes to rest under its limits; nothing stops in an instant.
  if (excavator) {
    state_.excavators[e.index].motion = BrakeMotion{};
  } else {
    state_.carriers[e.index].motion = BrakeMotion{};
  }
}

void World::finish(std::optional<hal::CommandId>& active, hal::CommandState st,
                   std::string reason) {
  if (!active) return;
  state_.commands[*active] = {st, std::move(reason)};
  active.reset();
}

void World::step() {
  const double dt = options_.step_s;
  for (std::size_t k = 0; k < state_.excavators.size(); ++k) {
    ExcavatorState& s = state_.excavators[k];
    std::string failure;
    const bool done = step_excavator(excavator_id(k), excavator_specs_[k], s, *soil_, dt,
                                     options_.track_slip, state_.rng, failure);
    if (!failure.empty()) {
      blocked(excavator_id(k), failure);
      finish(s.command, hal::CommandState::kFailed, failure);
      s.motion = BrakeMotion{};
    } else if (done && !std::holds_alternative<std::monostate>(s.motion)) {
      finish(s.command, hal::CommandState::kSucceeded, "");
      s.motion = std::monostate{};
    }
  }
  for (std::size_t k = 0; k < state_.carriers.size(); ++k) {
    CarrierState& s = state_.carriers[k];
    // The bed weighed at the loose soil's density (none stated: the empty speed).
    const double load = site_.terrain.soil_density_t_m3.value_or(0) * 1000 * s.bed.volume() /
                        carrier_specs_[k].payload_kg;
    std::string failure;
    const bool done = step_carrier(carrier_specs_[k], s, *soil_, dt, options_.track_slip,
                                   site_.terrain.repose_rad, load, state_.rng, failure);
    if (!failure.empty()) {
      blocked(carrier_ids_[k], failure);
      finish(s.command, hal::CommandState::kFailed, failure);
      s.motion = BrakeMotion{};
    } else if (done && !std::holds_alternative<std::monostate>(s.motion)) {
      finish(s.command, hal::CommandState::kSucceeded, "");
      s.motion = std::monostate{};
    }
  }
  ++state_.steps;
  if (!state_.ground.dirty().empty() &&
      state_.steps % static_cast<std::uint64_t>(options_.relax_every) == 0) {
    state_.ground.relax(site_.terrain.repose_rad, options_.relax_tolerance_m);
    scene_->ground_changed();
  }
  for (const Entry& e : machines_) {
    const bool excavator = e.type == site::MachineType::kExcavator;
    const TrackState& t =
        excavator ? state_.excavators[e.index].tracks : state_.carriers[e.index].tracks;
    bool& off = excavator ? state_.excavators[e.index].off_site : state_.carriers[e.index].off_site;
    const std::string why = soil_->off_site(t.x, t.y);
    if (!why.empty() && !off) state_.events.push_back({state_.time, "left_site", e.id, "", why});
    off = !why.empty();
  }
  state_.time = static_cast<double>(state_.steps) * dt;
  if (options_.collision_every > 0 &&
      state_.steps % static_cast<std::uint64_t>(options_.collision_every) == 0) {
    check_contacts();
  }
}

void World::blocked(const std::string& machine, const std::string& why) {
  // Only the ground stops tracks; other failures are the command's own.
  if (why.rfind("blocked by", 0) == 0)
    state_.events.push_back({state_.time, "blocked", machine, "", why});
}

std::string World::excavator_id(std::size_t index) const {
  for (const Entry& e : machines_) {
    if (e.type == site::MachineType::kExcavator && e.index == index) return e.id;
  }
  return "";
}

void World::run_until(double t) {
  while (state_.time < t - 1e-12) step();
}

void World::sync_scene() {
  for (const Entry& e : machines_) {
    if (e.type == site::MachineType::kExcavator) {
      const ExcavatorState& s = state_.excavators[e.index];
      scene_->set_pose(e.scene, base_of(s),
                       {{"swing_joint", s.swing.position},
                        {"boom_joint", s.boom.position},
                        {"arm_joint", s.arm.position},
                        {"bucket_joint", s.bucket.position}});
    } else {
      const CarrierState& s = state_.carriers[e.index];
      scene_->set_pose(
          e.scene,
          {s.tracks.x, s.tracks.y, s.tracks.z, s.tracks.yaw, s.tracks.pitch, s.tracks.roll},
          {{"swing_joint", s.swing.position}, {"vessel_joint", s.vessel.position}});
    }
  }
}

void World::check_contacts() {
  sync_scene();
  std::set<std::pair<std::string, std::string>> now;
  for (auto& pair : scene_->contacts()) now.insert(std::move(pair));
  for (const auto& pair : now) {
    if (state_.contacts.count(pair)) continue;
    const std::string ma = pair.first.substr(0, pair.first.find('/'));
    const std::string mb = pair.second.substr(0, pair.second.find('/'));
    state_.events.push_back(
        {state_.time, ma == mb ? "self_collision" : "collision", pair.first, pair.second, ""});
  }
  state_.contacts = std::move(now);
}

SoilAccount World::soil() const {
  SoilAccount a;
  a.ground = state_.ground.volume();
  for (const ExcavatorState& s : state_.excavators) a.buckets += s.soil.volume();
  for (const CarrierState& s : state_.carriers) a.beds += s.bed.volume();
  return a;
}

double World::ground_soil_in(std::string_view place_name) const {
  const site::Place* place = site_.find_place(place_name);
  if (place == nullptr) throw std::out_of_range("no place '" + std::string(place_name) + "'");
  const terrain::Heightfield& g = state_.ground;
  const double area = g.cell_size() * g.cell_size();
  // Only the cells over the zone's bounds (and one more on every side) can lie inside
  // it: the sum runs over those, in the same order as over the whole grid.
  const site::PolygonBounds zone = site::polygon_bounds(place->zone);
  const auto cell_index = [&](double at, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((at - origin) / g.cell_size())), 0, n - 1);
  };
  const int i0 = cell_index(zone.lo.x, g.cell_x(0), g.nx()) - 1,
            i1 = cell_index(zone.hi.x, g.cell_x(0), g.nx()) + 1;
  const int j0 = cell_index(zone.lo.y, g.cell_y(0), g.ny()) - 1,
            j1 = cell_index(zone.hi.y, g.cell_y(0), g.ny()) + 1;
  double v = 0;
  for (int j = std::max(0, j0); j <= std::min(g.ny() - 1, j1); ++j) {
    for (int i = std::max(0, i0); i <= std::min(g.nx() - 1, i1); ++i) {
      if (g.height(i, j) != 0 && site::point_in_polygon(place->zone, {g.cell_x(i), g.cell_y(j)})) {
        v += g.height(i, j) * area;
      }
    }
  }
  return v;
}

void World::restore(const WorldState& s) {
  if (s.excavators.size() != state_.excavators.size() ||
      s.carriers.size() != state_.carriers.size()) {
    throw std::invalid_argument("snapshot of a different world");
  }
  state_ = s;
  scene_->rebind_ground(state_.ground);
  sync_scene();
}

SceneView World::scene_view() {
  sync_scene();
  SceneView v;
  v.ground = &state_.ground;
  v.boxes = scene_->boxes();
  for (const Entry& e : machines_) {
    if (e.type != site::MachineType::kDumpTruck) continue;
    Frame f = scene_->link_frame(e.scene, "vessel");
    const double half = carrier_specs_[e.index].bed_length_m / 2;
    f.origin = {f.origin.x + f.axis[0].x * half, f.origin.y + f.axis[0].y * half,
                f.origin.z + f.axis[0].z * half};
    v.beds.push_back({f, &state_.carriers[e.index].bed.surface()});
  }
  return v;
}

double World::load_bed(std::string_view carrier, double m3) {
  for (const Entry& e : machines_) {
    if ((e.id != carrier && e.model != carrier) || e.type != site::MachineType::kDumpTruck)
      continue;
    const CarrierSpec& spec = carrier_specs_[e.index];
    const double radius = 0.5 * std::min(spec.bed_length_m, spec.bed_width_m);
    return state_.carriers[e.index].bed.receive(0, 0, radius, m3);
  }
  throw std::out_of_range("the twin has no dump truck '" + std::string(carrier) + "'");
}

Base World::machine_base(std::string_view id_or_model) const {
  for (const Entry& e : machines_) {
    if (e.id != id_or_model && e.model != id_or_model) continue;
    const TrackState& t = e.type == site::MachineType::kExcavator
                              ? state_.excavators[e.index].tracks
                              : state_.carriers[e.index].tracks;
    return {t.x, t.y, t.z, t.yaw, t.pitch, t.roll};
  }
  throw std::out_of_range("the twin has no machine '" + std::string(id_or_model) + "'");
}

std::vector<std::optional<double>> World::ray_test(const Vec3& from, const std::vector<Vec3>& dirs,
                                                   double range) {
  sync_scene();
  std::vector<std::optional<double>> out;
  out.reserve(dirs.size());
  for (const Vec3& d : dirs) {
    out.push_back(
        scene_->ray_test(from, {from.x + d.x * range, from.y + d.y * range, from.z + d.z * range}));
  }
  return out;
}

std::optional<double> World::ray_test(const Vec3& from, const Vec3& to) {
  sync_scene();
  return scene_->ray_test(from, to);
}

}  // namespace tandem::twin
