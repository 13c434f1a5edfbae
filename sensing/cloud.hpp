#pragma once
// A point cloud as sensing works on it: points in the site frame and, when known, the
// sensor's position (a PCD file's VIEWPOINT). Plain data: PCL stays inside pcd_io.cpp.

#include <optional>
#include <stdexcept>
#include <vector>

namespace tandem::sensing {

struct Point {
  float x = 0, y = 0, z = 0;
};

struct Origin {
  double x = 0, y = 0, z = 0;
};

struct Cloud {
  std::vector<Point> points;
  std::optional<Origin> sensor;
};

/// A cloud file or a rule that cannot be used, with the file or flag it concerns.
class SensingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tandem::sensing
