#include "sensing/occupancy.hpp"

#include <octomap/OcTree.h>

namespace tandem::sensing {

struct Occupancy::Impl {
  explicit Impl(double r) : tree(r) {}
  octomap::OcTree tree;
};

Occupancy::Occupancy(double resolution_m) : impl_(std::make_unique<Impl>(resolution_m)) {}
Occupancy::~Occupancy() = default;

void Occupancy::insert(const Cloud& cloud, double max_range_m) {
  if (!cloud.sensor)
    throw SensingError("occupancy needs the sensor's position (the PCD VIEWPOINT)");
  octomap::Pointcloud points;
  points.reserve(cloud.points.size());
  for (const Point& p : cloud.points) points.push_back(p.x, p.y, p.z);
  const octomap::point3d origin(static_cast<float>(cloud.sensor->x),
                                static_cast<float>(cloud.sensor->y),
                                static_cast<float>(cloud.sensor->z));
  impl_->tree.insertPointCloud(points, origin, max_range_m);
}

std::size_t Occupancy::occupied_in(const std::vector<site::Point2>& zone, double min_z,
                                   double max_z) const {
  std::size_t n = 0;
  for (auto it = impl_->tree.begin_leafs(); it != impl_->tree.end_leafs(); ++it) {
    if (!impl_->tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    if (c.z() < min_z || c.z() > max_z) continue;
    n += site::point_in_polygon(zone, {c.x(), c.y()});
  }
  return n;
}

void Occupancy::write(const std::filesystem::path& path) const {
  if (!impl_->tree.writeBinaryConst(path.string()))
    throw SensingError(path.string() + ": cannot write the map");
}

std::size_t Occupancy::leaves() const { return impl_->tree.getNumLeafNodes(); }

}  // namespace tandem::sensing
