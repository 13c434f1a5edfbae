#pragma once
// The simulated-time stamp ROS2-TMS nodes put before the lines they log.

#include <cstdio>
#include <string>

namespace tandem::executor::ros2tms {

/// Seconds with three decimals: "12.500".
[[nodiscard]] inline std::string log_stamp(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", t);
  return buffer;
}

}  // namespace tandem::executor::ros2tms
