#pragma once
// Flags that go stale (wall-clock execution): each guarded flag reads as unknown (no
// record, so a DBReader fails and a gate on it is false) once sensing last confirmed
// it longer ago than its bound, or before it ever has. A dead sensing process then
// cannot leave SENSING_ARRIVAL_FLG true. Writes and audit pass through to the
// blackboard it wraps.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "executor/global_blackboard.hpp"
#include "hal/clock.hpp"

namespace tandem::executor {

class FreshFlags final : public GlobalBlackboard {
 public:
  /// `max_age_s`: per guarded flag, the oldest confirmation it may rest on.
  /// `inner` and `clock` must outlive this.
  FreshFlags(GlobalBlackboard& inner, const hal::Clock& clock,
             std::map<std::string, double, std::less<>> max_age_s);

  /// Sensing saw `flag` as it stands (or wrote it) from a scan taken at `at_s`.
  void confirm(std::string_view flag, double at_s);
  /// Whether a guarded flag's last confirmation is too old (or missing) now.
  [[nodiscard]] bool stale(std::string_view flag) const;

  [[nodiscard]] std::optional<FlagRecord> read(std::string_view flag) override;
  [[nodiscard]] std::optional<std::string> write(std::string_view flag, const Value& value,
                                                 std::string_view writer, double sim_time) override;
  [[nodiscard]] std::vector<AuditEntry> audit() const override { return inner_.audit(); }
  [[nodiscard]] std::size_t audit_size() const override { return inner_.audit_size(); }

 private:
  GlobalBlackboard& inner_;
  const hal::Clock& clock_;
  std::map<std::string, double, std::less<>> max_age_s_;
  std::map<std::string, double, std::less<>> confirmed_at_;
};

}  // namespace tandem::executor
