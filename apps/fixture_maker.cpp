// tandem sense make-fixture NAME -o DIR [--site SITE] [--seed N]: a scene set up on the
// twin, scanned by the site's LiDAR, written as NAME.pcd (binary) with NAME.json
// stating what the flags and volumes must be. The expectations come from the twin's
// own state (where the trucks stand, what the bed and the pile hold), never from the
// sensing code that `tandem sense` checks.

#include <cmath>
#include <iostream>
#include <memory>
#include <random>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/diagnostics_output.hpp"
#include "apps/files.hpp"
#include "common/file_io.hpp"
#include "rehearsal/sensing_loop.hpp"
#include "sensing/pcd_io.hpp"
#include "site/site_loader.hpp"
#include "twin/lidar.hpp"
#include "twin/record_commands.hpp"
#include "twin/world.hpp"

namespace tandem::apps {
namespace {

const char* const kFixtures[] = {
    "empty_bed",    "one_bucket",  "full_bed", "below_threshold", "truck_half_in_zone",
    "truck_absent", "heavy_noise", "dropout",  "occluded_view",   "mound_nearly_empty"};

struct FixtureOptions {
  std::string name;
  std::string out = ".";
  std::string site = "assets/sites/paper_site.json";
  std::uint64_t seed = 1;
};

class Scene {
 public:
  Scene(const site::Site& site, std::uint64_t seed) : site_(site), world_(site, options(seed)) {}
  twin::World& world() { return world_; }

  template <typename T>
  const T& record(const site::Machine& m, const std::string& role_or_name) const {
    auto role = m.records.find(role_or_name);
    const std::string name = role != m.records.end() ? role->second : role_or_name;
    const site::Record* r = site_.find_record(m.model_name, name);
    if (r == nullptr) throw std::runtime_error("no record " + name + " for " + m.model_name);
    return std::get<T>(r->value);
  }
  const site::Machine& excavator() const {
    return *site_.machines_of_type(site::MachineType::kExcavator).at(0);
  }
  const site::Machine& truck() const {
    return *site_.machines_of_type(site::MachineType::kDumpTruck).at(0);
  }

  void run(const site::Machine& m, const hal::CommandBody& body) {
    const hal::CommandStatus s = twin::run_to_end(world_, world_.machine(m.id), body, 300);
    if (s.state != hal::CommandState::kSucceeded) {
      throw std::runtime_error(m.id + " " + std::string(hal::command_name(body)) + ": " + s.reason);
    }
  }
  void pose(const std::string& role_or_record) {
    run(excavator(), twin::pose_command(record<site::JointPose>(excavator(), role_or_record)));
  }
  // The truck to the loading site, its bed toward the excavator.
  void truck_in() {
    pose("initial_pose");
    const site::Path* p = path_to("loading_site");
    run(truck(), twin::path_command(record<site::Waypoints>(truck(), p->record)));
    if (!p->swing_record.empty())
      run(truck(), hal::Swing{record<site::TargetAngle>(truck(), p->swing_record).target_angle});
  }
  void load_once(bool release = true) {
    const site::Place* mound = site_.find_place("mound");
    const site::Place* loading = site_.find_place("loading_site");
    run(excavator(), twin::dig_command(record<site::PositionWithAngle>(
                         excavator(), mound->records.at("excavate"))));
    pose("hold_soil_while_elevating");
    pose(loading->records.at("release"));
    if (!release) return;
    run(excavator(),
        hal::ReleaseBucket{record<site::TargetAngle>(excavator(), "release_bucket").target_angle});
    pose("initial_pose");
  }
  // Soil straight into the bed (the twin's own containers), for loads of any size.
  void fill_bed(double m3) {
    twin::WorldState s = world_.snapshot();
    double left = m3;
    for (int k = 0; left > 1e-9 && k < 60; ++k) {
      const double v = std::min(0.3, left);
      const double x = -1.2 + 0.6 * (k % 5), y = -0.5 + 0.5 * ((k / 5) % 3);
      const double spilled = s.carriers.at(0).bed.receive(x, y, 0.6, v);
      if (spilled > 0) throw std::runtime_error("the bed overflowed while filling it");
      left -= v;
    }
    world_.restore(s);
  }
  const site::Path* path_to(const std::string& to) const {
    for (const site::Path& p : site_.paths) {
      if (p.machine == truck().id && p.to == to && p.from == truck().initial_place) return &p;
    }
    throw std::runtime_error("no path for " + truck().id + " to " + to);
  }

 private:
  static twin::TwinOptions options(std::uint64_t seed) {
    twin::TwinOptions o;
    o.seed = seed;
    return o;
  }
  const site::Site& site_;
  twin::World world_;
};

// Whether a ray from the sensor toward `p` arrives there, nothing in between.
bool reaches(const twin::RayCaster& caster, const twin::Frame& sensor, const twin::Vec3& p) {
  const twin::Vec3 d{p.x - sensor.origin.x, p.y - sensor.origin.y, p.z - sensor.origin.z};
  const double dist = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const std::optional<double> t =
      caster.cast(sensor.origin, {d.x / dist, d.y / dist, d.z / dist}, dist + 0.5);
  return t && std::abs(*t - dist) < 0.1;
}

// Share of the bed the sensor can see, from the twin's own geometry: rays from the
// sensor to the middle of each 0.3 m block of the bed's surface that arrive there.
double visible_share(twin::World& w, const twin::Frame& sensor) {
  const twin::SceneView view = w.scene_view();
  if (view.beds.empty()) return 0;
  const twin::RayCaster caster(view);
  const twin::BedSurface& bed = view.beds.front();
  const terrain::Heightfield& soil = *bed.soil;
  int blocks = 0, seen = 0;
  for (int j = 1; j < soil.ny(); j += 3) {
    for (int i = 1; i < soil.nx(); i += 3) {
      const double u = soil.cell_x(i), v = soil.cell_y(j), h = soil.height(i, j);
      const twin::Frame& f = bed.frame;
      ++blocks;
      seen += reaches(caster, sensor,
                      {f.origin.x + u * f.axis[0].x + v * f.axis[1].x + h * f.axis[2].x,
                       f.origin.y + u * f.axis[0].y + v * f.axis[1].y + h * f.axis[2].y,
                       f.origin.z + u * f.axis[0].z + v * f.axis[1].z + h * f.axis[2].z});
    }
  }
  return blocks ? static_cast<double>(seen) / blocks : 0;
}

// Share of a place's ground the sensor can see: rays to the middle of each 0.4 m block
// of the zone's surface that arrive there (the same block size sensing judges by).
double visible_share(twin::World& w, const twin::Frame& sensor, const site::Place& place) {
  const twin::RayCaster caster(w.scene_view());
  const terrain::Heightfield& ground = w.ground();
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const site::Point2& p : place.zone) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  int blocks = 0, seen = 0;
  for (double y = y0 + 0.2; y < y1; y += 0.4) {
    for (double x = x0 + 0.2; x < x1; x += 0.4) {
      if (!site::point_in_polygon(place.zone, {x, y})) continue;
      ++blocks;
      seen += reaches(caster, sensor, {x, y, ground.height_at(x, y, 0.0)});
    }
  }
  return blocks ? static_cast<double>(seen) / blocks : 0;
}

// What a measured volume must come within: 2% of the truth, or 10 litres where that is
// more (a bed or pile nearly empty).
nlohmann::json volume_expectation(double m3) {
  return {{"m3", m3}, {"rel_tol", 0.02}, {"abs_tol", 0.01}};
}

// What the flags must be, from the twin's state: the same hysteresis and "keep the
// last value when nothing can be seen" the site's rules state, applied to the truth.
nlohmann::json expectations(Scene& scene, const site::Site& site, const nlohmann::json& previous,
                            bool occluded, const std::vector<site::LidarSpec>& lidars) {
  nlohmann::json e = {{"previous", previous},
                      {"flags", nlohmann::json::object()},
                      {"updated", nlohmann::json::object()},
                      {"volumes", nlohmann::json::object()}};
  twin::World& w = scene.world();
  for (const site::DefaultFlag& f : site.default_flags) {
    if (!f.rule) continue;
    const site::SensingRule& r = *f.rule;
    const site::Place* place = site.find_place(r.place);
    const bool last =
        previous.value(f.name, std::get_if<bool>(&f.initial) && std::get<bool>(f.initial));
    std::optional<std::string> truck_in_zone;
    for (const site::Machine* m : site.machines_of_type(site::MachineType::kDumpTruck)) {
      const hal::MachineState st = w.machine(m->id).state();
      if (site::point_in_polygon(place->zone, {st.x, st.y})) truck_in_zone = m->id;
    }
    auto hysteresis = [&](double m3) {
      return last ? m3 >= r.threshold_m3 - r.hysteresis_m3 : m3 >= r.threshold_m3;
    };
    switch (r.kind) {
      case site::SensingRuleKind::kObjectInZone:
        e["flags"][f.name] = truck_in_zone.has_value();
        break;
      case site::SensingRuleKind::kContainerVolume: {
        if (!truck_in_zone || occluded) {  // nothing to measure, or hidden: the last value
          e["flags"][f.name] = last;
          e["updated"][f.name] = false;
          break;
        }
        const double m3 = w.machine(*truck_in_zone).state().bed_soil_m3;
        e["flags"][f.name] = hysteresis(m3);
        e["updated"][f.name] = true;
        e["volumes"][f.name] = volume_expectation(m3);
        break;
      }
      case site::SensingRuleKind::kPileVolume: {
        // Hidden when the twin's rays reach less than half of the zone from every
        // sensor the rule reads: then the last value stands.
        double visible = 0;
        for (const site::LidarSpec& l : lidars) {
          if (r.reads(l.name) || lidars.size() == 1)
            visible = std::max(visible, visible_share(w, twin::sensor_frame(w, l), *place));
        }
        if (visible < 0.5) {
          e["flags"][f.name] = last;
          e["updated"][f.name] = false;
          break;
        }
        const double m3 = w.ground_soil_in(r.place);
        e["flags"][f.name] = hysteresis(m3);
        e["updated"][f.name] = true;
        e["volumes"][f.name] = volume_expectation(m3);
        break;
      }
    }
  }
  return e;
}

int make_fixture(const FixtureOptions& o) {
  site::SiteLoadResult loaded = site::load_site_file(o.site);
  print_diagnostics(std::cout, loaded.diagnostics);
  if (!loaded.site) return kFindings;
  site::Site site = *loaded.site;
  if (site.sensors.empty()) {
    std::cout << o.site << ": error: the site has no sensors to scan with\n";
    return kFindings;
  }
  if (o.name == "mound_nearly_empty") {
    for (site::Pile& p : site.terrain.piles)
      p.height_m = 0.5, p.radius_m = 1.3;  // about 0.9 m3 before relaxing
  }
  // Every sensor of the site scans; the clouds join (registered in the site frame).
  std::vector<site::LidarSpec> lidars = site.sensors;
  for (site::LidarSpec& l : lidars) {
    if (o.name == "heavy_noise") l.noise_m = 0.05;
    if (o.name == "dropout") l.dropout = 0.4;
  }
  nlohmann::json previous = nlohmann::json::object();
  bool occluded = false;
  try {
    Scene scene(site, o.seed);
    const std::string& n = o.name;
    if (n == "truck_absent") {
      scene.pose("initial_pose");
      previous["SENSING_LOADED_FLG"] = true;  // last seen loaded: with no truck, it stays
    } else if (n == "truck_half_in_zone") {
      scene.pose("initial_pose");
      const site::Place* loading = site.find_place("loading_site");
      double east = -1e9;
      for (const site::Point2& p : loading->zone) east = std::max(east, p.x);
      hal::FollowWaypoints f;
      f.waypoints = {{-12, -6.5, 0, 0, 0, 0, 1}, {east + 1.2, -6.5, 0, 0, 0, 0, 1}};
      scene.run(scene.truck(), f);
    } else {
      scene.truck_in();
      if (n == "one_bucket" || n == "heavy_noise" || n == "dropout") scene.load_once();
      if (n == "full_bed") scene.fill_bed(4.5);
      if (n == "below_threshold") scene.fill_bed(0.3);
      if (n == "occluded_view") {
        // A single sensor low behind the near wall: the wall hides the loaded bed.
        scene.load_once();
        lidars.resize(1);
        lidars[0].x = 1.5;
        lidars[0].y = -12.5;
        lidars[0].z = 2.3;
        lidars[0].vfov_min_deg = -20;
        lidars[0].vfov_max_deg = 15;
        previous["SENSING_LOADED_FLG"] = false;
      }
    }
    std::mt19937_64 rng(o.seed);
    twin::World& w = scene.world();
    // Hidden when the twin's own rays reach less than half of the bed from every sensor.
    double visible = 0;
    for (const site::LidarSpec& l : lidars)
      visible = std::max(visible, visible_share(w, twin::sensor_frame(w, l)));
    occluded = visible < 0.5;
    const sensing::Cloud cloud = rehearsal::scan_all(w, lidars, rng);
    std::filesystem::create_directories(o.out);
    const std::filesystem::path pcd = std::filesystem::path(o.out) / (n + ".pcd");
    sensing::write_pcd(pcd, cloud, sensing::PcdFormat::kBinary);
    nlohmann::json e = expectations(scene, site, previous, occluded, lidars);
    e["cloud"] = n + ".pcd";
    e["site"] = o.site;
    e["made_by"] = "tandem sense make-fixture " + n + " --seed " + std::to_string(o.seed) +
                   " --site " + o.site;
    if (!write_file_atomically(std::filesystem::path(o.out) / (n + ".json"), dump_json(e) + "\n")) {
      std::cout << o.out << ": error: cannot write " << n << ".json\n";
      return kUsage;
    }
    std::cout << "wrote " << pcd.string() << " (" << cloud.points.size() << " points) and " << n
              << ".json\n";
    return kOk;
  } catch (const std::exception& e) {
    std::cout << "error: " << o.name << ": " << e.what() << "\n";
    return kFindings;
  }
}

}  // namespace

Command add_make_fixture(CLI::App& sense) {
  auto o = std::make_shared<FixtureOptions>();
  CLI::App* cmd =
      sense.add_subcommand("make-fixture", "Scan a scene on the twin into NAME.pcd + NAME.json");
  cmd->add_option("name", o->name, "Scene")
      ->required()
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(kFixtures), std::end(kFixtures))));
  cmd->add_option("-o,--output", o->out, "Directory")->capture_default_str();
  cmd->add_option("--site", o->site, "Site file")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the twin and the sensor noise")
      ->capture_default_str();
  return [o, cmd]() { return cmd->parsed() ? make_fixture(*o) : -1; };
}

}  // namespace tandem::apps
