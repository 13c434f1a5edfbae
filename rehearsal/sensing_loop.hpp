#pragma once
// Sensing in a rehearsal: each rule of the site's default flags runs at its own rate on
// a fresh scan of its LiDAR in the twin, and its result reaches the Global Blackboard
// (writer `sensing`) `latency_s` after the scan, as the site states. Only what the
// sensor sees changes a flag; one it cannot see keeps its value.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "executor/global_blackboard.hpp"
#include "sensing/flag_rules.hpp"
#include "site/site.hpp"
#include "twin/lidar.hpp"
#include "twin/world.hpp"

namespace tandem::rehearsal {

/// Adds a twin scan's points to `cloud` (both in the site frame); the first scan
/// added gives the cloud its sensor position.
void add_scan(sensing::Cloud& cloud, const twin::Scan& scan);

/// One scan of the world as it stands by each of `lidars`, joined into one cloud (the
/// first sensor's position its viewpoint), each point tagged with its sensor's name.
[[nodiscard]] sensing::Cloud scan_all(twin::World& world,
                                      const std::vector<site::LidarSpec>& lidars,
                                      std::mt19937_64& rng);

/// One rule's timing on one run, in place of the site's nominal one: its processing
/// delay, and when in its period its scans fall.
struct RuleTiming {
  double latency_s = 0;
  double phase_s = 0;  ///< the first scan's time, in [0, one period)
};

class SensingLoop {
 public:
  /// `timing` overrides the site's rules by flag name; a flag the site has no rule for
  /// is an std::invalid_argument.
  SensingLoop(const site::Site& site, twin::World& world, executor::GlobalBlackboard& flags,
              std::uint64_t seed, const std::map<std::string, RuleTiming>& timing = {});

  /// Runs the evaluations due by the world's time and writes the results now due.
  /// Call after every world step (or at least as often as the fastest rule).
  void update();

  [[nodiscard]] std::size_t scans() const { return scans_; }
  /// Every reading so far, in time order, for reports.
  struct Entry {
    double scan_time = 0;
    sensing::FlagReading reading;
  };
  [[nodiscard]] const std::vector<Entry>& log() const { return log_; }

  /// Scans cast every ray, instead of only those over what the rules read (for checking
  /// that the regions change no reading).
  void set_full_scans(bool full) { full_scans_ = full; }
  /// Each result that came due since the last call, changed or not, with the time of
  /// the scan behind it, and each evaluation that could not see and kept the flag's
  /// value: what a sensing process sends its controllers at the rule's rate, so that
  /// they can tell a live sensing from a dead one (tandem ecu).
  struct Confirmation {
    std::string flag;
    bool value = false;
    double scan_time = 0;
  };
  /// Kept only once asked for (set_confirming(true)).
  void set_confirming(bool keep) { confirming_ = keep; }
  [[nodiscard]] std::vector<Confirmation> take_confirmed() { return std::exchange(confirmed_, {}); }

  /// How scans are cast. kIncremental (the default) casts again only the rays whose
  /// paths cross what changed since that sensor's last scan (twin::LidarMemory);
  /// kEveryRay casts every ray every time; kChecked does both and throws
  /// std::logic_error, naming the sensor, the time and the first point that differs,
  /// unless they agree to the bit.
  enum class ScanMode { kIncremental, kEveryRay, kChecked };
  void set_scan_mode(ScanMode mode) { mode_ = mode; }
  /// Rays cast so far, over every scan (in kChecked, by the incremental scans).
  [[nodiscard]] std::size_t rays_cast() const { return rays_cast_; }
  /// Of the rays of every scan so far, those over what the rules read.
  [[nodiscard]] std::size_t rays_aimed() const { return rays_aimed_; }

 private:
  struct Rule {
    std::string flag;
    std::vector<const site::LidarSpec*> lidars;  ///< its sensor, or every sensor of the site
    double period = 1, latency = 0, next = 0;
  };
  [[nodiscard]] twin::Scan scan(const site::LidarSpec& lidar);

  struct Pending {
    double due = 0;
    std::string flag;
    bool value = false;
    double scan_time = 0;
  };

  const site::Site& site_;
  twin::World& world_;
  executor::GlobalBlackboard& flags_;
  sensing::FlagEvaluator evaluator_;
  std::mt19937_64 rng_;
  std::vector<Rule> rules_;
  std::deque<Pending> pending_;
  std::vector<Confirmation> confirmed_;
  bool confirming_ = false;
  std::vector<Entry> log_;
  std::size_t scans_ = 0;
  /// Per LiDAR, the union of what the rules reading it read (sensing::reading_bounds).
  std::map<const site::LidarSpec*, std::vector<twin::ScanRegion>> regions_;
  bool full_scans_ = false;
  ScanMode mode_ = ScanMode::kIncremental;
  std::size_t rays_cast_ = 0, rays_aimed_ = 0;
  std::optional<twin::RayCaster> caster_;  ///< the scene at the last scan, kept up to date
  std::map<const site::LidarSpec*, twin::LidarMemory> memory_;
};

}  // namespace tandem::rehearsal
