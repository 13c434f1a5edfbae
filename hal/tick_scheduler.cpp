#include "hal/tick_scheduler.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace tandem::hal {

TickScheduler::TickScheduler(const Clock& clock, SleepUntil sleep_until, double period_s,
                             double start_s)
    : clock_(clock), sleep_until_(std::move(sleep_until)), period_s_(period_s), next_(start_s) {
  if (!(period_s > 0)) throw std::invalid_argument("a tick period must be above 0");
}

double TickScheduler::wait() {
  double due = next_;
  double now = clock_.now();
  if (now < due) {
    sleep_until_(due);
    now = clock_.now();
  } else if (const double behind = std::floor((now - due) / period_s_); behind >= 1) {
    const long skipped = static_cast<long>(behind);
    overruns_.push_back({due, now - due, skipped});
    due += static_cast<double>(skipped) * period_s_;
  }
  lateness_.push_back(now - due);
  next_ = due + period_s_;
  return due;
}

}  // namespace tandem::hal
