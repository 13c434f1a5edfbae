#pragma once
// Frames of a rehearsal from its replay: the ground as a shaded mesh (elevation, and
// cut and fill against the initial ground), place zones outlined, machines as their
// link meshes posed by the URDF chain from the recorded base and joints, soil in
// buckets and beds, and optionally the LiDARs. Nothing is simulated again.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rehearsal/replay.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/meshes.hpp"
#include "site/site.hpp"

namespace tandem::render {

class Offscreen;

struct FrameOptions {
  int width = 1280, height = 720;
  std::string camera = "overview";
  bool sensors = false;  ///< draw each LiDAR and a ring of its view
  /// Machines drawn with a red outline: those of a collision or a broken rule.
  std::vector<std::string> highlight;
};

class SiteRenderer {
 public:
  /// `root`: where the site's URDF paths and assets/meshes/ are found (the repo root).
  /// Throws std::runtime_error naming a URDF or mesh file it cannot read.
  SiteRenderer(const site::Site& site, const rehearsal::Replay& replay,
               const std::filesystem::path& root);
  ~SiteRenderer();

  /// The frame at simulated `time`. Throws std::invalid_argument for an unknown camera
  /// (naming the ones it knows) or a size it cannot draw.
  [[nodiscard]] Image render(double time, const FrameOptions& options);
  /// The camera a preset name gives at `time` (as render() uses it); throws
  /// std::invalid_argument for a name it does not know.
  [[nodiscard]] Camera camera(const std::string& name, double time) const;
  /// What draws ("OpenGL 4.5 ..., llvmpipe ..."), after the first frame.
  [[nodiscard]] std::string renderer() const { return renderer_; }
  /// Links drawn as their collision boxes, "excavator/boom", for want of a mesh file.
  [[nodiscard]] const std::vector<std::string>& boxed_links() const { return boxed_; }

 private:
  struct Machine {
    std::string id;
    bool excavator = false;
    twin::Chain chain;
    MachineMeshes meshes;
  };
  void draw_terrain(const std::vector<float>& heights);
  void draw_zones(const std::vector<float>& heights);
  void draw_machine(const Machine& m, const rehearsal::PoseSample& pose, bool highlighted);
  void draw_sensors();
  [[nodiscard]] double ground_at(const std::vector<float>& h, double x, double y) const;

  const site::Site& site_;
  const rehearsal::Replay& replay_;
  std::vector<Machine> machines_;
  std::vector<std::string> boxed_;
  std::vector<unsigned> terrain_indices_;
  std::unique_ptr<Offscreen> context_;
  std::string renderer_;
  bool large_labels_ = false;
};

}  // namespace tandem::render
