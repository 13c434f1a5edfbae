#pragma once
// The site's sensing rules evaluated on clouds: each default flag with a rule gets a
// value from what the cloud shows, with hysteresis on volumes so a flag does not
// flicker, and keeps its last value when the sensor cannot see what the rule needs
// (a bed under the bucket, a pile behind a truck): it is never guessed.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sensing/cloud.hpp"
#include "sensing/clusters.hpp"
#include "site/site.hpp"

namespace tandem::sensing {

struct FlagReading {
  std::string flag;
  bool value = false;        ///< what the flag is now (the last value when not updated)
  bool updated = false;      ///< false: not seen well enough, the last value kept
  std::optional<double> m3;  ///< measured volume, for the volume rules
  std::size_t points = 0;    ///< points of the machine found, for object_in_zone
  /// For the volume rules: the share of the bed or pile the cloud saw.
  std::optional<double> seen_share;
  /// 0..1, how far the reading can be trusted: for volumes the share seen, for presence
  /// the machine's points over twice the rule's least (capped at 1; 1 for none seen);
  /// 0 when nothing could be read.
  double confidence = 0;
  std::string detail;  ///< what was seen, or why nothing could be
};

/// The box of the ground plane outside which no point changes what `rule` reads (at any
/// height): its zone, grown by the cluster margin and, for a bed, by the bed's diagonal
/// (a truck half in the zone is measured whole), with half a metre for range noise. A
/// scan may leave out what lies outside (twin::ScanRegion).
[[nodiscard]] Box2 reading_bounds(const site::SensingRule& rule, const site::Place& place);

class FlagEvaluator {
 public:
  /// Starts every rule-driven default flag of `site` at its initial value.
  explicit FlagEvaluator(const site::Site& site);

  /// Evaluates every rule on `cloud` (with `sensor`: the rules reading that sensor,
  /// and those naming none, which read every sensor's points).
  /// `reference` is an empty-site cloud for pile volumes (else the ground datum).
  std::vector<FlagReading> evaluate(const Cloud& cloud, const std::string& sensor = "",
                                    const Cloud* reference = nullptr);

  /// Evaluates one flag's rule (nullopt when `flag` has no rule).
  std::optional<FlagReading> evaluate_flag(const std::string& flag, const Cloud& cloud,
                                           const Cloud* reference = nullptr);

  /// Sets what a flag last was (to evaluate a recorded cloud in context).
  void set_last(const std::string& flag, bool value) { last_[flag] = value; }
  [[nodiscard]] bool last(const std::string& flag) const;

 private:
  FlagReading evaluate_rule(const site::DefaultFlag& flag, const Cloud& cloud,
                            const Cloud* reference);
  /// The points of `cloud` from the sensors `rule` reads, when the cloud says which
  /// sensor saw each point and the rule names its sensors; nullopt otherwise.
  [[nodiscard]] std::optional<Cloud> own_points(const site::SensingRule& rule,
                                                const Cloud& cloud) const;

  const site::Site& site_;
  std::map<std::string, bool> last_;
};

}  // namespace tandem::sensing
