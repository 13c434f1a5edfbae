#include "hal/steady_clock.hpp"

#include <stdexcept>
#include <thread>

namespace tandem::hal {

SteadyClock::SteadyClock(double speed) : start_(std::chrono::steady_clock::now()), speed_(speed) {
  if (!(speed > 0)) throw std::invalid_argument("a clock's speed must be above 0");
}

double SteadyClock::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() * speed_;
}

void SteadyClock::sleep_until(double t) const {
  const auto at = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(t / speed_));
  std::this_thread::sleep_until(at);
}

}  // namespace tandem::hal
