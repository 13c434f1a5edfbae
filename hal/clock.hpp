#pragma once
// Time for everything that runs trees and machines: simulated seconds from an injected
// clock, never the wall clock, so that runs are repeatable and tests never sleep.

namespace tandem::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds since the start of the run.
  [[nodiscard]] virtual double now() const = 0;
};

/// A clock that moves only when told to: for rehearsal, tests and `tandem bt run`.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start = 0) : now_(start) {}
  [[nodiscard]] double now() const override { return now_; }
  void advance(double seconds) { now_ += seconds; }
  void set(double seconds) { now_ = seconds; }

 private:
  double now_;
};

}  // namespace tandem::hal
