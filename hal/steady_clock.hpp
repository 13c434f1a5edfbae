#pragma once
// The wall clock for `tandem execute` and `tandem ecu`: seconds since the clock was
// made, run `speed` times faster so that a test can run a whole scenario in seconds
// (the machines' motions and the trees' ticks scale alike).

#include <chrono>

#include "hal/clock.hpp"

namespace tandem::hal {

class SteadyClock final : public Clock {
 public:
  /// Throws std::invalid_argument unless speed > 0.
  explicit SteadyClock(double speed = 1.0);
  [[nodiscard]] double now() const override;
  /// Blocks until now() reaches `t` (returns at once when it has).
  void sleep_until(double t) const;
  [[nodiscard]] double speed() const { return speed_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double speed_;
};

}  // namespace tandem::hal
