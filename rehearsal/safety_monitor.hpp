#pragma once
// Synchronization rules checked on the twin's measured state while a plan runs: what
// the verifier proves about the plan, observed on the machines themselves. A flag
// protocol the trees do not keep shows here even when every tree succeeds.

#include <map>
#include <string>
#include <vector>

#include "site/site.hpp"

namespace tandem::twin {
class World;
}

namespace tandem::rehearsal {

struct Violation {
  double time = 0;
  std::string kind;  ///< "exclusive_place", "truck_moved_near_working_excavator"
  std::string detail;
};

class SafetyMonitor {
 public:
  SafetyMonitor(const site::Site& site, twin::World& world);

  /// Checks the world as it is now; a violation that goes on is reported once, when it
  /// starts.
  void check();
  [[nodiscard]] const std::vector<Violation>& violations() const { return violations_; }

 private:
  void report(bool now, const std::string& key, const std::string& kind, const std::string& detail);
  [[nodiscard]] bool in_initial_pose(const site::Machine& excavator) const;
  [[nodiscard]] std::map<std::string, site::Point2> bases() const;

  const site::Site& site_;
  twin::World& world_;  // read only; its machines are reached through the non-const API
  std::map<std::string, site::JointPose> initial_pose_;  ///< per excavator with the role
  std::map<std::string, site::Point2> last_base_;
  std::map<std::string, bool> ongoing_;
  std::vector<Violation> violations_;
};

}  // namespace tandem::rehearsal
