#pragma once
// Where a frame is seen from: presets over a site (overview, loading zone, top-down,
// following a machine, a place) as an eye, a target and a projection, and the 4x4
// matrices OpenGL takes (column-major).

#include <array>
#include <optional>
#include <string>

namespace tandem::render {

using Mat4 = std::array<double, 16>;  ///< column-major, as glLoadMatrixd takes it

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

struct Camera {
  Vec3d eye, target;
  bool orthographic = false;
  double fov_deg = 40;       ///< vertical, perspective only
  double half_height_m = 0;  ///< orthographic only: half the view's height in metres
  [[nodiscard]] Mat4 view() const;
  [[nodiscard]] Mat4 projection(double aspect) const;
};

/// What a camera preset needs to know of the scene.
struct SceneBounds {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the ground's extent
  std::optional<Vec3d> loading;           ///< the loading site's centre, if any
};

/// The camera names tandem render takes: "overview", "loading", "top", and
/// "follow:<machine>" / "place:<name>" (resolved by the caller into `focus`). Nullopt for
/// a name it does not know.
[[nodiscard]] std::optional<Camera> preset_camera(const std::string& name, const SceneBounds& b,
                                                  std::optional<Vec3d> focus = std::nullopt,
                                                  double focus_yaw = 0);

}  // namespace tandem::render
