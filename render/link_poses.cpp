#include "render/link_poses.hpp"

#include <cmath>

namespace tandem::render {
namespace {

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  }
  return c;
}

// A rotation of `angle` about the unit axis (x, y, z), Rodrigues' formula.
Mat4 rotation(double x, double y, double z, double angle) {
  const double n = std::sqrt(x * x + y * y + z * z);
  if (n <= 0) return identity();
  x /= n, y /= n, z /= n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {t * x * x + c,
          t * x * y + s * z,
          t * x * z - s * y,
          0,
          t * x * y - s * z,
          t * y * y + c,
          t * y * z + s * x,
          0,
          t * x * z + s * y,
          t * y * z - s * x,
          t * z * z + c,
          0,
          0,
          0,
          0,
          1};
}

Mat4 translation(double x, double y, double z) {
  Mat4 m = identity();
  m[12] = x, m[13] = y, m[14] = z;
  return m;
}

}  // namespace

Vec3d apply(const Mat4& m, Vec3d p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
          m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

std::map<std::string, Mat4> link_poses(const twin::Chain& chain, double x, double y, double z,
                                       double yaw, const std::map<std::string, double>& joints,
                                       double pitch, double roll) {
  std::map<std::string, Mat4> out;
  out[chain.root] = multiply(
      translation(x, y, z), multiply(rotation(0, 0, 1, yaw),
                                     multiply(rotation(0, 1, 0, -pitch), rotation(1, 0, 0, roll))));
  for (const twin::JointFrame& j : chain.joints) {
    const auto parent = out.find(j.parent);
    if (parent == out.end()) continue;  // not reached from the root
    // URDF's rpy: roll about x, then pitch about y, then yaw about z, all fixed axes.
    Mat4 origin =
        multiply(translation(j.xyz[0], j.xyz[1], j.xyz[2]),
                 multiply(rotation(0, 0, 1, j.rpy[2]),
                          multiply(rotation(0, 1, 0, j.rpy[1]), rotation(1, 0, 0, j.rpy[0]))));
    if (!j.fixed) {
      const auto v = joints.find(j.name);
      origin = multiply(
          origin, rotation(j.axis[0], j.axis[1], j.axis[2], v == joints.end() ? 0 : v->second));
    }
    out[j.child] = multiply(parent->second, origin);
  }
  return out;
}

}  // namespace tandem::render
