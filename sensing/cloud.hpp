#pragma once
// A point cloud as sensing works on it: points in the site frame and, when known, the
// sensor's position (a PCD file's VIEWPOINT) and which sensor saw each point. Plain
// data: PCL stays inside pcd_io.cpp.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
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
  /// Which sensor each point came from, when the cloud says (a PCD `sensor` field):
  /// an index into `sensor_names`, or into the site's sensors when no names are given.
  /// Empty: not said (every rule reads every point).
  std::vector<std::uint8_t> point_sensor;
  /// The names the indices stand for (a PCD's `# sensors: a b` header comment).
  std::vector<std::string> sensor_names;
};

/// A cloud file or a rule that cannot be used, with the file or flag it concerns.
class SensingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tandem::sensing
