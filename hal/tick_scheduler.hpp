#pragma once
// Ticks at a fixed period on a clock that runs on its own (the wall clock). After an
// overrun (work that took longer than a period) it never bursts to catch up: the ticks
// passed are skipped, and the overrun is reported with its length. The clock and the
// way to wait are injected, so tests run it on a manual clock without sleeping.

#include <functional>
#include <vector>

#include "hal/clock.hpp"

namespace tandem::hal {

struct Overrun {
  double due_s = 0;   ///< the tick that could not be kept
  double late_s = 0;  ///< how late the clock was when it was asked for
  long skipped = 0;   ///< ticks passed over
};

class TickScheduler {
 public:
  using SleepUntil = std::function<void(double)>;
  /// Ticks at start_s + k * period_s. Throws std::invalid_argument unless period_s > 0.
  TickScheduler(const Clock& clock, SleepUntil sleep_until, double period_s, double start_s = 0);

  /// Waits for the next tick and returns its time. Late by a period or more, it returns
  /// at once with the latest tick passed, and records the overrun.
  double wait();

  [[nodiscard]] double period() const { return period_s_; }
  [[nodiscard]] const std::vector<Overrun>& overruns() const { return overruns_; }
  /// For each tick kept, how late the clock read when wait() returned (s).
  [[nodiscard]] const std::vector<double>& lateness() const { return lateness_; }

 private:
  const Clock& clock_;
  SleepUntil sleep_until_;
  double period_s_;
  double next_;
  std::vector<Overrun> overruns_;
  std::vector<double> lateness_;
};

}  // namespace tandem::hal
