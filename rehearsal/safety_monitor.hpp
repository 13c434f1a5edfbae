#pragma once
// The site's safety rules checked on the twin's measured state while a plan runs: the
// same rules (site/safety_check.hpp) the verifier proves about the plan, observed on
// the machines themselves, and each truck's load weighed against its payload. A flag
// protocol the trees do not keep shows here even when every tree succeeds.

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "site/site.hpp"

namespace tandem::twin {
class World;
}

namespace tandem::rehearsal {

struct Violation {
  double time = 0;
  std::string kind;  ///< a site::SafetyFinding rule ("exclusive_place", ...) or "overload"
  std::string detail;
  std::vector<std::string> machines;  ///< the machines involved
};

class SafetyMonitor {
 public:
  SafetyMonitor(const site::Site& site, twin::World& world);

  /// Checks the world as it is now; a violation that goes on is reported once, when it
  /// starts.
  void check();
  [[nodiscard]] const std::vector<Violation>& violations() const { return violations_; }

 private:
  [[nodiscard]] bool in_initial_pose(const site::Machine& excavator) const;
  /// Trucks whose bed holds more than their payload_t at the site's soil density.
  [[nodiscard]] std::vector<Violation> overloads() const;
  [[nodiscard]] std::map<std::string, site::Point2> bases() const;
  /// Whether `m` stands within reach of where some move of its ends in `place` (or of
  /// its initial pose there): a truck stopped anywhere else in a zone stopped short.
  [[nodiscard]] bool at_a_stop(const site::Machine& m, const site::Place& place,
                               site::Point2 at) const;

  const site::Site& site_;
  twin::World& world_;  // read only; its machines are reached through the non-const API
  std::map<std::string, site::JointPose> initial_pose_;  ///< per excavator with the role
  std::map<std::string, std::vector<std::pair<std::string, site::Point2>>> stops_;  ///< place, xy
  std::map<std::string, site::Point2> last_base_;
  std::set<std::string> ongoing_;  ///< keys of the findings that hold now
  std::vector<Violation> violations_;
};

}  // namespace tandem::rehearsal
