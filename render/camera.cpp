#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace tandem::render {
namespace {

Vec3d sub(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d cross(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d unit(Vec3d a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3d{a.x / n, a.y / n, a.z / n} : Vec3d{0, 0, 1};
}

}  // namespace

Mat4 Camera::view() const {
  const Vec3d f = unit(sub(target, eye));
  // Straight down, "up" on the image is north (+y).
  const Vec3d up = std::abs(f.z) > 0.999 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1};
  const Vec3d s = unit(cross(f, up));
  const Vec3d u = cross(s, f);
  return {s.x, u.x, -f.x, 0, s.y,          u.y,          -f.y,        0,
          s.z, u.z, -f.z, 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 Camera::projection(double aspect) const {
  const double distance = std::sqrt(dot(sub(target, eye), sub(target, eye)));
  const double near = std::max(0.5, distance * 0.02), far = distance * 4 + 200;
  if (orthographic) {
    const double h = half_height_m, w = h * aspect;
    return {1 / w,
            0,
            0,
            0,
            0,
            1 / h,
            0,
            0,
            0,
            0,
            -2 / (far - near),
            0,
            0,
            0,
            -(far + near) / (far - near),
            1};
  }
  const double t = 1 / std::tan(fov_deg * M_PI / 360);
  return {t / aspect,
          0,
          0,
          0,
          0,
          t,
          0,
          0,
          0,
          0,
          (far + near) / (near - far),
          -1,
          0,
          0,
          2 * far * near / (near - far),
          0};
}

std::optional<Camera> preset_camera(const std::string& name, const SceneBounds& b,
                                    std::optional<Vec3d> focus, double focus_yaw) {
  const Vec3d centre{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, 0};
  const double span = std::max(b.x1 - b.x0, b.y1 - b.y0);
  Camera c;
  if (name == "overview") {
    c.target = centre;
    c.eye = {centre.x - 0.25 * span, centre.y - 0.85 * span, 0.6 * span};
  } else if (name == "top") {
    c.orthographic = true;
    c.target = centre;
    c.eye = {centre.x, centre.y, 2 * span};
    c.half_height_m = (b.y1 - b.y0) / 2 * 1.05;
  } else if (name == "loading") {
    if (!b.loading) return std::nullopt;
    c.target = *b.loading;
    c.eye = {b.loading->x + 10, b.loading->y - 20, 14};
  } else if (name.rfind("follow:", 0) == 0 || name.rfind("place:", 0) == 0) {
    if (!focus) return std::nullopt;
    c.target = *focus;
    // Behind, to one side (so that an arm working ahead shows beside its boom) and above
    // what it follows; a place is seen from the south-west.
    const double yaw = name[0] == 'f' ? focus_yaw + 0.8 : M_PI / 4;
    c.eye = {focus->x - 16 * std::cos(yaw), focus->y - 16 * std::sin(yaw), focus->z + 10};
  } else {
    return std::nullopt;
  }
  return c;
}

}  // namespace tandem::render
